// SPDX-License-Identifier: MIT
// The reference cells [-1, 1]^D of the bilinear quad4 and the trilinear hex8, in gmsh node order, and their
// isoparametric map x(ξ) = Σ_a N_a(ξ) x_a with Jacobian J_ij = ∂x_i/∂ξ_j = Σ_a x_a,i ∂N_a/∂ξ_j. The one
// shape-function module: the mesh checks (sign of det J), the line probes (inverse map by Newton) and the
// element library (gradients at the integration points) all use it.
//
//   quad4:  N_a = ¼ (1 + ξ_a ξ)(1 + η_a η),            nodes (−1,−1) (1,−1) (1,1) (−1,1)
//   hex8:   N_a = ⅛ (1 + ξ_a ξ)(1 + η_a η)(1 + ζ_a ζ),  bottom face (ζ = −1) counter-clockwise, then top face
//
// Hourglass base vectors (Flanagan & Belytschko 1981, IJNME 17:679): the bilinear/trilinear terms ξη, ηζ, ξζ, ξηζ
// evaluated at the nodes; they are orthogonal to every linear field, so hourglass forces vanish in a patch test.
#pragma once
#include <array>

namespace meniscus::shape {

template <int D> struct Reference;

template <> struct Reference<2> {
  static constexpr int nodes = 4;
  static constexpr int hourglass_modes = 1;
  static constexpr std::array<std::array<double, 2>, 4> xi{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
  static constexpr std::array<std::array<double, 4>, 1> hourglass{{{1, -1, 1, -1}}};
};

template <> struct Reference<3> {
  static constexpr int nodes = 8;
  static constexpr int hourglass_modes = 4;
  static constexpr std::array<std::array<double, 3>, 8> xi{
      {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}}};
  static constexpr std::array<std::array<double, 8>, 4> hourglass{{{1, 1, -1, -1, -1, -1, 1, 1},
                                                                    {1, -1, -1, 1, -1, 1, 1, -1},
                                                                    {1, -1, 1, -1, 1, -1, 1, -1},
                                                                    {-1, 1, -1, 1, 1, -1, 1, -1}}};
};

/// N_a at the reference point p.
template <int D>
inline void values(const double* p, double* N) {
  using R = Reference<D>;
  for (int a = 0; a < R::nodes; ++a) {
    double v = 1.0;
    for (int d = 0; d < D; ++d) v *= 0.5 * (1.0 + R::xi[a][d] * p[d]);
    N[a] = v;
  }
}

/// ∂N_a/∂ξ_d at the reference point p, stored dN[a*D + d].
template <int D>
inline void reference_gradients(const double* p, double* dN) {
  using R = Reference<D>;
  for (int a = 0; a < R::nodes; ++a)
    for (int d = 0; d < D; ++d) {
      double v = 0.5 * R::xi[a][d];
      for (int e = 0; e < D; ++e)
        if (e != d) v *= 0.5 * (1.0 + R::xi[a][e] * p[e]);
      dN[a * D + d] = v;
    }
}

/// J[i][j] = ∂x_i/∂ξ_j from the reference gradients dN[a*D + j] and node coordinates x[a*3 + i].
template <int D>
inline void jacobian(const double* x, const double* dN, double (&J)[D][D]) {
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) J[i][j] = 0.0;
  for (int a = 0; a < Reference<D>::nodes; ++a)
    for (int i = 0; i < D; ++i)
      for (int j = 0; j < D; ++j) J[i][j] += x[a * 3 + i] * dN[a * D + j];
}

template <int D>
inline double determinant(const double (&J)[D][D]) {
  if constexpr (D == 2) {
    return J[0][0] * J[1][1] - J[0][1] * J[1][0];
  } else {
    return J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) - J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
           J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
  }
}

/// Physical gradients b[a*D + d] = ∂N_a/∂x_d at reference point p of the cell with node coordinates x[a*3 + d].
/// Returns det J (negative or zero for an inverted or degenerate cell).
template <int D>
inline double physical_gradients(const double* x, const double* p, double* b) {
  constexpr int n = Reference<D>::nodes;
  double dN[n * D];
  reference_gradients<D>(p, dN);
  double J[D][D];
  jacobian<D>(x, dN, J);
  double inv[D][D];
  const double det = determinant<D>(J);
  if constexpr (D == 2) {
    inv[0][0] = J[1][1] / det;
    inv[0][1] = -J[0][1] / det;
    inv[1][0] = -J[1][0] / det;
    inv[1][1] = J[0][0] / det;
  } else {
    inv[0][0] = (J[1][1] * J[2][2] - J[1][2] * J[2][1]) / det;
    inv[0][1] = (J[0][2] * J[2][1] - J[0][1] * J[2][2]) / det;
    inv[0][2] = (J[0][1] * J[1][2] - J[0][2] * J[1][1]) / det;
    inv[1][0] = (J[1][2] * J[2][0] - J[1][0] * J[2][2]) / det;
    inv[1][1] = (J[0][0] * J[2][2] - J[0][2] * J[2][0]) / det;
    inv[1][2] = (J[0][2] * J[1][0] - J[0][0] * J[1][2]) / det;
    inv[2][0] = (J[1][0] * J[2][1] - J[1][1] * J[2][0]) / det;
    inv[2][1] = (J[0][1] * J[2][0] - J[0][0] * J[2][1]) / det;
    inv[2][2] = (J[0][0] * J[1][1] - J[0][1] * J[1][0]) / det;
  }
  // ∂N/∂x_d = Σ_j ∂N/∂ξ_j ∂ξ_j/∂x_d, with ∂ξ/∂x = J⁻¹.
  for (int a = 0; a < n; ++a)
    for (int d = 0; d < D; ++d) {
      double v = 0.0;
      for (int j = 0; j < D; ++j) v += dN[a * D + j] * inv[j][d];
      b[a * D + d] = v;
    }
  return det;
}

/// 2-point Gauss–Legendre points per direction: the full-integration rule (2×2, 2×2×2), weights 1.
template <int D>
inline std::array<double, D> gauss_point(int q) {
  constexpr double g = 0.57735026918962576451;  // 1/√3
  std::array<double, D> p{};
  for (int d = 0; d < D; ++d) p[d] = Reference<D>::xi[q][d] * g;
  return p;
}

}  // namespace meniscus::shape
