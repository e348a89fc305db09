// SPDX-License-Identifier: MIT
// Domain decomposition: METIS k-way partition of the cells, each rank's local mesh, and the exchange of nodal
// sums at the nodes that several ranks share.
//
// Every rank reads the whole mesh (the cases here have at most a few 10⁵ cells); rank 0 partitions it and
// broadcasts the cell → rank map. A rank owns its cells and every node of them; a node touched by several ranks
// is duplicated on each and advanced identically, because every rank computes the same nodal sums in the same
// order (nodal_sum.hpp). Ownership (the lowest sharing rank) decides who adds a node's own terms (loads,
// contact), who counts it in global sums and who writes it.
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

struct Distribution {
  int rank = 0, size = 1;
  std::vector<std::int64_t> node_global;  ///< local → global node
  /// local → global cell: blocks concatenated, in global order (the solver then puts each block's cells that
  /// touch shared nodes first: order_boundary_cells_first)
  std::vector<std::int64_t> cell_global;
  std::vector<std::uint8_t> node_owned;   ///< 1 where this rank counts/writes the node
  std::vector<std::int32_t> owned_nodes;  ///< local indices of owned nodes
  std::vector<std::int32_t> shared_nodes;        ///< local nodes another rank holds too, increasing
  std::vector<std::vector<int>> shared_ranks;    ///< per shared node: the sorted ranks that hold it
};

/// Splits `global` for this rank (METIS with the global cells' `weights`, read on rank 0; none: uniform). On one
/// rank the local mesh is a copy of the global one.
Mesh distribute_mesh(const Mesh& global, const Communicator& comm, Distribution& dist,
                     std::span<const int> weights = {});

/// Gathers rows (each `row_bytes` long, tagged with global row ids) to rank 0 into a global array of
/// `global_rows` rows; other ranks get an empty vector.
std::vector<char> gather_rows(const Communicator& comm, std::span<const char> rows, std::size_t row_bytes,
                              std::span<const std::int64_t> global_ids, std::int64_t global_rows);

/// Gathers one variable-length byte string per rank to rank 0 (in rank order); other ranks get an empty list.
std::vector<std::vector<char>> gather_blobs(const Communicator& comm, const std::vector<char>& blob);

}  // namespace meniscus
