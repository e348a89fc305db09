// SPDX-License-Identifier: MIT
#include "meniscus/solver/boundary_cells.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace meniscus {
namespace {

std::vector<std::uint8_t> flag_nodes(int num_nodes, std::span<const std::int32_t> nodes) {
  std::vector<std::uint8_t> flag(num_nodes, 0);
  for (std::int32_t i : nodes) flag[i] = 1;
  return flag;
}

bool touches(const std::int32_t* cell_nodes, int n, const std::vector<std::uint8_t>& flag) {
  bool any = false;
  for (int a = 0; a < n; ++a) any = any || flag[cell_nodes[a]];
  return any;
}

}  // namespace

Mesh order_boundary_cells_first(Mesh local, Distribution& dist) {
  const std::span<const std::int32_t> shared_nodes = dist.shared_nodes;
  if (shared_nodes.empty()) return local;
  const std::vector<std::uint8_t> shared = flag_nodes(local.num_nodes(), shared_nodes);
  const int n = nodes_per_cell(local.kind);
  std::vector<std::int32_t> new_of_old(local.num_cells());
  std::vector<std::int64_t> cell_global(dist.cell_global.size());
  std::vector<int> order;
  int first = 0;  // blocks are concatenated in the local cell numbering
  for (CellBlock& b : local.blocks) {
    const int nc = b.num_cells(local.kind);
    order.clear();
    for (const bool boundary : {true, false})
      for (int c = 0; c < nc; ++c)
        if (touches(&b.cells_to_nodes[static_cast<std::size_t>(c) * n], n, shared) == boundary) order.push_back(c);
    std::vector<std::int32_t> conn(b.cells_to_nodes.size());
    std::vector<std::int64_t> tags(b.source_ids.size());
    for (int k = 0; k < nc; ++k) {
      const int c = order[k];
      for (int a = 0; a < n; ++a)
        conn[static_cast<std::size_t>(k) * n + a] = b.cells_to_nodes[static_cast<std::size_t>(c) * n + a];
      if (!tags.empty()) tags[k] = b.source_ids[c];
      new_of_old[first + c] = first + k;
      cell_global[first + k] = dist.cell_global[first + c];
    }
    b.cells_to_nodes.swap(conn);
    b.source_ids.swap(tags);
    first += nc;
  }
  for (FacetSet& fs : local.facet_sets)
    for (std::int32_t& c : fs.facets_to_cells) c = new_of_old[c];
  dist.cell_global.swap(cell_global);
  return local;
}

}  // namespace meniscus
