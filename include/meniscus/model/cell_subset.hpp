// SPDX-License-Identifier: MIT
// Which cells of every block a kernel pass covers. When partitioned, boundary cells touch a node that another
// rank shares: a pass computes them first, starts the exchange of those nodes' terms, computes the interior
// cells while it is in flight and then finishes it (solver/nodal_exchange.hpp). The split is set once after the
// domain decomposition (solver/boundary_cells.hpp orders each block's cells, boundary cells first).
#pragma once
#include <cstdint>
#include <span>

namespace meniscus {

struct Block;
struct Model;

/// Consecutive cells [begin, end) of a block.
struct CellRange {
  int begin = 0, end = 0;
};

enum class CellSubset { all, boundary, interior };

/// The runs of `block`'s cells in `subset`; `all` is the one run `whole` (= {0, cells}, kept by the caller).
std::span<const CellRange> cells_of(const Block& block, CellSubset subset, const CellRange& whole);

/// Sets every block's boundary_cells and interior_cells from the local nodes another rank shares (increasing).
void split_boundary_cells(Model& model, std::span<const std::int32_t> shared_nodes);

}  // namespace meniscus
