// SPDX-License-Identifier: MIT
// Geometric validity of cells: the isoparametric map must be one-to-one, det J > 0.
//
// For a bilinear quad det J is affine in (ξ, η), so its sign at the four corners decides the whole cell; for a
// trilinear hex it is not, so we test the 8 corners, the 2×2×2 Gauss points and the centre (the points where
// the element kernels evaluate it). det J ≤ ε·ℓ^d, with ℓ the mean edge length and ε = 1e-10, is "degenerate"
// (collapsed edge or face) when |det J| is that small and "inverted" when it is negative.
#pragma once
#include "meniscus/mesh/mesh.hpp"

namespace meniscus {

/// Throws InputError naming the block, the gmsh element tag, the point and det J of the first bad cell.
void check_cells(const Mesh& mesh);

/// Smallest det J over the check points of one cell, divided by ℓ^d (scale-free; 1/2^d·(1/ℓ^d·area) for a
/// square/cube of side ℓ, i.e. 0.25 and 0.125). `nodes` are the cell's global node numbers.
double min_scaled_jacobian(const Mesh& mesh, const std::int32_t* nodes);

}  // namespace meniscus
