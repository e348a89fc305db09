// SPDX-License-Identifier: MIT
// Block row distribution and the all-to-all that moves id-tagged rows to their block owners (row_blocks.hpp).
#include "meniscus/parallel/row_blocks.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace meniscus {

RowBlock row_block(std::int64_t rows, int parts, int part) {
  const std::int64_t first = part * rows / parts, last = (part + 1) * rows / parts;
  return {first, last - first};
}

int row_block_owner(std::int64_t rows, int parts, std::int64_t row) {
  // first(p) = ⌊p·N/P⌋ is non-decreasing in p: start from the guess ⌊(row·P + P − 1)/N⌋ and step to the part
  // whose range holds the row.
  int p = static_cast<int>(std::min<std::int64_t>(parts - 1, (row * parts + parts - 1) / rows));
  while (p > 0 && row_block(rows, parts, p).first > row) --p;
  while (p + 1 < parts && row_block(rows, parts, p + 1).first <= row) ++p;
  return p;
}

RowRedistribution::RowRedistribution(const Communicator& comm, std::span<const std::int64_t> global_ids,
                                     std::int64_t global_rows)
    : comm_(comm.raw()), size_(comm.size()), global_rows_(global_rows), local_rows_(global_ids.size()) {
  const int size = size_;
  block_ = row_block(global_rows, size, comm.rank());
  const auto n = static_cast<std::int64_t>(global_ids.size());
  bool bad = n > std::numeric_limits<std::int32_t>::max() ||
             block_.count > std::numeric_limits<std::int32_t>::max();

  // Destination of every sent row (−1: not sent); a counting sort groups them by destination, keeping the
  // local order.
  std::vector<int> dest(global_ids.size(), -1);
  send_counts_.assign(size, 0);
  std::size_t sent = 0;
  for (std::size_t i = 0; i < global_ids.size(); ++i) {
    const std::int64_t g = global_ids[i];
    if (g < 0) continue;
    if (g >= global_rows) {
      bad = true;
      continue;
    }
    dest[i] = row_block_owner(global_rows, size, g);
    ++send_counts_[dest[i]];
    ++sent;
  }
  send_displs_.assign(size, 0);
  for (int r = 1; r < size; ++r) send_displs_[r] = send_displs_[r - 1] + send_counts_[r - 1];
  send_order_.assign(sent, 0);
  std::vector<std::int64_t> send_ids(sent);
  {
    std::vector<int> next = send_displs_;
    for (std::size_t i = 0; i < global_ids.size(); ++i) {
      if (dest[i] < 0) continue;
      const int k = next[dest[i]]++;
      send_order_[k] = static_cast<std::int32_t>(i);
      send_ids[k] = global_ids[i];
    }
  }
  if (bad) send_counts_.assign(size, 0);  // still take part in the collectives below, with nothing to send

  recv_counts_.assign(size, 0);
  MPI_Alltoall(send_counts_.data(), 1, MPI_INT, recv_counts_.data(), 1, MPI_INT, comm_);
  recv_displs_.assign(size, 0);
  std::int64_t received = recv_counts_.empty() ? 0 : recv_counts_[0];
  for (int r = 1; r < size; ++r) {
    recv_displs_[r] = recv_displs_[r - 1] + recv_counts_[r - 1];
    received += recv_counts_[r];
  }
  std::vector<std::int64_t> recv_ids(static_cast<std::size_t>(received));
  MPI_Alltoallv(send_ids.data(), send_counts_.data(), send_displs_.data(), MPI_INT64_T, recv_ids.data(),
                recv_counts_.data(), recv_displs_.data(), MPI_INT64_T, comm_);

  // Exactly once: as many rows arrived as the block has, and none of them twice.
  bad = bad || received != block_.count;
  recv_position_.assign(recv_ids.size(), 0);
  std::vector<std::uint8_t> seen(bad ? 0 : static_cast<std::size_t>(block_.count), 0);
  for (std::size_t k = 0; k < recv_ids.size() && !bad; ++k) {
    const std::int64_t local = recv_ids[k] - block_.first;
    if (local < 0 || local >= block_.count || seen[local]) {
      bad = true;
      break;
    }
    seen[local] = 1;
    recv_position_[k] = static_cast<std::int32_t>(local);
  }
  if (comm.max(bad ? 1.0 : 0.0) > 0.0)
    throw std::invalid_argument("row redistribution: the global ids do not cover [0, " +
                                std::to_string(global_rows) + ") exactly once over the ranks");
}

void RowRedistribution::move(std::span<const char> rows, std::size_t row_bytes, std::span<char> block) const {
  if (rows.size() != local_rows_ * row_bytes ||
      block.size() != static_cast<std::size_t>(block_.count) * row_bytes)
    throw std::invalid_argument("row redistribution: the rows or the block have the wrong size");
  if (size_ == 1) {  // every row stays here: straight to its place, without the buffers
    for (std::size_t k = 0; k < send_order_.size(); ++k)
      std::memcpy(&block[static_cast<std::size_t>(recv_position_[k]) * row_bytes],
                  &rows[static_cast<std::size_t>(send_order_[k]) * row_bytes], row_bytes);
    return;
  }
  send_buffer_.resize(send_order_.size() * row_bytes);
  recv_buffer_.resize(block.size());
  for (std::size_t k = 0; k < send_order_.size(); ++k)
    std::memcpy(&send_buffer_[k * row_bytes], &rows[static_cast<std::size_t>(send_order_[k]) * row_bytes],
                row_bytes);
  // One row is one element of a contiguous type, so the counts and displacements of the plan stay in rows.
  MPI_Datatype row;
  MPI_Type_contiguous(static_cast<int>(row_bytes), MPI_BYTE, &row);
  MPI_Type_commit(&row);
  MPI_Alltoallv(send_buffer_.data(), send_counts_.data(), send_displs_.data(), row, recv_buffer_.data(),
                recv_counts_.data(), recv_displs_.data(), row, comm_);
  MPI_Type_free(&row);
  for (std::size_t k = 0; k < recv_position_.size(); ++k)
    std::memcpy(&block[static_cast<std::size_t>(recv_position_[k]) * row_bytes], &recv_buffer_[k * row_bytes],
                row_bytes);
}

}  // namespace meniscus
