// SPDX-License-Identifier: MIT
// Nodal sums across ranks in the canonical order of core/corner_sum.hpp: a node shared by several ranks
// receives its own terms (from its owner) and then every cell corner of every sharing rank, by increasing
// global cell id. So each total is the serial total, bit for bit, on every rank that holds the node, for any
// partition: results do not depend on the rank count.
//
// At set-up every rank tells each neighbour which terms it holds for each shared node (their keys: −1 for the
// owner's own terms, else the global cell id); each rank then merges, per shared node, its own terms and the
// received ones into key order. Per exchange a rank sends, for each node it shares with a neighbour, those
// terms' values (the nodal value if it owns the node, then its corners'), and adds them in the merged order.
//
// The exchange can be split around work that leaves the shared nodes' terms alone: `begin` sends the values and
// posts the receives; between `begin` and `finish` the caller may write the corners of cells that touch no
// shared node (the interior cells); `finish` adds the local nodes' corners (while messages arrive), waits, then
// adds the shared ones. One exchange is in flight at a time; buffers are sized at construction for up to 3
// components, so neither call allocates.
//
// A time step need not gather every node: where all of a node's cells are local and computed in global order,
// the kernels' direct adds in cell order are the same sequence. With boundary cells first that holds except at
// the interface — the shared nodes and the other nodes of the boundary cells — so the kernels write corners
// only there (Model::gathered_nodes = interface_flags()) and `finish(..., Scope::interface)` gathers only those.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "meniscus/core/corner_sum.hpp"
#include "meniscus/parallel/communicator.hpp"

namespace meniscus {

class NodalSum {
 public:
  static constexpr int max_components = 3;
  /// Which local nodes `finish` gathers from the corners: all of them, or the interface only (the others hold
  /// the kernels' direct adds already).
  enum class Scope { all, interface };

  NodalSum() = default;
  /// `gather`: this rank's nodes' corner slots in global cell order (make_corner_gather with `cell_global`);
  /// `node_global`, `node_owned`: per local node; `shared_nodes` (increasing) with `shared_ranks` (the sorted
  /// ranks that hold each, this one included). Collective when partitioned.
  /// `corner_nodes[slot]` is the node of each corner slot.
  NodalSum(const Communicator& comm, CornerGather gather, std::span<const std::int32_t> corner_nodes,
           std::span<const std::int64_t> cell_global,
           std::span<const std::int64_t> node_global, std::span<const std::uint8_t> node_owned,
           std::span<const std::int32_t> shared_nodes, const std::vector<std::vector<int>>& shared_ranks);

  /// nodal[i*stride + c] ← own terms + Σ corners in global cell order, at every local node (c < comps).
  void sum(const double* corner, double* nodal, int comps, int stride) {
    begin(corner, nodal, comps, stride);
    finish(corner, nodal, comps, stride);
  }
  /// Sends this rank's terms of the shared nodes (nodal values where it owns the node, and corners).
  void begin(const double* corner, const double* nodal, int comps, int stride);
  /// Completes the sums begun by `begin` with the same arguments.
  void finish(const double* corner, double* nodal, int comps, int stride, Scope scope = Scope::all);
  /// Per local node, 1 on the interface: the shared nodes and the nodes of every cell that touches one.
  const std::vector<std::uint8_t>& interface_flags() const { return interface_flags_; }

  /// The sum as a set-up callback (capacities, areas, penalty stiffnesses). Refers to this object.
  CornerSum as_corner_sum() {
    return [this](const double* corner, int comps, double* nodal, int stride) { sum(corner, nodal, comps, stride); };
  }
  const CornerGather& gather() const { return gather_; }

 private:
  /// A term of a shared node: a local corner slot, the node's own nodal value, or a received value.
  struct Term {
    enum Kind : std::uint8_t { corner, own, received } kind;
    int neighbour;  ///< for `received`
    std::int32_t index;  ///< corner slot, local node, or position in the neighbour's message
  };
  struct Neighbour {
    int rank = 0;
    std::vector<Term> send;  ///< corner or own terms, in message order
    std::int32_t receive_count = 0;
  };
  MPI_Comm comm_ = MPI_COMM_SELF;
  CornerGather gather_;
  std::vector<std::int32_t> unshared_nodes_;     ///< local nodes no other rank holds
  std::vector<std::int32_t> unshared_interface_;  ///< those of them on the interface
  std::vector<std::uint8_t> interface_flags_;
  std::vector<std::int32_t> shared_nodes_;
  std::vector<std::int32_t> shared_start_;       ///< per shared node + 1, into shared_terms_
  std::vector<Term> shared_terms_;               ///< merged, by key
  std::vector<Neighbour> neighbours_;            ///< by rank
  std::vector<std::vector<double>> send_, recv_;  ///< per neighbour, terms × max_components
  std::vector<MPI_Request> requests_;            ///< receives, then sends
  int in_flight_ = 0;                            ///< components of the exchange begun, 0 when none
};

}  // namespace meniscus
