// SPDX-License-Identifier: MIT
#include "meniscus/element/element_geometry.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <string>

#include "meniscus/core/error.hpp"
#include "meniscus/mesh/reference_cell.hpp"

namespace meniscus {
namespace {

template <int D>
void build(const Mesh& mesh, const CellBlock& block, Integration integration, ElementGeometry& g) {
  using R = shape::Reference<D>;
  constexpr int n = R::nodes;
  constexpr int ngauss = 1 << D;
  const bool reduced = integration == Integration::reduced;
  g.dim = D;
  g.nodes = n;
  g.points = reduced ? 1 : ngauss;
  g.hourglass_modes = reduced ? R::hourglass_modes : 0;
  g.cells = block.num_cells(mesh.kind);
  const int nc = g.cells;
  g.volume.assign(nc, 0.0);
  g.lumped_weight.assign(static_cast<size_t>(nc) * n, 0.0);
  g.gradient.assign(static_cast<size_t>(nc) * g.points * n * D, 0.0);
  g.point_weight.assign(static_cast<size_t>(nc) * g.points, 0.0);
  g.hourglass.assign(static_cast<size_t>(nc) * g.hourglass_modes * n, 0.0);
  g.hourglass_scale.assign(nc, 0.0);
  constexpr int npairs = n * (n - 1) / 2;
  g.conduction.assign(static_cast<size_t>(nc) * npairs, 0.0);
  g.stab_vol.assign(nc, 0.0);
  g.stab_dev.assign(nc, 0.0);
  g.stab_hourglass.assign(nc, 0.0);
  g.stab_thermal.assign(nc, 0.0);
  g.length.assign(nc, 0.0);

  constexpr int nv = D == 2 ? 3 : 6;  // Voigt size of the in-space strain
  for (int c = 0; c < nc; ++c) {
    double x[n * 3];
    for (int a = 0; a < n; ++a) {
      const int node = block.cells_to_nodes[static_cast<size_t>(c) * n + a];
      for (int d = 0; d < 3; ++d) x[a * 3 + d] = mesh.coordinates[static_cast<size_t>(node) * 3 + d];
    }
    double V = 0.0, mean[n * D] = {};
    double* w = &g.lumped_weight[static_cast<size_t>(c) * n];
    double G[n * n] = {};  // ∫ ∇N_a·∇N_b dV, kept as its off-diagonal pairs below
    std::array<std::array<double, n * D>, ngauss> bq;
    std::array<double, ngauss> wq;
    for (int q = 0; q < ngauss; ++q) {
      const auto p = shape::gauss_point<D>(q);
      const double det = shape::physical_gradients<D>(x, p.data(), bq[q].data());
      if (!(det > 0.0)) {
        throw InputError("cell " + std::to_string(block.source_ids.empty() ? c : block.source_ids[c]) +
                         " of block '" + block.name + "' is inverted or degenerate (det J = " +
                         std::to_string(det) + " at a Gauss point)");
      }
      double N[n];
      shape::values<D>(p.data(), N);
      wq[q] = det;
      V += det;
      for (int a = 0; a < n; ++a) {
        w[a] += N[a] * det;
        for (int d = 0; d < D; ++d) mean[a * D + d] += bq[q][a * D + d] * det;
        for (int b = 0; b < n; ++b) {
          double s = 0.0;
          for (int d = 0; d < D; ++d) s += bq[q][a * D + d] * bq[q][b * D + d];
          G[a * n + b] += s * det;
        }
      }
    }
    for (double& m : mean) m /= V;
    g.volume[c] = V;
    double wmin = w[0];
    for (int a = 1; a < n; ++a) wmin = std::min(wmin, w[a]);

    // Integration data.
    if (reduced) {
      std::copy(mean, mean + n * D, &g.gradient[static_cast<size_t>(c) * n * D]);
      g.point_weight[c] = V;
    } else {
      for (int q = 0; q < ngauss; ++q) {
        std::copy(bq[q].begin(), bq[q].end(), &g.gradient[(static_cast<size_t>(c) * ngauss + q) * n * D]);
        g.point_weight[static_cast<size_t>(c) * ngauss + q] = wq[q];
      }
    }

    // Stability bound: λ_max(Σ_q V_q B_qᵀ D₀ B_q) and Σ_q V_q Σ_a |b_a|² (for reduced, the single mean point).
    auto accumulate_bounds = [&](const double* b, double vol, double& svol, double& sdev) {
      Eigen::Matrix<double, nv, n * D> B = Eigen::Matrix<double, nv, n * D>::Zero();
      double bb = 0.0;
      for (int a = 0; a < n; ++a)
        for (int d = 0; d < D; ++d) bb += b[a * D + d] * b[a * D + d];
      for (int a = 0; a < n; ++a) {
        if constexpr (D == 2) {
          const double bx = b[a * 2], by = b[a * 2 + 1];
          B(0, a * 2) = bx;
          B(1, a * 2 + 1) = by;
          B(2, a * 2) = by;  // engineering shear
          B(2, a * 2 + 1) = bx;
        } else {
          const double bx = b[a * 3], by = b[a * 3 + 1], bz = b[a * 3 + 2];
          B(0, a * 3) = bx;
          B(1, a * 3 + 1) = by;
          B(2, a * 3 + 2) = bz;
          B(3, a * 3 + 1) = bz;
          B(3, a * 3 + 2) = by;
          B(4, a * 3) = bz;
          B(4, a * 3 + 2) = bx;
          B(5, a * 3) = by;
          B(5, a * 3 + 1) = bx;
        }
      }
      Eigen::Matrix<double, nv, 1> d0;
      for (int i = 0; i < nv; ++i) d0(i) = i < D ? 2.0 : 1.0;  // D₀ = diag(2,2,(2),1,1,1): μ part of isotropic D
      const Eigen::Matrix<double, nv, nv> M = d0.cwiseSqrt().asDiagonal() * B * B.transpose() * d0.cwiseSqrt().asDiagonal();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, nv, nv>> es(M, Eigen::EigenvaluesOnly);
      svol += vol * bb;
      sdev += vol * es.eigenvalues().maxCoeff();
    };
    double svol = 0.0, sdev = 0.0;
    if (reduced) {
      accumulate_bounds(mean, V, svol, sdev);
    } else {
      // Σ_q bounds are rigorous (Rayleigh quotient of a sum) and conservative for full integration.
      for (int q = 0; q < ngauss; ++q) accumulate_bounds(bq[q].data(), wq[q], svol, sdev);
    }
    g.stab_vol[c] = svol / wmin;
    g.stab_dev[c] = sdev / wmin;
    double bb = 0.0;
    for (double m : mean) bb += m * m;
    g.hourglass_scale[c] = V * bb;

    // Hourglass vectors γ_k = h_k − Σ_d (h_k·x_d) b_d.
    if (reduced) {
      double gmax = 0.0;
      for (int k = 0; k < R::hourglass_modes; ++k) {
        double hx[D] = {};
        for (int a = 0; a < n; ++a)
          for (int d = 0; d < D; ++d) hx[d] += R::hourglass[k][a] * x[a * 3 + d];
        double gg = 0.0;
        for (int a = 0; a < n; ++a) {
          double v = R::hourglass[k][a];
          for (int d = 0; d < D; ++d) v -= hx[d] * mean[a * D + d];
          g.hourglass[(static_cast<size_t>(c) * R::hourglass_modes + k) * n + a] = v;
          gg += v * v;
        }
        gmax = std::max(gmax, gg);
      }
      // Hourglass stiffness per unit coefficient is (λ+2μ)·hourglass_scale/8 (see internal force), so its
      // contribution to λ_max(K_e) is that times |γ|²max.
      g.stab_hourglass[c] = g.hourglass_scale[c] * gmax / 8.0 / wmin;
    }

    Eigen::Map<const Eigen::Matrix<double, n, n, Eigen::RowMajor>> Gm(G);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, n, n>> eth(Gm, Eigen::EigenvaluesOnly);
    g.stab_thermal[c] = eth.eigenvalues().maxCoeff() / wmin;
    g.length[c] = std::pow(V, 1.0 / D);
    // Rows of G sum to zero (Σ_b ∇N_b = 0), so Q_a = −k Σ_b G_ab T_b = k Σ_{b≠a} (−G_ab)(T_b − T_a): the
    // conductances of the pairs a < b are all the heat flow needs (6 numbers for quad4, 28 for hex8, instead of
    // 16 and 64), and the cell's flows sum to zero exactly.
    double* pair = &g.conduction[static_cast<size_t>(c) * npairs];
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) *pair++ = -G[a * n + b];
  }
}

}  // namespace

ElementGeometry build_element_geometry(const Mesh& mesh, const CellBlock& block, Integration integration) {
  ElementGeometry g;
  if (mesh.kind == CellKind::quad4)
    build<2>(mesh, block, integration, g);
  else
    build<3>(mesh, block, integration, g);
  return g;
}

}  // namespace meniscus
