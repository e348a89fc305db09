// SPDX-License-Identifier: MIT
// The whole explicit step (Simulation::step) on a box of any size, for size sweeps and instruction counts.
//
//   step_driver CASE N [ELEMENT_STEPS]
//     CASE: quad4_reduced, quad4_full, hex8_reduced, hex8_full, steel_quad4_reduced, steel_hex8_reduced
//     N: cells per side (N² quad4 or N³ hex8 cells of box_case.hpp); ELEMENT_STEPS: cells × steps to time
//     (default 4e7; at least 5 steps).
// After 10 untimed steps (past the start-up of the chill) it times the steps in CPU time and prints one line,
//   step_driver/CASE/N cells=… steps=… cpu_s=… ns_per_element_step=…
// Under `valgrind --tool=callgrind --collect-atstart=no` only the timed steps are counted (callgrind.h client
// requests, when the header is there), so the instruction count per element-step is Ir / (cells × steps).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "box_case.hpp"
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define MENISCUS_TOGGLE_COLLECT() CALLGRIND_TOGGLE_COLLECT
#else
#define MENISCUS_TOGGLE_COLLECT() ((void)0)
#endif

using namespace meniscus;

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  const MpiSession mpi(&argc, &argv);
  if (argc < 3) {
    std::fprintf(stderr, "usage: step_driver CASE N [ELEMENT_STEPS]\n");
    return 2;
  }
  const std::string name = argv[1];
  const int n = std::atoi(argv[2]);
  const double element_steps = argc > 3 ? std::atof(argv[3]) : 4e7;
  const bool steel = name.rfind("steel_", 0) == 0;
  const std::string kind = steel ? name.substr(6) : name;
  int dim = 0;
  Integration integration = Integration::reduced;
  if (kind == "quad4_reduced" || kind == "quad4_full") dim = 2;
  if (kind == "hex8_reduced" || kind == "hex8_full") dim = 3;
  if (kind.ends_with("_full")) integration = Integration::full;
  if (dim == 0 || n < 1) {
    std::fprintf(stderr, "step_driver: unknown case '%s' or N = %d\n", name.c_str(), n);
    return 2;
  }
  const bench::BoxCase c =
      bench::make_box_case(dim, integration, n, 1400.0, steel ? bench::BoxMaterial::steel : bench::BoxMaterial::table1);
  Simulation sim(c.deck, c.mesh, Communicator::world());
  sim.initialize();
  for (int k = 0; k < 10; ++k) sim.step();
  const int cells = sim.model().num_cells;
  const long steps = std::max(5L, static_cast<long>(element_steps / cells));
  MENISCUS_TOGGLE_COLLECT();
  const double t0 = cpu_seconds();
  for (long k = 0; k < steps; ++k) sim.step();
  const double t = cpu_seconds() - t0;
  MENISCUS_TOGGLE_COLLECT();
  std::printf("step_driver/%s/%d cells=%d steps=%ld cpu_s=%.4f ns_per_element_step=%.2f\n", name.c_str(), n, cells,
              steps, t, 1e9 * t / (static_cast<double>(cells) * static_cast<double>(steps)));
  return 0;
}
