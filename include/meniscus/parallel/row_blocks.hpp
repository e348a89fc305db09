// SPDX-License-Identifier: MIT
// Block row distribution for parallel output: rank r of P holds the global rows [r·N/P, (r+1)·N/P), a balanced
// contiguous split, and RowRedistribution moves rows tagged with global ids (a rank's owned nodes or its cells,
// in any order; ghost copies are tagged −1 and stay home) to the ranks that hold their block. Each rank then writes its block as one HDF5 hyperslab, so
// no rank ever holds a whole field (the gather to rank 0 it replaces does not scale).
//
// The plan (send order, counts, displacements, where each received row goes) depends only on the id lists,
// which do not change during a run: it is built once, with one MPI_Alltoall and one MPI_Alltoallv of the ids,
// and every later move only packs, calls MPI_Alltoallv and unpacks.
#pragma once
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "meniscus/parallel/communicator.hpp"

namespace meniscus {

/// The contiguous block of global rows one rank holds.
struct RowBlock {
  std::int64_t first = 0;
  std::int64_t count = 0;
};

/// Rows [part·rows/parts, (part+1)·rows/parts): block sizes differ by at most one row.
RowBlock row_block(std::int64_t rows, int parts, int part);
/// The part whose row_block holds `row` (0 ≤ row < rows).
int row_block_owner(std::int64_t rows, int parts, std::int64_t row);

class RowRedistribution {
 public:
  RowRedistribution() = default;
  /// `global_ids`: the global row of each of this rank's rows, or −1 for a row it does not send (a ghost node
  /// that another rank owns). Every global row in [0, global_rows) must appear on exactly one rank, once;
  /// otherwise every rank throws std::invalid_argument. Collective.
  RowRedistribution(const Communicator& comm, std::span<const std::int64_t> global_ids, std::int64_t global_rows);

  /// Moves `rows` (one row of `row_bytes` bytes per entry of global_ids, in that order) to the block owners;
  /// `block` receives this rank's block in global order (block().count rows). Collective, same row_bytes on
  /// every rank.
  void move(std::span<const char> rows, std::size_t row_bytes, std::span<char> block) const;

  /// move() for arrays of T with `components` values per row; returns this rank's block.
  template <class T>
  std::vector<T> move(std::span<const T> rows, int components) const {
    std::vector<T> out(static_cast<std::size_t>(block_.count) * components);
    move({reinterpret_cast<const char*>(rows.data()), rows.size() * sizeof(T)}, components * sizeof(T),
         {reinterpret_cast<char*>(out.data()), out.size() * sizeof(T)});
    return out;
  }

  const RowBlock& block() const { return block_; }  ///< this rank's rows of the global array
  std::int64_t global_rows() const { return global_rows_; }
  std::size_t num_local_rows() const { return local_rows_; }  ///< entries of global_ids, sent or not

 private:
  MPI_Comm comm_ = MPI_COMM_SELF;
  int size_ = 1;
  std::int64_t global_rows_ = 0;
  std::size_t local_rows_ = 0;
  RowBlock block_;
  std::vector<std::int32_t> send_order_;          ///< local row of each sent row, grouped by destination rank
  std::vector<int> send_counts_, send_displs_;    ///< rows per destination rank
  std::vector<int> recv_counts_, recv_displs_;    ///< rows per source rank
  std::vector<std::int32_t> recv_position_;       ///< row within the block of each received row
  mutable std::vector<char> send_buffer_, recv_buffer_;  ///< grow to the widest row once, then reused
};

}  // namespace meniscus
