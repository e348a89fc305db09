// SPDX-License-Identifier: MIT
// Element residuals and tangents of the implicit mechanics and heat (equations in the header).
#include "meniscus/element/element_stiffness.hpp"

#include <cstddef>

#include "meniscus/element/point_kinematics.hpp"

namespace meniscus {
namespace {

/// The engineering B column of displacement component i of a node: up to three (Voigt row, gradient component)
/// pairs, e.g. u_x enters ε_xx through b_x, γ_xz through b_z and γ_xy through b_y.
struct BColumn {
  int count;
  int row[3];
  int grad[3];
};
constexpr BColumn b_columns_3d[3] = {{3, {0, 4, 5}, {0, 2, 1}}, {3, {1, 3, 5}, {1, 2, 0}}, {3, {2, 3, 4}, {2, 1, 0}}};
constexpr BColumn b_columns_2d[2] = {{2, {0, 5, 0}, {0, 1, 0}}, {2, {1, 5, 0}, {1, 0, 0}}};

template <int D>
void add_stiffness(const CellGeometry& g, const double* tangent, double khg, bool gps, double* K) {
  const int n = g.nodes;
  const int nd = n * D + (gps ? 1 : 0);
  const BColumn* cols = D == 3 ? b_columns_3d : b_columns_2d;
  constexpr int max_dofs = 8 * 3 + 1;
  for (int q = 0; q < g.points; ++q) {
    const double* b = g.gradient + static_cast<std::size_t>(q) * n * D;
    const double w = g.weight[q];
    const double* d = tangent + static_cast<std::size_t>(q) * 36;
    // DB[r][col] = Σ_s D_rs B_s,col, built from the sparse columns of B
    double db[6][max_dofs];
    for (int a = 0; a < n; ++a)
      for (int i = 0; i < D; ++i) {
        const BColumn& c = cols[i];
        const int col = a * D + i;
        for (int r = 0; r < 6; ++r) {
          double v = 0.0;
          for (int k = 0; k < c.count; ++k) v += d[r * 6 + c.row[k]] * b[a * D + c.grad[k]];
          db[r][col] = v;
        }
      }
    if (gps)
      for (int r = 0; r < 6; ++r) db[r][nd - 1] = d[r * 6 + 2];  // ∂ε_zz/∂e_z = 1
    // K[row][col] += w Σ_r B_r,row DB[r][col]
    for (int a = 0; a < n; ++a)
      for (int i = 0; i < D; ++i) {
        const BColumn& c = cols[i];
        double* krow = K + static_cast<std::size_t>(a * D + i) * nd;
        for (int k = 0; k < c.count; ++k) {
          const double s = w * b[a * D + c.grad[k]];
          const double* dbr = db[c.row[k]];
          for (int col = 0; col < nd; ++col) krow[col] += s * dbr[col];
        }
      }
    if (gps) {
      double* krow = K + static_cast<std::size_t>(nd - 1) * nd;
      for (int col = 0; col < nd; ++col) krow[col] += w * db[2][col];
    }
  }
  // hourglass: k_hg Σ_k γ_k,a γ_k,b on each displacement component
  for (int k = 0; k < g.hourglass_modes; ++k) {
    const double* gam = g.hourglass + static_cast<std::size_t>(k) * n;
    for (int a = 0; a < n; ++a)
      for (int bb = 0; bb < n; ++bb) {
        const double v = khg * gam[a] * gam[bb];
        for (int i = 0; i < D; ++i) K[static_cast<std::size_t>(a * D + i) * nd + bb * D + i] += v;
      }
  }
}

template <int D>
void add_residual(const CellGeometry& g, const Voigt6* stress, double khg, const double* ue, bool gps, double* re) {
  const int n = g.nodes;
  // f_a,i += w Σ_j σ_ij b_a,j: the explicit kernel's arithmetic, so that r = −f_explicit bit for bit per cell
  for (int q = 0; q < g.points; ++q) {
    const double* b = g.gradient + static_cast<std::size_t>(q) * n * D;
    const double w = g.weight[q];
    const Voigt6& st = stress[q];
    const double S[3][3] = {{st[0], st[5], st[4]}, {st[5], st[1], st[3]}, {st[4], st[3], st[2]}};
    for (int a = 0; a < n; ++a)
      for (int i = 0; i < D; ++i) {
        double t = 0.0;
        for (int j = 0; j < D; ++j) t += S[i][j] * b[a * D + j];
        re[a * D + i] += w * t;
      }
    if (gps) re[n * D] += w * st[2];
  }
  for (int k = 0; k < g.hourglass_modes; ++k) {
    const double* gam = g.hourglass + static_cast<std::size_t>(k) * n;
    for (int d = 0; d < D; ++d) {
      double qk = 0.0;
      for (int a = 0; a < n; ++a) qk += gam[a] * ue[a * 3 + d];
      for (int a = 0; a < n; ++a) re[a * D + d] += khg * gam[a] * qk;
    }
  }
}

template <int D>
Voigt6 strain(const CellGeometry& g, int q, const double* ue, double ez) {
  return small_strain<D>(g.gradient + static_cast<std::size_t>(q) * g.nodes * D, ue, ez);
}

}  // namespace

CellGeometry cell_geometry(const ElementGeometry& g, int c) {
  CellGeometry v;
  v.dim = g.dim;
  v.nodes = g.nodes;
  v.points = g.points;
  v.hourglass_modes = g.hourglass_modes;
  const auto cell = static_cast<std::size_t>(c);
  v.gradient = g.gradient.data() + cell * g.points * g.nodes * g.dim;
  v.weight = g.point_weight.data() + cell * g.points;
  v.hourglass = g.hourglass_modes > 0 ? g.hourglass.data() + cell * g.hourglass_modes * g.nodes : nullptr;
  v.hourglass_scale = g.hourglass_scale[cell];
  v.conduction = g.conduction.data() + cell * (g.nodes * (g.nodes - 1) / 2);
  return v;
}

Voigt6 cell_strain(const CellGeometry& g, int q, const double* ue, double ez) {
  return g.dim == 2 ? strain<2>(g, q, ue, ez) : strain<3>(g, q, ue, 0.0);
}

void add_element_residual(const CellGeometry& g, const Voigt6* stress, double khg, const double* ue, bool gps,
                          double* re) {
  if (g.dim == 2)
    add_residual<2>(g, stress, khg, ue, gps, re);
  else
    add_residual<3>(g, stress, khg, ue, false, re);
}

void add_element_stiffness(const CellGeometry& g, const double* tangent, double khg, bool gps, double* Ke) {
  if (g.dim == 2)
    add_stiffness<2>(g, tangent, khg, gps, Ke);
  else
    add_stiffness<3>(g, tangent, khg, false, Ke);
}

void add_element_conduction(const CellGeometry& g, double k, double dk, const double* Te, double* re, double* Je) {
  const int n = g.nodes;
  // q_a = Σ_b c_ab (T_b − T_a) = −(G T)_a, in the explicit kernel's order, then r_a = −k q_a
  double q[8] = {};
  const double* pair = g.conduction;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const double flow = *pair++ * (Te[b] - Te[a]);
      q[a] += flow;
      q[b] -= flow;
    }
  for (int a = 0; a < n; ++a) re[a] -= q[a] * k;
  if (!Je) return;
  pair = g.conduction;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const double c = k * *pair++;  // k G_ab = −k c_ab, and each pair adds k c_ab to both diagonals
      Je[a * n + b] -= c;
      Je[b * n + a] -= c;
      Je[a * n + a] += c;
      Je[b * n + b] += c;
    }
  const double s = dk / n;  // ∂k(T̄)/∂T_b = k′/n for every b
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) Je[a * n + b] -= s * q[a];
}

}  // namespace meniscus
