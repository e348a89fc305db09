// SPDX-License-Identifier: MIT
#include "meniscus/model/cell_subset.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "meniscus/model/model.hpp"

namespace meniscus {

void split_boundary_cells(Model& m, std::span<const std::int32_t> shared_nodes) {
  std::vector<std::uint8_t> shared(m.num_nodes, 0);
  for (std::int32_t i : shared_nodes) shared[i] = 1;
  for (Block& b : m.blocks) {
    const int n = b.geometry.nodes;
    b.boundary_cells.clear();
    b.interior_cells.clear();
    for (int c = 0; c < b.num_cells(); ++c) {
      const std::int32_t* nodes = b.nodes_of(c);
      bool boundary = false;
      for (int a = 0; a < n; ++a) boundary = boundary || shared[nodes[a]];
      std::vector<CellRange>& runs = boundary ? b.boundary_cells : b.interior_cells;
      if (!runs.empty() && runs.back().end == c)
        ++runs.back().end;
      else
        runs.push_back({c, c + 1});
    }
  }
}

std::span<const CellRange> cells_of(const Block& b, CellSubset subset, const CellRange& whole) {
  if (subset == CellSubset::all) return {&whole, 1};
  // A pass over a subset of a block never split would silently skip every cell.
  if (b.boundary_cells.empty() && b.interior_cells.empty() && b.num_cells() > 0)
    throw std::logic_error("block '" + b.name + "': its cells were never split into boundary and interior");
  return subset == CellSubset::boundary ? std::span<const CellRange>(b.boundary_cells)
                                        : std::span<const CellRange>(b.interior_cells);
}

}  // namespace meniscus
