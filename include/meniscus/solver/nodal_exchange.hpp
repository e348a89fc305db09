// SPDX-License-Identifier: MIT
// The nodal sums of the kernel passes on this rank's model, in the one order that gives every rank count the
// serial bits (core/corner_sum.hpp). On one rank every pass adds straight into the nodes. Partitioned, the
// interface nodes (the shared nodes and the other nodes of the cells around them, NodalSum::interface_flags)
// take their cells' values at the corners, and NodalSum merges every rank's terms of them in global cell order.
//
// A pass over the cells runs overlapped with the exchange (LULESH's CommRecv → compute → CommSend):
//   boundary cells → begin the exchange → interior cells → finish it.
// Set-up passes that are computed several times and summed once (Simulation::initialize) gather every node
// through the corners instead (gather_every_node).
#pragma once
#include <cstdint>
#include <vector>

#include "meniscus/model/cell_subset.hpp"
#include "meniscus/model/model.hpp"
#include "meniscus/model/nodal_sink.hpp"
#include "meniscus/parallel/nodal_sum.hpp"

namespace meniscus {

class NodalExchange {
 public:
  NodalExchange() = default;
  /// `partitioned`: the interface goes through the corners; else (one rank) no node does.
  NodalExchange(const Model& model, NodalSum sum, bool partitioned);
  NodalExchange(const NodalExchange&) = delete;  // as_corner_sum() refers to this object
  NodalExchange& operator=(const NodalExchange&) = delete;
  NodalExchange& operator=(NodalExchange&&) = default;

  /// Where a pass deposits into `nodal` (stride values per node).
  NodalSink sink(double* nodal, int stride);
  /// pass(subset, sink) for the boundary cells, then the interior cells while the shared nodes' terms travel:
  /// `nodal` (its own terms already in) ends with every node's total. `comps` values per node.
  template <class Pass>
  void overlapped(double* nodal, int comps, int stride, Pass&& pass) {
    const NodalSink s = sink(nodal, stride);
    pass(CellSubset::boundary, s);
    begin(nodal, comps, stride);
    pass(CellSubset::interior, s);
    finish(nodal, comps, stride);
  }
  /// Completes a pass written through sink() with every cell at once (begin + finish).
  void sum(double* nodal, int comps, int stride) {
    begin(nodal, comps, stride);
    finish(nodal, comps, stride);
  }
  /// On: every node takes its cells' values at the corners and is summed from them (on any rank count).
  void gather_every_node(bool on);
  /// The sum of set-up corner values across ranks (capacities, areas, penalty stiffnesses).
  CornerSum as_corner_sum() { return sum_.as_corner_sum(); }

 private:
  void begin(double* nodal, int comps, int stride);
  void finish(double* nodal, int comps, int stride);
  bool gathering() const { return every_node_ || partitioned_; }

  NodalSum sum_;
  bool partitioned_ = false, every_node_ = false;
  std::vector<std::uint8_t> interface_nodes_, interface_cells_;  ///< per local node / cell
  std::vector<std::uint8_t> all_nodes_, all_cells_;              ///< all ones
  std::vector<double> corners_;  ///< cells × nodes per cell × up to 3 components
};

}  // namespace meniscus
