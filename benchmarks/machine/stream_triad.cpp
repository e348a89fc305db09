// SPDX-License-Identifier: MIT
// The memory bandwidth a kernel can hope for on this machine: McCalpin's STREAM triad a_i = b_i + s c_i over
// arrays of a given size, timed as the best of several repetitions (CPU time, one thread).
//
//   bytes per element = 3 × 8 read/written + 8 for the write-allocate of a (counted as STREAM does not: the
//   line of a is read before it is written unless the store streams past the cache) → reported both ways.
//
// Usage: stream_triad [MiB per array ...]   (default: 0.0625 0.25 1 4 16 64: L1/L2, L2, L3, DRAM)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

__attribute__((noinline)) void triad(double* a, const double* b, const double* c, double s, long n) {
  for (long i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<double> sizes_mib = {0.0625, 0.25, 1, 4, 16, 64};
  if (argc > 1) {
    sizes_mib.clear();
    for (int k = 1; k < argc; ++k) sizes_mib.push_back(std::atof(argv[k]));
  }
  std::printf("%12s %10s %14s %14s\n", "MiB/array", "reps", "GB/s (STREAM)", "GB/s (+alloc)");
  for (double mib : sizes_mib) {
    const long n = static_cast<long>(mib * 1048576.0 / 8.0);
    std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
    // enough repetitions for ~0.2 s of traffic at 10 GB/s, at least 5
    const long reps = std::max(5L, static_cast<long>(2e9 / (24.0 * n)));
    double best = 1e30;
    for (int round = 0; round < 5; ++round) {
      const double t0 = cpu_seconds();
      for (long r = 0; r < reps; ++r) triad(a.data(), b.data(), c.data(), 1.0 + 1e-9 * r, n);
      best = std::min(best, (cpu_seconds() - t0) / reps);
    }
    volatile double sink = a[n / 2];
    (void)sink;
    std::printf("%12.4g %10ld %14.2f %14.2f\n", mib, reps, 24.0 * n / best * 1e-9, 32.0 * n / best * 1e-9);
  }
  return 0;
}
