// SPDX-License-Identifier: MIT
#include "meniscus/mechanics/internal_force.hpp"

#include <cmath>
#include <variant>

#include "internal_force_reduced.hpp"
#include "meniscus/element/point_kinematics.hpp"

namespace meniscus {
namespace {

template <class M, int D>
void update_block(Model& m, const NodalSink& forces, int block_index, Block& blk, MaterialPoints<M>& mp,
                  CellRange cells, double dt, double b1, MechanicsSums& s) {
  constexpr int n = shape::Reference<D>::nodes;
  const GaussShape<D>& gauss = gauss_shape<D>();
  const ElementGeometry& g = blk.geometry;
  const int np = g.points, nh = g.hourglass_modes;
  const double liquidus = m.thermal_materials[blk.thermal_material].liquidus;
  const bool gps = D == 2 && blk.plane == PlaneMode::generalized_plane_strain;
  const double ez = gps ? m.out_of_plane.strain : 0.0;
  const double ez_rate = gps ? m.out_of_plane.rate : 0.0;
  const double damping = bulk_viscosity_reduction(b1);
  const double* T = m.T.data();
  const NodalSink sink = forces;  // a local copy: its pointers stay in registers across the stores to f
  // Largest Irons bound ω² = num/ρ in the block, kept as the pair (num, ρ): ρ > 0, so num_c ρ_max > num_max ρ_c
  // compares the quotients without a division per cell.
  double omega2_num = 0.0, omega2_rho = 1.0;  // Pa/m², kg/m³
  int omega2_cell = -1;
  // The block's sums live in registers (stores to f or the corners could alias `s`), continued from the previous blocks in
  // the same order, so they are the same numbers.
  double sum_strain_energy = s.strain_energy, sum_dissipation = s.dissipation;
  double sum_hourglass_energy = s.hourglass_energy;
  ExactSum gps_force_terms, gps_stiffness_terms;
  int max_iterations = s.max_iterations;

  for (int c = cells.begin; c < cells.end; ++c) {
    const std::int32_t* conn = blk.nodes_of(c);
    const int cell = blk.first_cell + c;
    double ue[n * 3], ve[n * 3], Te[n];
    bool all_liquid = true;
    double Tm = 0.0;
    for (int a = 0; a < n; ++a) {
      const std::int32_t i = conn[a];
      const double* ui = node3(m.u, i);
      const double* vi = node3(m.v, i);
      for (int d = 0; d < 3; ++d) {
        ue[a * 3 + d] = ui[d];
        ve[a * 3 + d] = vi[d];
      }
      Te[a] = T[i];
      Tm += T[i];
      all_liquid = all_liquid && T[i] >= liquidus;
    }
    Tm *= 1.0 / n;
    double* sig_out = blk.stress_of(c);

    if (all_liquid && blk.skip_liquid) {
      for (int q = 0; q < np; ++q)
        M::make_stress_free(mp.params, small_strain<D>(g.gradient_of(c, q), ue, ez), Tm, mp.new_state[g.point(c, q)]);
      for (int k = 0; k < 6; ++k) sig_out[k] = 0.0;
      sink.skip<D>(cell, n, conn);
      blk.lame_lambda[c] = 0.0;
      blk.lame_mu[c] = 0.0;
      blk.liquid[c] = 1;
      continue;
    }
    blk.liquid[c] = 0;

    double fe[n * 3] = {};
    double sig_avg[6] = {};
    double lam = 0.0, mu = 0.0;
    const double rho_s = blk.scaled_density[c];
    for (int q = 0; q < np; ++q) {
      const std::size_t p = g.point(c, q);
      const double* b = g.gradient_of(c, q);
      const double w = g.point_weight[p];
      PointInput in;
      in.strain = small_strain<D>(b, ue, ez);
      in.dt = dt;
      if (np == 1) {
        in.temperature = Tm;
      } else {
        double Tq = 0.0;
        for (int a = 0; a < n; ++a) Tq += gauss.N[q][a] * Te[a];
        in.temperature = Tq;
      }
      const PointResponse r = M::update(mp.params, mp.old_state[p], in, mp.new_state[p]);
      if (!r.converged && !s.failed) {
        s.failed = true;
        s.failed_block = block_index;
        s.failed_cell = c;
        s.failed_point = q;
        s.failed_input = in;
      }
      if (r.iterations > max_iterations) max_iterations = r.iterations;
      const double K = r.bulk_modulus, G = r.shear_modulus;
      lam = K - 2.0 * G / 3.0;
      mu = G;
      // Elastic strain energy ½σ:D⁻¹:σ = p²/(2K) + s:s/(4G) = (2G p² + K s:s)/(4KG): one division, not two
      // (a diagnostic: only the energy audit reads it).
      const double pr = trace(r.stress) / 3.0;
      const Voigt6 dev = deviator(r.stress);
      sum_strain_energy += w * (2.0 * G * pr * pr + K * ddot(dev, dev)) / (4.0 * K * G);
      sum_dissipation += w * r.dissipation;
      // Bulk viscosity from the volumetric strain rate at n+½.
      double div = ez_rate;
      for (int a = 0; a < n; ++a)
        for (int d = 0; d < D; ++d) div += b[a * D + d] * ve[a * 3 + d];
      const double visc = b1 * std::sqrt((lam + 2.0 * mu) * rho_s) * g.length[c] * div;
      Voigt6 st = r.stress;
      st[0] += visc;
      st[1] += visc;
      st[2] += visc;
      if (np == 1)
        for (int k = 0; k < 6; ++k) sig_avg[k] = r.stress[k];
      else
        for (int k = 0; k < 6; ++k) sig_avg[k] += w * r.stress[k];
      // f_a,i −= w Σ_j σ_ij b_a,j   (Voigt: xx yy zz yz xz xy)
      const double S[3][3] = {{st[0], st[5], st[4]}, {st[5], st[1], st[3]}, {st[4], st[3], st[2]}};
      for (int a = 0; a < n; ++a)
        for (int i = 0; i < D; ++i) {
          double t = 0.0;
          for (int j = 0; j < D; ++j) t += S[i][j] * b[a * D + j];
          fe[a * 3 + i] -= w * t;
        }
      if (gps) {
        gps_force_terms.add(-w * st[2]);
        gps_stiffness_terms.add(w * (lam + 2.0 * mu));
      }
    }
    if (np == 1) {  // one point: the cell average is the point stress (w = V)
      for (int k = 0; k < 6; ++k) sig_out[k] = sig_avg[k];
    } else {
      const double inv_v = 1.0 / g.volume[c];
      for (int k = 0; k < 6; ++k) sig_out[k] = sig_avg[k] * inv_v;
    }
    blk.lame_lambda[c] = lam;
    blk.lame_mu[c] = mu;

    // Flanagan–Belytschko hourglass stiffness (reduced integration).
    double khg = 0.0;
    if (nh > 0) {
      khg = blk.hourglass_stiffness * (lam + 2.0 * mu) * g.hourglass_scale[c] / 8.0;
      for (int k = 0; k < nh; ++k) {
        const double* gam = g.hourglass_of(c, k);
        for (int d = 0; d < D; ++d) {
          double qk = 0.0;
          for (int a = 0; a < n; ++a) qk += gam[a] * ue[a * 3 + d];
          sum_hourglass_energy += 0.5 * khg * qk * qk;
          for (int a = 0; a < n; ++a) fe[a * 3 + d] -= khg * gam[a] * qk;
        }
      }
    }
    sink.deposit<D>(cell, n, conn, fe, 3);

    // Irons' bound with the tangent moduli. Δt(ω²) falls monotonically, so the block's limit is that of its
    // largest ω² (first such cell): one division and square root per block instead of one per cell.
    const double num = irons_bound(g, c, lam, mu, blk.hourglass_stiffness);
    if (num * omega2_rho > omega2_num * rho_s) {
      omega2_num = num;
      omega2_rho = rho_s;
      omega2_cell = c;
    }
  }
  s.strain_energy = sum_strain_energy;
  s.dissipation = sum_dissipation;
  s.hourglass_energy = sum_hourglass_energy;
  if (gps) {
    s.gps_force_terms += gps_force_terms;
    s.gps_stiffness_terms += gps_stiffness_terms;
  }
  s.max_iterations = max_iterations;
  if (omega2_num > 0.0) {
    const double dtc = 2.0 / std::sqrt(omega2_num / omega2_rho) * damping;
    if (dtc < s.stable.dt) s.stable = {dtc, block_index, omega2_cell};
  }
}

template <class Fn>
void for_each_block(Model& m, Fn&& fn) {
  for (std::size_t bi = 0; bi < m.blocks.size(); ++bi) {
    Block& b = m.blocks[bi];
    std::visit([&](auto& mp) { fn(static_cast<int>(bi), b, mp); }, b.material);
  }
}

}  // namespace

void compute_internal_forces(Model& m, const NodalSink& forces, double dt, double b1, MechanicsSums& s,
                             CellSubset subset) {
  for_each_block(m, [&](int bi, Block& b, auto& mp) {
    using M = typename std::decay_t<decltype(mp)>::model_type;
    const CellRange whole{0, b.num_cells()};
    // One call per run of cells: the sums carry on, and a later run's limit replaces the block's only if lower.
    for (const CellRange& cells : cells_of(b, subset, whole)) {
      if (b.geometry.points == 1)  // reduced integration: in chunks (internal_force_reduced.cpp)
        compute_reduced_block_forces(m, forces, bi, b, cells, dt, b1, s);
      else if (m.dim == 2)
        update_block<M, 2>(m, forces, bi, b, mp, cells, dt, b1, s);
      else
        update_block<M, 3>(m, forces, bi, b, mp, cells, dt, b1, s);
    }
  });
}

void compute_internal_forces(Model& m, double dt, double b1, MechanicsSums& s) {
  compute_internal_forces(m, NodalSink::direct(m.f.data(), 3), dt, b1, s);
}

void make_all_stress_free(Model& m) {
  for_each_block(m, [&](int, Block& b, auto& mp) {
    using M = typename std::decay_t<decltype(mp)>::model_type;
    const ElementGeometry& g = b.geometry;
    const int n = g.nodes;
    for (int c = 0; c < g.cells; ++c) {
      const std::int32_t* conn = b.nodes_of(c);
      double Tm = 0.0;
      for (int a = 0; a < n; ++a) Tm += m.T[conn[a]];
      Tm /= n;
      for (int q = 0; q < g.points; ++q) {
        const std::size_t p = g.point(c, q);
        M::make_stress_free(mp.params, voigt_zero, Tm, mp.old_state[p]);
        mp.new_state[p] = mp.old_state[p];
      }
    }
  });
}

void commit_material_states(Model& m) {
  for_each_block(m, [&](int, Block&, auto& mp) { mp.old_state.swap(mp.new_state); });
}

void gather_point_outputs(const Model& m, std::vector<double>& eqps, std::vector<double>& law) {
  eqps.assign(m.num_cells, 0.0);
  law.assign(m.num_cells, 0.0);
  for (const Block& b : m.blocks) {
    std::visit(
        [&](const auto& mp) {
          using M = typename std::decay_t<decltype(mp)>::model_type;
          const ElementGeometry& g = b.geometry;
          const int np = g.points;
          for (int c = 0; c < g.cells; ++c) {
            double e = 0.0;
            for (int q = 0; q < np; ++q) e += M::equivalent_plastic_strain(mp.old_state[g.point(c, q)]);
            eqps[b.first_cell + c] = e / np;
            law[b.first_cell + c] = M::active_law(mp.old_state[g.point(c, np - 1)]);
          }
        },
        b.material);
  }
}

}  // namespace meniscus
