// SPDX-License-Identifier: MIT
// Bilinear quad4 and trilinear hex8 maps from the reference cell [-1, 1]^d, in gmsh node order.
//
//   x(ξ) = Σ_a N_a(ξ) x_a,   N_a(ξ) = 2^-d Π_i (1 + ξ_i ξ_i^a),   J_ij = ∂x_i/∂ξ_j = Σ_a x_a,i ∂N_a/∂ξ_j
//
// The mesh checks (Jacobian sign) and the line probes (inverse map by Newton) need only this; the element
// library owns the integration kernels. gmsh order: quad counter-clockwise from (-1,-1); hex the bottom face
// (ζ = -1) counter-clockwise seen from +z, then the top face in the same order.
#pragma once
#include <array>

namespace meniscus::reference_cell {

/// Reference coordinates of the nodes, gmsh order.
inline constexpr std::array<std::array<double, 2>, 4> quad4_nodes{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
inline constexpr std::array<std::array<double, 3>, 8> hex8_nodes{
    {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}}};

/// Shape functions N_a(ξ) and their derivatives dN[a][j] = ∂N_a/∂ξ_j.
inline void quad4_shape(const std::array<double, 2>& xi, std::array<double, 4>& n,
                        std::array<std::array<double, 2>, 4>& dn) {
  for (int a = 0; a < 4; ++a) {
    const double sx = quad4_nodes[a][0], sy = quad4_nodes[a][1];
    const double fx = 1.0 + sx * xi[0], fy = 1.0 + sy * xi[1];
    n[a] = 0.25 * fx * fy;
    dn[a] = {0.25 * sx * fy, 0.25 * sy * fx};
  }
}

inline void hex8_shape(const std::array<double, 3>& xi, std::array<double, 8>& n,
                       std::array<std::array<double, 3>, 8>& dn) {
  for (int a = 0; a < 8; ++a) {
    const double sx = hex8_nodes[a][0], sy = hex8_nodes[a][1], sz = hex8_nodes[a][2];
    const double fx = 1.0 + sx * xi[0], fy = 1.0 + sy * xi[1], fz = 1.0 + sz * xi[2];
    n[a] = 0.125 * fx * fy * fz;
    dn[a] = {0.125 * sx * fy * fz, 0.125 * sy * fx * fz, 0.125 * sz * fx * fy};
  }
}

/// Jacobian matrix J_ij = Σ_a x[a][i] dN[a][j] (D = 2 or 3) and its determinant.
template <int D, int N>
inline std::array<std::array<double, D>, D> jacobian(const std::array<std::array<double, D>, N>& x,
                                                     const std::array<std::array<double, D>, N>& dn) {
  std::array<std::array<double, D>, D> j{};
  for (int a = 0; a < N; ++a)
    for (int r = 0; r < D; ++r)
      for (int c = 0; c < D; ++c) j[r][c] += x[a][r] * dn[a][c];
  return j;
}

inline double determinant(const std::array<std::array<double, 2>, 2>& j) {
  return j[0][0] * j[1][1] - j[0][1] * j[1][0];
}
inline double determinant(const std::array<std::array<double, 3>, 3>& j) {
  return j[0][0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1]) - j[0][1] * (j[1][0] * j[2][2] - j[1][2] * j[2][0]) +
         j[0][2] * (j[1][0] * j[2][1] - j[1][1] * j[2][0]);
}

}  // namespace meniscus::reference_cell
