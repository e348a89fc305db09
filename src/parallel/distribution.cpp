// SPDX-License-Identifier: MIT
#include "meniscus/parallel/distribution.hpp"

#include <metis.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace meniscus {

std::vector<int> partition_cells(const Mesh& mesh, int parts, std::span<const int> weights) {
  const int n = nodes_per_cell(mesh.kind);
  std::vector<idx_t> eptr, eind;
  eptr.push_back(0);
  for (const CellBlock& b : mesh.blocks) {
    for (std::int32_t v : b.cells_to_nodes) eind.push_back(v);
    for (int c = 0; c < b.num_cells(mesh.kind); ++c) eptr.push_back(eptr.back() + n);
  }
  idx_t ne = static_cast<idx_t>(eptr.size() - 1), nn = mesh.num_nodes(), np = parts;
  std::vector<int> part(ne, 0);
  if (parts <= 1 || ne == 0) return part;
  idx_t ncommon = mesh.kind == CellKind::quad4 ? 2 : 4;  // cells sharing a facet are neighbours
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1;
  options[METIS_OPTION_NUMBERING] = 0;
  std::vector<idx_t> vwgt(weights.begin(), weights.end());
  std::vector<idx_t> epart(ne), npart(nn);
  idx_t objval = 0;
  const int rc = METIS_PartMeshDual(&ne, &nn, eptr.data(), eind.data(), vwgt.empty() ? nullptr : vwgt.data(),
                                    nullptr, &ncommon, &np, nullptr, options, &objval, epart.data(), npart.data());
  if (rc != METIS_OK) throw std::runtime_error("METIS_PartMeshDual failed with code " + std::to_string(rc));
  for (idx_t i = 0; i < ne; ++i) part[i] = static_cast<int>(epart[i]);
  return part;
}

Mesh distribute_mesh(const Mesh& global, const Communicator& comm, Distribution& dist, std::span<const int> weights) {
  dist.rank = comm.rank();
  dist.size = comm.size();
  const int ncell = global.num_cells(), nnode = global.num_nodes();
  if (dist.size == 1) {
    dist.node_global.resize(nnode);
    dist.cell_global.resize(ncell);
    for (int i = 0; i < nnode; ++i) dist.node_global[i] = i;
    for (int i = 0; i < ncell; ++i) dist.cell_global[i] = i;
    dist.node_owned.assign(nnode, 1);
    dist.owned_nodes.resize(nnode);
    for (int i = 0; i < nnode; ++i) dist.owned_nodes[i] = i;
    return global;
  }
  std::vector<int> part(ncell, 0);
  if (comm.is_root()) part = partition_cells(global, dist.size, weights);
  MPI_Bcast(part.data(), ncell, MPI_INT, 0, comm.raw());

  const int n = nodes_per_cell(global.kind);
  std::vector<std::vector<int>> node_ranks(nnode);
  {
    int c = 0;
    for (const CellBlock& b : global.blocks)
      for (int k = 0; k < b.num_cells(global.kind); ++k, ++c)
        for (int a = 0; a < n; ++a) {
          auto& r = node_ranks[b.cells_to_nodes[static_cast<std::size_t>(k) * n + a]];
          if (std::find(r.begin(), r.end(), part[c]) == r.end()) r.push_back(part[c]);
        }
    for (auto& r : node_ranks) std::sort(r.begin(), r.end());
  }
  std::vector<std::int32_t> local_of_node(nnode, -1), local_of_cell(ncell, -1);
  for (int g = 0; g < nnode; ++g)
    if (std::binary_search(node_ranks[g].begin(), node_ranks[g].end(), dist.rank)) {
      local_of_node[g] = static_cast<std::int32_t>(dist.node_global.size());
      dist.node_global.push_back(g);
      dist.node_owned.push_back(node_ranks[g].front() == dist.rank);
      if (dist.node_owned.back()) dist.owned_nodes.push_back(local_of_node[g]);
    }
  Mesh local;
  local.kind = global.kind;
  for (std::int64_t g : dist.node_global) {
    for (int d = 0; d < 3; ++d) local.coordinates.push_back(global.coordinates[g * 3 + d]);
    if (!global.node_source_ids.empty()) local.node_source_ids.push_back(global.node_source_ids[g]);
  }
  int c = 0, first_local = 0;
  for (const CellBlock& b : global.blocks) {
    CellBlock lb;
    lb.name = b.name;
    lb.first_cell = first_local;
    for (int k = 0; k < b.num_cells(global.kind); ++k, ++c) {
      if (part[c] != dist.rank) continue;
      local_of_cell[c] = static_cast<std::int32_t>(dist.cell_global.size());
      dist.cell_global.push_back(c);
      for (int a = 0; a < n; ++a) lb.cells_to_nodes.push_back(local_of_node[b.cells_to_nodes[static_cast<std::size_t>(k) * n + a]]);
      if (!b.source_ids.empty()) lb.source_ids.push_back(b.source_ids[k]);
    }
    first_local += lb.num_cells(global.kind);
    local.blocks.push_back(std::move(lb));
  }
  const int nf = nodes_per_facet(global.kind);
  for (const FacetSet& fs : global.facet_sets) {
    FacetSet lf{fs.name, {}, {}};
    for (std::size_t f = 0; f < fs.facets_to_cells.size(); ++f) {
      const std::int32_t lc = local_of_cell[fs.facets_to_cells[f]];
      if (lc < 0) continue;
      for (int a = 0; a < nf; ++a) lf.facets_to_nodes.push_back(local_of_node[fs.facets_to_nodes[f * nf + a]]);
      lf.facets_to_cells.push_back(lc);
    }
    local.facet_sets.push_back(std::move(lf));
  }
  for (const NodeSet& ns : global.node_sets) {
    NodeSet ln{ns.name, {}};
    for (std::int32_t g : ns.nodes)
      if (local_of_node[g] >= 0) ln.nodes.push_back(local_of_node[g]);
    local.node_sets.push_back(std::move(ln));
  }
  for (std::size_t i = 0; i < dist.node_global.size(); ++i) {
    const std::vector<int>& ranks = node_ranks[dist.node_global[i]];
    if (ranks.size() < 2) continue;
    dist.shared_nodes.push_back(static_cast<std::int32_t>(i));
    dist.shared_ranks.push_back(ranks);
  }
  return local;
}

std::vector<char> gather_rows(const Communicator& comm, std::span<const char> rows, std::size_t row_bytes,
                              std::span<const std::int64_t> global_ids, std::int64_t global_rows) {
  const int size = comm.size();
  std::vector<char> out;
  if (size == 1) {
    out.assign(static_cast<std::size_t>(global_rows) * row_bytes, 0);
    for (std::size_t i = 0; i < global_ids.size(); ++i)
      std::memcpy(&out[static_cast<std::size_t>(global_ids[i]) * row_bytes], &rows[i * row_bytes], row_bytes);
    return out;
  }
  const int count = static_cast<int>(global_ids.size());
  std::vector<int> counts(size), displs(size), bcounts(size), bdispls(size);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm.raw());
  std::int64_t total = 0;
  for (int r = 0; r < size; ++r) {
    displs[r] = static_cast<int>(total);
    bcounts[r] = static_cast<int>(counts[r] * row_bytes);
    bdispls[r] = static_cast<int>(total * static_cast<std::int64_t>(row_bytes));
    total += counts[r];
  }
  std::vector<std::int64_t> ids(comm.is_root() ? total : 0);
  std::vector<char> data(comm.is_root() ? total * row_bytes : 0);
  MPI_Gatherv(global_ids.data(), count, MPI_INT64_T, ids.data(), counts.data(), displs.data(), MPI_INT64_T, 0, comm.raw());
  MPI_Gatherv(rows.data(), static_cast<int>(count * row_bytes), MPI_BYTE, data.data(), bcounts.data(), bdispls.data(),
              MPI_BYTE, 0, comm.raw());
  if (comm.is_root()) {
    out.assign(static_cast<std::size_t>(global_rows) * row_bytes, 0);
    for (std::int64_t i = 0; i < total; ++i)
      std::memcpy(&out[static_cast<std::size_t>(ids[i]) * row_bytes], &data[static_cast<std::size_t>(i) * row_bytes], row_bytes);
  }
  return out;
}

std::vector<std::vector<char>> gather_blobs(const Communicator& comm, const std::vector<char>& blob) {
  const int size = comm.size();
  if (size == 1) return {blob};
  const int n = static_cast<int>(blob.size());
  std::vector<int> counts(size), displs(size);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm.raw());
  int total = 0;
  for (int r = 0; r < size; ++r) displs[r] = total, total += counts[r];
  std::vector<char> all(comm.is_root() ? total : 0);
  MPI_Gatherv(blob.data(), n, MPI_BYTE, all.data(), counts.data(), displs.data(), MPI_BYTE, 0, comm.raw());
  std::vector<std::vector<char>> out;
  if (comm.is_root())
    for (int r = 0; r < size; ++r) out.emplace_back(all.begin() + displs[r], all.begin() + displs[r] + counts[r]);
  return out;
}

}  // namespace meniscus
