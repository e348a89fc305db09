// SPDX-License-Identifier: MIT
// Where a kernel pass puts each cell's values at its nodes (forces, heat flows, masses).
//
// Every nodal sum has one fixed order (core/corner_sum.hpp): the node's own terms, then its cells by increasing
// global cell id. Adding a cell's values straight into the nodal array as the cells are computed is that order
// wherever all of a node's cells are local and computed in global order: at every node on one rank, and away from
// the partition interface when partitioned. At the interface nodes (`gathered`) the values go to the cell's corner
// slots instead, corners[(cell * n + a) * C + c], and the owner of the sum (solver/nodal_exchange.hpp) adds them
// in global cell order across ranks. Kernels see only `deposit` and `skip`; which nodes are gathered is not
// theirs to know.
#pragma once
#include <cstddef>
#include <cstdint>

namespace meniscus {

class NodalSink {
 public:
  /// Every value straight into nodal[node * stride + c] (one rank, set-up, tests).
  static NodalSink direct(double* nodal, int stride) { return NodalSink(nodal, stride, nullptr, nullptr, nullptr); }
  /// `gathered_nodes` per local node and `gathered_cells` per cell (model numbering) flag the interface;
  /// `corners` receives the gathered nodes' values.
  NodalSink(double* nodal, int stride, const std::uint8_t* gathered_nodes, const std::uint8_t* gathered_cells,
            double* corners)
      : nodal_(nodal), stride_(stride), gathered_nodes_(gathered_nodes), gathered_cells_(gathered_cells),
        corners_(corners) {}

  /// Cell `cell` (model numbering: Block::first_cell + its index in the block) with nodes conn[0..n) adds
  /// values[a * vstride + c], c < C, at its nodes.
  template <int C>
  void deposit(int cell, int n, const std::int32_t* conn, const double* values, int vstride) const {
    if (!gathered_cells_ || !gathered_cells_[cell]) {  // the common case, tested once per cell
      for (int a = 0; a < n; ++a)
        for (int c = 0; c < C; ++c) nodal_[static_cast<std::size_t>(conn[a]) * stride_ + c] += values[a * vstride + c];
      return;
    }
    double* slots = corner_slots<C>(cell, n);
    for (int a = 0; a < n; ++a) {
      const double* v = values + a * vstride;
      if (gathered_nodes_[conn[a]])
        for (int c = 0; c < C; ++c) slots[a * C + c] = v[c];
      else
        for (int c = 0; c < C; ++c) nodal_[static_cast<std::size_t>(conn[a]) * stride_ + c] += v[c];
    }
  }

  /// A cell that adds nothing in this pass (a skipped liquid cell): its gathered corners hold zero.
  template <int C>
  void skip(int cell, int n, const std::int32_t* conn) const {
    if (!gathered_cells_ || !gathered_cells_[cell]) return;
    double* slots = corner_slots<C>(cell, n);
    for (int a = 0; a < n; ++a)
      if (gathered_nodes_[conn[a]])
        for (int c = 0; c < C; ++c) slots[a * C + c] = 0.0;
  }

 private:
  template <int C>
  double* corner_slots(int cell, int n) const {
    return corners_ + static_cast<std::size_t>(cell) * n * C;
  }

  double* nodal_;
  int stride_;
  const std::uint8_t* gathered_nodes_;
  const std::uint8_t* gathered_cells_;
  double* corners_;
};

}  // namespace meniscus
