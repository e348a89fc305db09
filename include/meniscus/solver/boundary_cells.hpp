// SPDX-License-Identifier: MIT
// The order of a rank's cells for the overlapped passes (model/cell_subset.hpp): boundary cells (those touching a
// node another rank shares) first, then the interior cells.
//
// After the partition a rank's boundary cells are scattered through its cells (one in twenty on a 40³ cube cut
// across its fastest index), and a pass over scattered cells misses the cache on every per-cell array
// (docs/parallel.md has the measured cost). So the local cells are reordered within each block, boundary cells
// first, both groups in global order; Distribution::cell_global, the facets' cells and the gmsh tags follow, so
// outputs, checkpoints and messages are unchanged. Nodes keep their order; the nodal sums add the corners in
// global cell order whatever the local order (core/corner_sum.hpp).
#pragma once
#include <cstdint>
#include <span>

#include "meniscus/mesh/mesh.hpp"
#include "meniscus/parallel/distribution.hpp"

namespace meniscus {

/// Reorders the cells of each block of this rank's mesh `local` so that those touching a node of
/// dist.shared_nodes come first, both groups keeping their order; dist.cell_global, the facet sets'
/// cells and the blocks' gmsh tags follow. Returns `local` unchanged on a rank that shares no node.
Mesh order_boundary_cells_first(Mesh local, Distribution& dist);

}  // namespace meniscus
