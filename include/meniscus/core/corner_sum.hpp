// SPDX-License-Identifier: MIT
// Nodal sums of per-corner cell values, in one fixed order: the same bits on any rank count.
//
//   F_a = E_a + Σ_{cells e ∋ a, by increasing global cell id} f_{e,a}
//
// E_a are the node's own terms (loads, contact, surface heat), put into the nodal array by its owner before the
// sum. Floating-point addition is not associative, so scattering each cell's values into its nodes as the cells
// are computed makes every total depend on the order of the cells, and a partitioned run (other cells, other
// order, partial sums added across ranks) differs from a serial one in the last bits. Instead the kernels write
// one value per cell corner (LULESH's fx_elem/fy_elem) and a gather adds them per node in global cell order:
// here over the node's local cells; parallel/nodal_sum.hpp merges the other ranks' corners of a shared node into
// the same sequence. On one rank the order is the serial scatter's, so the totals are its bits.
#pragma once
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace meniscus {

/// For each node, its corner slots (cell * nodes_per_cell + corner) in increasing cell key.
struct CornerGather {
  std::vector<std::int32_t> start;   ///< num_nodes + 1 offsets into `corner`
  std::vector<std::int32_t> corner;  ///< corner slots, per node by increasing key
  int nodes_per_cell = 0;
};

/// `corner_nodes[slot]` is the node of corner slot `slot` (−1: no cell there); `cell_keys[cell]` orders the
/// cells (their global ids; empty: the cell index itself).
CornerGather make_corner_gather(std::span<const std::int32_t> corner_nodes, int num_nodes, int nodes_per_cell,
                                std::span<const std::int64_t> cell_keys = {});

/// nodal[i*stride + c] ← nodal[i*stride + c] + Σ corner[slot*comps + c] over node i's slots in order, for
/// c < comps (1, 2 or 3), at the listed nodes (no list: every node).
void add_corners(const CornerGather& gather, const double* corner, int comps, double* nodal, int stride,
                 std::span<const std::int32_t> nodes = {});

/// Sums corner values (`comps` per slot) into nodal totals on top of the nodal array's own terms: add_corners on
/// one rank, NodalSum::sum when partitioned. Set-up code (capacities, contact areas) takes one of these.
using CornerSum = std::function<void(const double* corner, int comps, double* nodal, int stride)>;

}  // namespace meniscus
