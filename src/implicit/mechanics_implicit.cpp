// SPDX-License-Identifier: MIT
#include "meniscus/implicit/mechanics_implicit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <variant>
#include <vector>

#include "meniscus/element/element_stiffness.hpp"
#include "meniscus/element/point_kinematics.hpp"
#include "meniscus/mesh/reference_cell.hpp"
#include "meniscus/material/tangent.hpp"

namespace meniscus {
namespace {

/// r_a ← R r_a and K ← T K Tᵀ (T block-diagonal with R at the rotated nodes) for the nodes of a cell on skew
/// planes; ne = n·D (+1 for e_z, which is not rotated).
template <int D>
void rotate_element(const MechanicsDofs& dofs, const std::int32_t* conn, int n, int ne, double* re, double* ke) {
  for (int a = 0; a < n; ++a) {
    const double* R = dofs.rotation_of(conn[a]);
    if (!R) continue;
    double t[D];
    for (int i = 0; i < D; ++i) {
      t[i] = 0.0;
      for (int j = 0; j < D; ++j) t[i] += R[i * 3 + j] * re[a * D + j];
    }
    for (int i = 0; i < D; ++i) re[a * D + i] = t[i];
    if (!ke) continue;
    for (int c = 0; c < ne; ++c) {  // rows a·D … a·D + D − 1
      for (int i = 0; i < D; ++i) {
        t[i] = 0.0;
        for (int j = 0; j < D; ++j) t[i] += R[i * 3 + j] * ke[(a * D + j) * ne + c];
      }
      for (int i = 0; i < D; ++i) ke[(a * D + i) * ne + c] = t[i];
    }
    for (int r = 0; r < ne; ++r) {  // columns
      for (int i = 0; i < D; ++i) {
        t[i] = 0.0;
        for (int j = 0; j < D; ++j) t[i] += R[i * 3 + j] * ke[r * ne + a * D + j];
      }
      for (int i = 0; i < D; ++i) ke[r * ne + a * D + i] = t[i];
    }
  }
}

template <class M, int D>
void assemble_block(Model& m, int block_index, Block& blk, MaterialPoints<M>& mp, const MechanicsDofs& dofs,
                    std::span<const double> u, double ez_global, double dt, std::span<double> residual,
                    SparseMatrix* K, std::span<double> magnitude, MechanicsAssembly& out) {
  constexpr int n = shape::Reference<D>::nodes;
  constexpr int max_points = 1 << D;
  const GaussShape<D>& gauss = gauss_shape<D>();
  const ElementGeometry& g = blk.geometry;
  const int np = g.points;
  const double liquidus = m.thermal_materials[blk.thermal_material].liquidus;
  const bool gps = D == 2 && blk.plane == PlaneMode::generalized_plane_strain;
  const double ez = gps ? ez_global : 0.0;
  const int ne = n * D + (gps ? 1 : 0);
  const double* T = m.T.data();
  for (int c = 0; c < g.cells; ++c) {
    const std::int32_t* conn = &blk.cells_to_nodes[static_cast<std::size_t>(c) * n];
    const CellGeometry cg = cell_geometry(g, c);
    double ue[n * 3], Te[n], Tm = 0.0;
    bool all_liquid = true;
    for (int a = 0; a < n; ++a) {
      const std::int32_t i = conn[a];
      for (int d = 0; d < 3; ++d) ue[a * 3 + d] = u[static_cast<std::size_t>(i) * 3 + d];
      Te[a] = T[i];
      Tm += T[i];
      all_liquid = all_liquid && T[i] >= liquidus;
    }
    Tm *= 1.0 / n;
    if (all_liquid && blk.skip_liquid) {  // as the explicit kernel: reset stress-free, no force, no stiffness
      for (int q = 0; q < np; ++q)
        M::make_stress_free(mp.params, cell_strain(cg, q, ue, ez), Tm, mp.new_state[static_cast<std::size_t>(c) * np + q]);
      continue;
    }
    Voigt6 stress[max_points];
    Tangent6 tangent[max_points];
    double lam = 0.0, mu = 0.0;
    for (int q = 0; q < np; ++q) {
      PointInput in;
      in.strain = cell_strain(cg, q, ue, ez);
      in.dt = dt;
      if (np == 1) {
        in.temperature = Tm;
      } else {
        double Tq = 0.0;
        for (int a = 0; a < n; ++a) Tq += gauss.N[q][a] * Te[a];
        in.temperature = Tq;
      }
      const std::size_t p = static_cast<std::size_t>(c) * np + q;
      const PointResponse r = M::update(mp.params, mp.old_state[p], in, mp.new_state[p]);
      if (!r.converged && out.converged) {
        out.converged = false;
        out.failed_block = block_index;
        out.failed_cell = c;
        out.failed_point = q;
      }
      out.max_iterations = std::max(out.max_iterations, r.iterations);
      out.dissipation += g.point_weight[p] * r.dissipation;
      stress[q] = r.stress;
      if (K) M::tangent(mp.params, mp.old_state[p], in, mp.new_state[p], r, tangent[q]);
      lam = r.bulk_modulus - 2.0 * r.shear_modulus / 3.0;  // the explicit kernel's hourglass moduli (last point)
      mu = r.shear_modulus;
    }
    const double khg = g.hourglass_modes > 0 ? hourglass_stiffness(blk.hourglass_stiffness, lam, mu, cg.hourglass_scale) : 0.0;
    std::int32_t edofs[n * D + 1];
    for (int a = 0; a < n; ++a)
      for (int i = 0; i < D; ++i) edofs[a * D + i] = dofs.dof(conn[a], i);
    if (gps) edofs[n * D] = dofs.ez();
    double re[n * D + 1] = {};
    add_element_residual(cg, stress, khg, ue, gps, re);
    bool rotated = false;
    if (!dofs.rotation.empty())
      for (int a = 0; a < n; ++a) rotated = rotated || dofs.rotation[static_cast<std::size_t>(conn[a])] >= 0;
    double ke[(n * D + 1) * (n * D + 1)];
    if (K) {
      std::fill(ke, ke + ne * ne, 0.0);
      add_element_stiffness(cg, tangent[0].data(), khg, gps, ke);
    }
    if (rotated) rotate_element<D>(dofs, conn, n, ne, re, K ? ke : nullptr);
    for (int k = 0; k < ne; ++k) residual[edofs[k]] += re[k];
    if (!magnitude.empty())
      for (int k = 0; k < ne; ++k) magnitude[edofs[k]] += std::abs(re[k]);
    if (K) K->add_block(edofs, ne, ke);
  }
}

}  // namespace

MechanicsDofs mechanics_dofs(const Model& m) {
  MechanicsDofs d;
  d.dim = m.dim;
  d.nodes = m.num_nodes;
  for (const Block& b : m.blocks) d.gps = d.gps || (m.dim == 2 && b.plane == PlaneMode::generalized_plane_strain);
  return d;
}

SparseMatrix mechanics_matrix(const Model& m, const MechanicsDofs& dofs) {
  const int n = m.nodes_per_cell();
  const int per = n * m.dim + (dofs.gps ? 1 : 0);
  std::vector<std::int32_t> element_dofs;
  element_dofs.reserve(static_cast<std::size_t>(m.num_cells) * per);
  for (const Block& b : m.blocks) {
    const bool gps = m.dim == 2 && b.plane == PlaneMode::generalized_plane_strain;
    for (int c = 0; c < b.num_cells(); ++c) {
      for (int a = 0; a < n; ++a)
        for (int i = 0; i < m.dim; ++i) element_dofs.push_back(dofs.dof(b.cells_to_nodes[static_cast<std::size_t>(c) * n + a], i));
      if (dofs.gps) element_dofs.push_back(gps ? dofs.ez() : -1);
    }
  }
  return SparseMatrix(dofs.size(), per, element_dofs);
}

MechanicsAssembly assemble_mechanics(Model& m, const MechanicsDofs& dofs, std::span<const double> u, double ez,
                                     double dt, std::span<double> residual, SparseMatrix* K,
                                     std::span<double> magnitude) {
  std::fill(residual.begin(), residual.end(), 0.0);
  std::fill(magnitude.begin(), magnitude.end(), 0.0);
  if (K) K->set_zero();
  MechanicsAssembly out;
  for (std::size_t bi = 0; bi < m.blocks.size(); ++bi) {
    Block& b = m.blocks[bi];
    std::visit(
        [&](auto& mp) {
          using M = typename std::decay_t<decltype(mp)>::model_type;
          if (m.dim == 2)
            assemble_block<M, 2>(m, static_cast<int>(bi), b, mp, dofs, u, ez, dt, residual, K, magnitude, out);
          else
            assemble_block<M, 3>(m, static_cast<int>(bi), b, mp, dofs, u, ez, dt, residual, K, magnitude, out);
        },
        b.material);
  }
  return out;
}

}  // namespace meniscus
