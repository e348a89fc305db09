// SPDX-License-Identifier: MIT
#include "meniscus/solver/output_rows.hpp"

#include <cstring>

namespace meniscus {
namespace {

std::vector<double> as_doubles(const std::vector<char>& bytes) {
  std::vector<double> out(bytes.size() / sizeof(double));
  std::memcpy(out.data(), bytes.data(), bytes.size());
  return out;
}

}  // namespace

void OutputRows::plan(const Communicator& comm, const Distribution& dist, const Mesh& mesh) {
  // Owned nodes carry their global id; a ghost copy (−1) is written by its owner.
  std::vector<std::int64_t> ids(dist.node_global.size(), -1);
  for (int i : dist.owned_nodes) ids[i] = dist.node_global[i];
  node_rows_ = RowRedistribution(comm, ids, mesh.num_nodes());
  cell_rows_ = RowRedistribution(comm, dist.cell_global, mesh.num_cells());
}

std::vector<double> OutputRows::node_field(const std::vector<double>& local, int comps) const {
  return node_rows_.move<double>(local, comps);
}

std::vector<double> OutputRows::cell_field(const std::vector<double>& local, int comps) const {
  return cell_rows_.move<double>(local, comps);
}

std::vector<double> gather_node_field(const Communicator& comm, const Distribution& dist, const Mesh& mesh,
                                      const std::vector<double>& local, int comps) {
  std::vector<double> rows;
  std::vector<std::int64_t> ids;
  rows.reserve(dist.owned_nodes.size() * comps);
  for (int i : dist.owned_nodes) {
    for (int c = 0; c < comps; ++c) rows.push_back(local[static_cast<std::size_t>(i) * comps + c]);
    ids.push_back(dist.node_global[i]);
  }
  return as_doubles(gather_rows(comm, {reinterpret_cast<const char*>(rows.data()), rows.size() * sizeof(double)},
                                comps * sizeof(double), ids, mesh.num_nodes()));
}

std::vector<double> gather_cell_field(const Communicator& comm, const Distribution& dist, const Mesh& mesh,
                                      const std::vector<double>& local, int comps) {
  return as_doubles(gather_rows(comm, {reinterpret_cast<const char*>(local.data()), local.size() * sizeof(double)},
                                comps * sizeof(double), dist.cell_global, mesh.num_cells()));
}

}  // namespace meniscus
