// SPDX-License-Identifier: MIT
// Repartitioning from the current state: partition weights so that costly cells balance.
//
// Which cells are costly moves with the solidification front: a cell with solid or mushy material runs the
// full constitutive update (Kozlowski III / Zhu, a bounded Newton solve, 120–250 ns in bench_material), a fully
// liquid one the near-zero-strength law (34 ns) or nothing at all (skip_liquid). So a partition balanced at
// t = 0, when every cell is liquid, drifts out of balance as the shell grows. A rebalance weighs each cell by
// parallel.solid_cell_weight (solid or mushy) or 1 (liquid), partitions again with METIS, and moves the whole
// state through a checkpoint (the N → M restart path). The nodal and global sums do not depend on the
// partition (nodal_sum.hpp, exact_sum.hpp), so the run continues with the same bits.
#include <cmath>
#include <cstdio>
#include <cstring>

#include "meniscus/solver/simulation.hpp"

namespace meniscus {
namespace {

/// METIS takes integer weights: a liquid cell is 10, a solid one 10 w (w ≥ 1, rounded).
constexpr int liquid_weight = 10;

}  // namespace

std::vector<int> Simulation::cell_weights() const {
  const Model& m = model_;
  const int solid = static_cast<int>(std::lround(liquid_weight * deck_.parallel.solid_cell_weight));
  std::vector<int> w(m.num_cells, liquid_weight);
  for (const Block& b : m.blocks) {
    const double liquidus = m.thermal_materials[b.thermal_material].liquidus;
    const int n = b.geometry.nodes;
    for (int c = 0; c < b.num_cells(); ++c) {
      const std::int32_t* conn = b.nodes_of(c);
      bool liquid = true;
      for (int a = 0; a < n; ++a) liquid = liquid && m.T[conn[a]] >= liquidus;
      w[b.first_cell + c] = liquid ? liquid_weight : solid;
    }
  }
  return w;
}

double Simulation::load_imbalance() const {
  const std::vector<int> w = cell_weights();
  double load = 0.0;
  for (int x : w) load += x;
  const double most = comm_.max(load), total = comm_.sum(load);
  return most * comm_.size() / total;
}

void Simulation::rebalance(const std::filesystem::path& scratch) {
  // The weights of every global cell, on rank 0 (which partitions).
  const std::vector<int> local = cell_weights();
  const std::vector<char> bytes = gather_rows(comm_, {reinterpret_cast<const char*>(local.data()), local.size() * sizeof(int)},
                                              sizeof(int), dist_.cell_global, mesh_.num_cells());
  std::vector<int> weights(bytes.size() / sizeof(int));
  std::memcpy(weights.data(), bytes.data(), bytes.size());
  write_checkpoint(scratch);  // returns on every rank once rank 0 has written it
  setup(weights);
  initialize();
  read_checkpoint(scratch);
  comm_.barrier();
  if (comm_.is_root()) std::filesystem::remove(scratch);
}

}  // namespace meniscus
