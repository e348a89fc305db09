// SPDX-License-Identifier: MIT
// Rewrites every gold fingerprint: update_fingerprints tests/fingerprints/gold  (from the source tree's root).
#include <cstdio>
#include <fstream>

#include "fingerprint.hpp"
#include "meniscus/parallel/communicator.hpp"

int main(int argc, char** argv) {
  using namespace meniscus;
  const MpiSession mpi(&argc, &argv);
  if (argc != 2) {
    std::fprintf(stderr, "usage: update_fingerprints tests/fingerprints/gold\n");
    return 2;
  }
  for (const fingerprint::ShortRun& run : fingerprint::shipped_cases()) {
    const std::filesystem::path file = std::filesystem::path(argv[1]) / (run.name + ".csv");
    std::ofstream(file) << fingerprint::to_csv(fingerprint::fingerprint(run, MENISCUS_SOURCE_DIR));
    std::printf("wrote %s\n", file.c_str());
  }
  return 0;
}
