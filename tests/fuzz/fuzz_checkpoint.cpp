// SPDX-License-Identifier: MIT
// Fuzz harness: the checkpoint reader, with truncated or flipped bytes. Each input is read twice by a Simulation of
// a small case (tests/mpi/box_2d.toml at 4 × 4 cells: a tie, the out-of-plane DOF, plasticity): as it is, where the checksum refuses nearly
// every change, and with its checksum recomputed ("forged"), so that the structural checks behind it are fuzzed
// too. Either read ends in InputError or in a restored state; nothing else may escape.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>

#include "fuzz_support.hpp"
#include "meniscus/core/error.hpp"
#include "meniscus/core/hash.hpp"
#include "meniscus/solver/load_case.hpp"
#include "meniscus/solver/simulation.hpp"

namespace {

using namespace meniscus;

/// The case of the seed checkpoints (tests/fuzz/corpus/checkpoint, written by `meniscus run` with these overrides).
Simulation& simulation() {
  static const Case c = load_case(fuzz::source_dir() / "tests/mpi/box_2d.toml", {"mesh.parameters.n=4"});
  static const std::unique_ptr<Simulation> sim = [] {
    auto s = std::make_unique<Simulation>(c.deck, c.mesh, Communicator::world());
    s->initialize();
    return s;
  }();
  return *sim;
}

void read(const std::filesystem::path& file, const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    simulation().read_checkpoint(file);
  } catch (const InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fuzz::init_mpi();
  simulation();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file = fuzz::scratch_file("checkpoint.bin");
  read(file, data, size);
  if (size < 16) return 0;
  std::string forged(reinterpret_cast<const char*>(data), size);
  Fnv1a h;
  h.add(forged.data(), size - 8);
  const std::uint64_t sum = h.value();
  std::memcpy(forged.data() + size - 8, &sum, sizeof sum);
  read(file, reinterpret_cast<const std::uint8_t*>(forged.data()), size);
  return 0;
}
