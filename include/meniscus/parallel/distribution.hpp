// SPDX-License-Identifier: MIT
// Domain decomposition: METIS k-way partition of the cells, each rank's local mesh, and the exchange of nodal
// sums at the nodes that several ranks share.
//
// Every rank reads the whole mesh (the cases here have at most a few 10⁵ cells); rank 0 partitions it and
// broadcasts the cell → rank map. A rank owns its cells and every node of them; a node touched by several ranks
// is duplicated on each and advanced identically, because every rank receives the same nodal sums in the same
// order: the partial sums of the sharing ranks added in rank order. Ownership (the lowest sharing rank) only
// decides who counts a node in global sums and who writes it.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "meniscus/mesh/mesh.hpp"
#include "meniscus/parallel/communicator.hpp"

namespace meniscus {

/// METIS k-way partition of the cell dual graph (cells sharing a facet are neighbours), optional cell weights.
/// Returns the part of every global cell. Deterministic (fixed seed).
std::vector<int> partition_cells(const Mesh& mesh, int parts, std::span<const int> weights = {});

/// Sums of nodal partials across ranks (MPI lives here, not in the kernels).
///
/// The exchange can be split around work that leaves the shared nodes alone: `begin` sends this rank's partials
/// of the shared nodes and posts the receives, `finish` waits and adds every sharing rank's partial in rank
/// order. Between the two the caller may add into any node that is not shared (the interior cells), but must
/// not touch the shared ones. One exchange is in flight at a time; buffers are sized at construction for up to
/// `max_components` per node, so neither call allocates.
class Halo {
 public:
  static constexpr int max_components = 3;

  Halo() = default;
  /// `local_to_global` of this rank's nodes; `node_ranks[g]` lists the sorted ranks that touch global node g.
  Halo(const Communicator& comm, std::span<const std::int64_t> local_to_global,
       const std::vector<std::vector<int>>& node_ranks);

  /// field[node*components + c] ← Σ over sharing ranks in rank order of their partials. No-op on one rank.
  void sum(std::vector<double>& field, int components) {
    begin(field, components);
    finish(field, components);
  }
  /// Packs the shared nodes' partials of `field` and starts their exchange.
  void begin(const std::vector<double>& field, int components);
  /// Completes the exchange started by `begin` on the same field: the shared nodes receive their totals.
  void finish(std::vector<double>& field, int components);

  bool empty() const { return neighbours_.empty(); }
  /// Local nodes that another rank touches too, increasing.
  std::span<const std::int32_t> shared_nodes() const { return shared_nodes_; }

 private:
  struct Neighbour {
    int rank = 0;
    std::vector<std::int32_t> nodes;  ///< local nodes shared with this rank, by increasing global id
  };
  MPI_Comm comm_ = MPI_COMM_SELF;
  int rank_ = 0;
  std::vector<Neighbour> neighbours_;
  /// For each shared local node: where its partial of each sharing rank is, in rank order. -1 = this rank.
  struct Term { int neighbour; int position; };
  std::vector<std::int32_t> shared_nodes_;
  std::vector<std::vector<Term>> terms_;
  std::vector<std::vector<double>> send_, recv_;  ///< per neighbour, nodes × max_components
  std::vector<MPI_Request> requests_;             ///< receives, then sends
  int in_flight_ = 0;                             ///< components of the exchange begun, 0 when none
};

struct Distribution {
  int rank = 0, size = 1;
  std::vector<std::int64_t> node_global;  ///< local → global node
  /// local → global cell: blocks concatenated, in global order (the solver then puts each block's cells that
  /// touch shared nodes first: order_boundary_cells_first)
  std::vector<std::int64_t> cell_global;
  std::vector<std::uint8_t> node_owned;   ///< 1 where this rank counts/writes the node
  std::vector<std::int32_t> owned_nodes;  ///< local indices of owned nodes
  Halo halo;
};

/// Splits `global` for this rank. On one rank the local mesh is a copy of the global one.
Mesh distribute_mesh(const Mesh& global, const Communicator& comm, Distribution& dist);

/// Gathers rows (each `row_bytes` long, tagged with global row ids) to rank 0 into a global array of
/// `global_rows` rows; other ranks get an empty vector.
std::vector<char> gather_rows(const Communicator& comm, std::span<const char> rows, std::size_t row_bytes,
                              std::span<const std::int64_t> global_ids, std::int64_t global_rows);

/// Gathers one variable-length byte string per rank to rank 0 (in rank order); other ranks get an empty list.
std::vector<std::vector<char>> gather_blobs(const Communicator& comm, const std::vector<char>& blob);

}  // namespace meniscus
