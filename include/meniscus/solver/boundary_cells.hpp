// SPDX-License-Identifier: MIT
// The split of every block's cells into boundary cells (those touching a node that another rank shares) and
// interior cells, so that the exchange of the shared nodes' terms runs while the interior cells are computed:
//   boundary cells → NodalSum::begin → interior cells → NodalSum::finish.
// Only boundary cells have corners at shared nodes, so those terms are complete when the exchange starts.
//
// Each block holds the two subsets as runs of consecutive cells. After the partition a rank's boundary cells
// are scattered through its cells (one in twenty on a 40³ cube cut across its fastest index), and a pass over
// scattered cells misses the cache on every per-cell array: measured, a boundary cell then cost 2 (3D) to 4 (2D)
// times an interior one, and the 2-rank 3D step 10 % more. So the local cells are first reordered within
// each block, boundary cells first, both groups in global order; Distribution::cell_global, the facets' cells
// and the gmsh tags follow, so outputs, checkpoints and messages are unchanged. Nodes keep their order; the
// nodal sums add the corners in global cell order whatever the local order (core/corner_sum.hpp).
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
