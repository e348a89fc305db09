// SPDX-License-Identifier: MIT
#include "meniscus/parallel/nodal_sum.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace meniscus {

NodalSum::NodalSum(const Communicator& comm, CornerGather gather, std::span<const std::int32_t> corner_nodes,
                   std::span<const std::int64_t> cell_global,
                   std::span<const std::int64_t> node_global, std::span<const std::uint8_t> node_owned,
                   std::span<const std::int32_t> shared_nodes, const std::vector<std::vector<int>>& shared_ranks)
    : comm_(comm.raw()), gather_(std::move(gather)) {
  const int rank = comm.rank();
  const int num_nodes = static_cast<int>(gather_.start.size()) - 1;
  const int npe = gather_.nodes_per_cell;
  // The interface: shared nodes, then every node of a cell that touches one.
  interface_flags_.assign(num_nodes, 0);
  for (std::int32_t i : shared_nodes) interface_flags_[i] = 2;
  for (std::int32_t i : shared_nodes)
    for (std::int32_t k = gather_.start[i]; k < gather_.start[i + 1]; ++k) {
      const std::int32_t cell = gather_.corner[k] / npe;
      for (int a = 0; a < npe; ++a) {
        std::uint8_t& flag = interface_flags_[corner_nodes[static_cast<std::size_t>(cell) * npe + a]];
        if (flag == 0) flag = 1;
      }
    }
  for (int i = 0; i < num_nodes; ++i) {
    if (interface_flags_[i] == 2) continue;
    unshared_nodes_.push_back(i);
    if (interface_flags_[i] == 1) unshared_interface_.push_back(i);
  }
  for (std::uint8_t& flag : interface_flags_) flag = flag != 0;
  if (shared_nodes.empty()) return;
  shared_nodes_.assign(shared_nodes.begin(), shared_nodes.end());
  std::vector<int> index_of_rank(comm.size(), -1);
  for (const auto& ranks : shared_ranks)
    for (int r : ranks)
      if (r != rank && index_of_rank[r] < 0) index_of_rank[r] = 0, neighbours_.push_back(Neighbour{r, {}, 0});
  std::sort(neighbours_.begin(), neighbours_.end(), [](const Neighbour& a, const Neighbour& b) { return a.rank < b.rank; });
  for (std::size_t k = 0; k < neighbours_.size(); ++k) index_of_rank[neighbours_[k].rank] = static_cast<int>(k);

  // This rank's terms of each shared node with their keys, and the key lists every neighbour is told.
  struct Keyed { std::int64_t key; Term term; };
  std::vector<std::vector<Keyed>> merged(shared_nodes_.size());
  std::vector<std::vector<std::int64_t>> keys_out(neighbours_.size());
  for (std::size_t s = 0; s < shared_nodes_.size(); ++s) {
    const std::int32_t i = shared_nodes_[s];
    std::vector<Keyed>& mine = merged[s];
    if (node_owned[i]) mine.push_back({-1, {Term::own, -1, i}});
    for (std::int32_t k = gather_.start[i]; k < gather_.start[i + 1]; ++k) {
      const std::int32_t slot = gather_.corner[k];
      mine.push_back({cell_global[slot / npe], {Term::corner, -1, slot}});
    }
    for (int r : shared_ranks[s]) {
      if (r == rank) continue;
      const int q = index_of_rank[r];
      keys_out[q].push_back(static_cast<std::int64_t>(mine.size()));
      for (const Keyed& t : mine) {
        keys_out[q].push_back(t.key);
        neighbours_[q].send.push_back(t.term);
      }
    }
  }
  // Exchange the key lists (sizes first).
  const std::size_t nn = neighbours_.size();
  std::vector<std::int64_t> size_in(nn), size_out(nn);
  std::vector<MPI_Request> req(2 * nn);
  for (std::size_t q = 0; q < nn; ++q) {
    size_out[q] = static_cast<std::int64_t>(keys_out[q].size());
    MPI_Irecv(&size_in[q], 1, MPI_INT64_T, neighbours_[q].rank, 8, comm_, &req[q]);
    MPI_Isend(&size_out[q], 1, MPI_INT64_T, neighbours_[q].rank, 8, comm_, &req[nn + q]);
  }
  MPI_Waitall(static_cast<int>(2 * nn), req.data(), MPI_STATUSES_IGNORE);
  std::vector<std::vector<std::int64_t>> keys_in(nn);
  for (std::size_t q = 0; q < nn; ++q) {
    keys_in[q].resize(size_in[q]);
    MPI_Irecv(keys_in[q].data(), static_cast<int>(size_in[q]), MPI_INT64_T, neighbours_[q].rank, 9, comm_, &req[q]);
    MPI_Isend(keys_out[q].data(), static_cast<int>(size_out[q]), MPI_INT64_T, neighbours_[q].rank, 9, comm_, &req[nn + q]);
  }
  MPI_Waitall(static_cast<int>(2 * nn), req.data(), MPI_STATUSES_IGNORE);
  // A neighbour lists the nodes it shares with this rank in the same (increasing global) order.
  std::vector<std::size_t> read(nn, 0);
  for (std::size_t s = 0; s < shared_nodes_.size(); ++s) {
    for (int r : shared_ranks[s]) {
      if (r == rank) continue;
      const int q = index_of_rank[r];
      const std::vector<std::int64_t>& in = keys_in[q];
      const std::int64_t count = in.at(read[q]++);
      for (std::int64_t t = 0; t < count; ++t)
        merged[s].push_back({in.at(read[q]++), {Term::received, q, neighbours_[q].receive_count++}});
    }
    std::vector<Keyed>& all = merged[s];
    std::sort(all.begin(), all.end(), [](const Keyed& a, const Keyed& b) { return a.key < b.key; });
    for (std::size_t t = 0; t < all.size(); ++t)
      if ((t == 0) != (all[t].key == -1) || (t > 0 && all[t].key == all[t - 1].key))
        throw std::logic_error("NodalSum: shared node " + std::to_string(node_global[shared_nodes_[s]]) +
                               " does not have exactly one owner and distinct cells across its ranks");
  }
  for (std::size_t q = 0; q < nn; ++q)
    if (read[q] != keys_in[q].size()) throw std::logic_error("NodalSum: the ranks disagree on their shared nodes");
  shared_start_.push_back(0);
  for (const auto& all : merged) {
    for (const Keyed& t : all) shared_terms_.push_back(t.term);
    shared_start_.push_back(static_cast<std::int32_t>(shared_terms_.size()));
  }
  send_.resize(nn);
  recv_.resize(nn);
  for (std::size_t q = 0; q < nn; ++q) {
    send_[q].assign(neighbours_[q].send.size() * max_components, 0.0);
    recv_[q].assign(static_cast<std::size_t>(neighbours_[q].receive_count) * max_components, 0.0);
  }
  requests_.assign(2 * nn, MPI_REQUEST_NULL);
}

void NodalSum::begin(const double* corner, const double* nodal, int comps, int stride) {
  // The pairing is checked on one rank too, so a misuse shows in serial runs and tests, not only under mpirun.
  if (in_flight_ != 0 || comps < 1 || comps > max_components)
    throw std::logic_error("NodalSum::begin: an exchange is already in flight, or " + std::to_string(comps) +
                           " components exceed the buffers");
  in_flight_ = comps;
  const std::size_t nn = neighbours_.size();
  // Receives first, so a neighbour's early send finds its buffer posted.
  for (std::size_t q = 0; q < nn; ++q)
    MPI_Irecv(recv_[q].data(), neighbours_[q].receive_count * comps, MPI_DOUBLE, neighbours_[q].rank, 7, comm_,
              &requests_[q]);
  for (std::size_t q = 0; q < nn; ++q) {
    const std::vector<Term>& terms = neighbours_[q].send;
    double* out = send_[q].data();
    for (std::size_t j = 0; j < terms.size(); ++j) {
      const double* src = terms[j].kind == Term::own ? nodal + static_cast<std::size_t>(terms[j].index) * stride
                                                     : corner + static_cast<std::size_t>(terms[j].index) * comps;
      for (int c = 0; c < comps; ++c) out[j * comps + c] = src[c];
    }
    MPI_Isend(out, static_cast<int>(terms.size()) * comps, MPI_DOUBLE, neighbours_[q].rank, 7, comm_,
              &requests_[nn + q]);
  }
}

void NodalSum::finish(const double* corner, double* nodal, int comps, int stride, Scope scope) {
  if (in_flight_ != comps)
    throw std::logic_error("NodalSum::finish: no exchange of " + std::to_string(comps) + " components was begun");
  in_flight_ = 0;
  // The nodes no other rank holds, while the messages travel (an empty interface list must not mean "all").
  const std::vector<std::int32_t>& local = scope == Scope::all ? unshared_nodes_ : unshared_interface_;
  if (!local.empty()) add_corners(gather_, corner, comps, nodal, stride, local);
  if (neighbours_.empty()) return;
  const std::size_t nn = neighbours_.size();
  MPI_Waitall(static_cast<int>(nn), requests_.data(), MPI_STATUSES_IGNORE);
  for (std::size_t s = 0; s < shared_nodes_.size(); ++s) {
    double* out = nodal + static_cast<std::size_t>(shared_nodes_[s]) * stride;
    double total[max_components];
    for (std::int32_t k = shared_start_[s]; k < shared_start_[s + 1]; ++k) {
      const Term& t = shared_terms_[k];
      const double* src = t.kind == Term::own      ? nodal + static_cast<std::size_t>(t.index) * stride
                          : t.kind == Term::corner ? corner + static_cast<std::size_t>(t.index) * comps
                                                   : recv_[t.neighbour].data() + static_cast<std::size_t>(t.index) * comps;
      for (int c = 0; c < comps; ++c) total[c] = k == shared_start_[s] ? src[c] : total[c] + src[c];
    }
    for (int c = 0; c < comps; ++c) out[c] = total[c];
  }
  // The send buffers are reused by the next begin.
  MPI_Waitall(static_cast<int>(nn), requests_.data() + nn, MPI_STATUSES_IGNORE);
}

}  // namespace meniscus
