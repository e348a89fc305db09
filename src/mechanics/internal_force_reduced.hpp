// SPDX-License-Identifier: MIT
// The internal force of one reduced-integration block (one point per cell), in chunks of cells on SIMD lanes:
// the same results, bit for bit, as the per-cell loop of internal_force.cpp, which calls it.
#pragma once

#include "meniscus/mechanics/internal_force.hpp"

namespace meniscus {

/// The cells `cells` of block `blk` (one point per cell): material update, nodal forces into `forces`, and the
/// block's terms of `s`, continued in increasing cell order.
void compute_reduced_block_forces(Model& m, const NodalSink& forces, int block_index, Block& blk, CellRange cells,
                                  double dt, double b1, MechanicsSums& s);

}  // namespace meniscus
