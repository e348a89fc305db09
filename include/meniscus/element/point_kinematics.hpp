// SPDX-License-Identifier: MIT
// Small-strain kinematics at an integration point, shared by the explicit internal force and the implicit
// residual so that both see the same strain and the same point temperature:
//
//   ε = sym(Σ_a u_a ⊗ b_a)   (+ ε_zz = e_z, the out-of-plane strain of generalized plane strain, in 2D)
//   T_q = Σ_a N_a(ξ_q) T_a   at the 2^D Gauss points of full integration (reduced integration: the cell mean)
#pragma once

#include "meniscus/core/voigt.hpp"
#include "meniscus/mesh/reference_cell.hpp"

namespace meniscus {

/// ε from the gradients b[a*D + j] = ∂N_a/∂x_j at the point and the cell's displacements ue[a*3 + i] (tensor
/// shear components, Voigt xx yy zz yz xz xy).
template <int D>
inline Voigt6 small_strain(const double* b, const double* ue, double ez) {
  constexpr int n = shape::Reference<D>::nodes;
  double g[3][3] = {};  // displacement gradient ∂u_i/∂x_j
  for (int a = 0; a < n; ++a)
    for (int i = 0; i < D; ++i)
      for (int j = 0; j < D; ++j) g[i][j] += ue[a * 3 + i] * b[a * D + j];
  if constexpr (D == 2) {
    return {g[0][0], g[1][1], ez, 0.0, 0.0, 0.5 * (g[0][1] + g[1][0])};
  } else {
    return {g[0][0], g[1][1], g[2][2], 0.5 * (g[1][2] + g[2][1]), 0.5 * (g[0][2] + g[2][0]), 0.5 * (g[0][1] + g[1][0])};
  }
}

/// N_a at the 2^D Gauss points: N[q][a].
template <int D>
struct GaussShape {
  double N[1 << D][1 << D];
  GaussShape() {
    for (int q = 0; q < (1 << D); ++q) {
      const auto p = shape::gauss_point<D>(q);
      shape::values<D>(p.data(), N[q]);
    }
  }
};

template <int D>
inline const GaussShape<D>& gauss_shape() {
  static const GaussShape<D> g;
  return g;
}

}  // namespace meniscus
