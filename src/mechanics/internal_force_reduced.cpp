// SPDX-License-Identifier: MIT
// The internal force of reduced-integration blocks, cells in chunks (see internal_force.cpp for the equations:
// f_a = −∫ σ·∇N_a dV with Flanagan–Belytschko hourglass forces, bulk viscosity and Irons' stable-step bound).
#include "internal_force_reduced.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

#include "meniscus/core/lanes.hpp"
#include "meniscus/element/element_geometry.hpp"
#include "meniscus/mesh/reference_cell.hpp"

namespace meniscus {
namespace {

// Reduced integration (one point per cell): the cells of a block go through in chunks of K, phase by phase:
//   (A) gather the nodal values, strain and rate of volume of every cell of the chunk,
//   (B) the material update of every point,
//   (C1) stresses to nodal forces, hourglass forces, the terms of the block's sums and Irons' bound, per cell,
//   (C2) in increasing cell order: the sums, the scatter to the nodes and the largest ω².
// The cells of (A), (B) and (C1) are independent, so their long dependency chains (table lookups, divisions,
// square roots) overlap instead of running one cell after another, and (A) and (C1) run on Lanes, one cell per
// lane. Every cell does the arithmetic of the per-cell loop and every sum adds its terms in the same order, so
// the results have the same bits. Scratch lives on the stack, sized by the chunk: nothing is allocated.
// Chunked full integration (a cell-by-cell (A) and (C1) over 2^D points) measured 10–19 % slower than the
// per-cell loop of internal_force.cpp (the point inputs and responses through memory), so it keeps that loop.
// This pass has its own file so that the compiler's inlining budget of each loop is its own: beside each other,
// the material update stopped being inlined into the per-cell loop (20–45 % slower full integration).

/// What the phases read and write: the block's arrays as plain pointers with compile-time strides (a store to
/// the forces could alias a vector's own pointer, which would otherwise be reloaded for every cell).
template <class M, int D>
struct BlockView {
  static constexpr int n = shape::Reference<D>::nodes;
  static constexpr int NH = shape::Reference<D>::hourglass_modes;
  const double* T;
  const double* u;
  const double* v;
  const std::int32_t* conn;         ///< [c n + a]
  const double* gradient;           ///< [c n D + a D + d]
  const double* point_weight;       ///< [c] (= V)
  const double* gamma;              ///< [(c NH + h) n + a]
  const double* hourglass_scale;    ///< [c]
  const double* length;             ///< [c]
  const double* volume;             ///< [c]
  const double* stab_vol;           ///< [c]
  const double* stab_dev;           ///< [c]
  const double* stab_hourglass;     ///< [c]
  const double* scaled_density;     ///< [c]
  double* stress;                   ///< [c 6 + i]
  double* lame_lambda;              ///< [c]
  double* lame_mu;                  ///< [c]
  std::uint8_t* liquid;             ///< [c]
  double liquidus, ez, ez_rate, dt, b1, hourglass;
  bool skip_liquid;

  BlockView(const Model& m, Block& blk, double dt_, double b1_)
      : T(m.T.data()), u(m.u.data()), v(m.v.data()), conn(blk.cells_to_nodes.data()),
        gradient(blk.geometry.gradient.data()), point_weight(blk.geometry.point_weight.data()),
        gamma(blk.geometry.hourglass.data()), hourglass_scale(blk.geometry.hourglass_scale.data()),
        length(blk.geometry.length.data()), volume(blk.geometry.volume.data()),
        stab_vol(blk.geometry.stab_vol.data()), stab_dev(blk.geometry.stab_dev.data()),
        stab_hourglass(blk.geometry.stab_hourglass.data()), scaled_density(blk.scaled_density.data()),
        stress(blk.stress.data()), lame_lambda(blk.lame_lambda.data()), lame_mu(blk.lame_mu.data()),
        liquid(blk.liquid.data()), liquidus(m.thermal_materials[blk.thermal_material].liquidus), dt(dt_), b1(b1_),
        hourglass(blk.hourglass_stiffness), skip_liquid(blk.skip_liquid) {
    const bool gps = D == 2 && blk.plane == PlaneMode::generalized_plane_strain;
    ez = gps ? m.out_of_plane.strain : 0.0;
    ez_rate = gps ? m.out_of_plane.rate : 0.0;
  }
  const std::int32_t* nodes_of(int c) const { return conn + static_cast<std::size_t>(c) * n; }
  const double* gradient_of(int c) const { return gradient + static_cast<std::size_t>(c) * (n * D); }
  const double* gamma_of(int c, int h) const { return gamma + (static_cast<std::size_t>(c) * NH + h) * n; }
};

/// N values per cell for the K cells of a chunk, stored lane-group by lane-group ([k / W][i][k % W], W =
/// lane_count) so that a kernel on Lanes loads and stores whole registers and a cell-by-cell one plain doubles.
template <int K, int N>
struct LaneArray {
  alignas(stdx::memory_alignment_v<Lanes>) double v[K / lane_count][N][lane_count];
  double& operator()(int k, int i) { return v[k / lane_count][i][k % lane_count]; }
  double operator()(int k, int i) const { return v[k / lane_count][i][k % lane_count]; }
  Lanes load(int j, int i) const { return Lanes(&v[j][i][0], stdx::vector_aligned); }
  void store(int j, int i, const Lanes& x) { x.copy_to(&v[j][i][0], stdx::vector_aligned); }
};

/// The scratch of one chunk.
template <class M, int D>
struct Chunk {
  static constexpr int K = 32;  ///< cells (a multiple of lane_count)
  static constexpr int n = shape::Reference<D>::nodes;
  static constexpr int NH = BlockView<M, D>::NH;
  int c0 = 0, count = 0;     ///< first cell, cells in the chunk
  bool any_skipped = false;
  bool skipped[K];           ///< fully liquid and skip_liquid: reset stress-free, no forces
  bool group_skipped[K / lane_count];  ///< every cell of the lane group skipped: (C1) passes it by
  LaneArray<K, n * D> ue;    ///< nodal displacements (hourglass), m
  LaneArray<K, 1> div;       ///< tr ε̇ at n+½ (bulk viscosity), 1/s
  PointInput in[K];
  PointResponse out[K];
  LaneArray<K, n * D> f;     ///< −f_int of the cell at its nodes, N
  // the terms of the block's sums, per point (strain energy, dissipation, out-of-plane force and stiffness),
  // per hourglass mode and direction, and Irons' bound ω²ρ (Pa/m²)
  LaneArray<K, 1> strain_energy, dissipation, gps_force, gps_stiffness;
  LaneArray<K, (NH > 0 ? NH * D : 1)> hourglass_energy;
  LaneArray<K, 1> irons;
  /// The cell of lane l in lane group j (the last cell again past the chunk's end: computed, never stored).
  int lane_cell(int j, int l) const { return c0 + std::min(j * lane_count + l, count - 1); }
  /// Lanes of lane group j that are cells of the chunk.
  int lanes_in(int j) const { return std::min(lane_count, count - j * lane_count); }
};

/// (A) on lanes, one cell per lane (one point per cell).
template <class M, int D>
void gather_cells_lanes(const BlockView<M, D>& b, Chunk<M, D>& ch) {
  constexpr int n = BlockView<M, D>::n;
  for (int j = 0; j * lane_count < ch.count; ++j) {
    const std::int32_t* conn[lane_count];
    const double* grad[lane_count];
    for (int l = 0; l < lane_count; ++l) {
      conn[l] = b.nodes_of(ch.lane_cell(j, l));
      grad[l] = b.gradient_of(ch.lane_cell(j, l));
    }
    Lanes Tm = 0.0, div = b.ez_rate;
    Lanes g[D][D] = {};  // displacement gradient ∂u_i/∂x_j
    Lanes::mask_type all_liquid(true);
    for (int a = 0; a < n; ++a) {
      std::size_t node[lane_count];
      for (int l = 0; l < lane_count; ++l) node[l] = static_cast<std::size_t>(conn[l][a]);
      Lanes U[D], V[D], B[D];
      for (int d = 0; d < D; ++d) {
        U[d] = gather_lanes([&](int l) { return b.u[node[l] * 3 + d]; });
        V[d] = gather_lanes([&](int l) { return b.v[node[l] * 3 + d]; });
        B[d] = gather_lanes([&](int l) { return grad[l][a * D + d]; });
        ch.ue.store(j, a * D + d, U[d]);
      }
      const Lanes Ta = gather_lanes([&](int l) { return b.T[node[l]]; });
      Tm += Ta;
      all_liquid = all_liquid && Ta >= b.liquidus;
      for (int i = 0; i < D; ++i)
        for (int k = 0; k < D; ++k) g[i][k] += U[i] * B[k];
      for (int d = 0; d < D; ++d) div += B[d] * V[d];
    }
    Tm *= 1.0 / n;
    ch.div.store(j, 0, div);
    Lanes e[6];
    if constexpr (D == 2) {
      e[0] = g[0][0], e[1] = g[1][1], e[2] = b.ez, e[3] = 0.0, e[4] = 0.0, e[5] = 0.5 * (g[0][1] + g[1][0]);
    } else {
      e[0] = g[0][0], e[1] = g[1][1], e[2] = g[2][2], e[3] = 0.5 * (g[1][2] + g[2][1]);
      e[4] = 0.5 * (g[0][2] + g[2][0]), e[5] = 0.5 * (g[0][1] + g[1][0]);
    }
    for (int l = 0; l < ch.lanes_in(j); ++l) {
      const int k = j * lane_count + l;
      PointInput& in = ch.in[k];
      for (int i = 0; i < 6; ++i) in.strain[i] = e[i][l];
      in.temperature = Tm[l];
      in.dt = b.dt;
      ch.skipped[k] = all_liquid[l] && b.skip_liquid;
      ch.any_skipped = ch.any_skipped || ch.skipped[k];
    }
    bool all_skipped = true;
    for (int l = 0; l < ch.lanes_in(j); ++l) all_skipped = all_skipped && ch.skipped[j * lane_count + l];
    ch.group_skipped[j] = all_skipped;
  }
}

/// (B) The material update of `count` consecutive points (a small function of its own, so that an inline model
/// update is inlined here and its response written in place).
template <class M>
void update_points(const typename M::Params& params, const typename M::State* old, typename M::State* next,
                   const PointInput* in, PointResponse* out, int count) {
  for (int p = 0; p < count; ++p) out[p] = M::update(params, old[p], in[p], next[p]);
}

template <class M, int D>
void update_chunk_points(MaterialPoints<M>& mp, Chunk<M, D>& ch) {
  const std::size_t p0 = static_cast<std::size_t>(ch.c0);
  if (!ch.any_skipped) {
    update_points<M>(mp.params, mp.old_state.data() + p0, mp.new_state.data() + p0, ch.in, ch.out, ch.count);
    return;
  }
  for (int k = 0; k < ch.count; ++k) {
    if (ch.skipped[k]) {  // reset stress-free at its strain; (C1) passes it by or reads a zero response, (C2) skips it
      M::make_stress_free(mp.params, ch.in[k].strain, ch.in[k].temperature, mp.new_state[p0 + k]);
      ch.out[k] = PointResponse{};
    } else {
      update_points<M>(mp.params, mp.old_state.data() + p0 + k, mp.new_state.data() + p0 + k, ch.in + k, ch.out + k,
                       1);
    }
  }
}

/// Irons' bound ω²ρ (Pa/m²) with the tangent moduli, as irons_bound (element_geometry.hpp) writes it, on
/// doubles or Lanes; `at` reads a per-cell array.
template <class M, int D, class X, class At>
X irons_bound_of(const BlockView<M, D>& b, At&& at, X lam, X mu) {
  return lam * at(b.stab_vol) + mu * at(b.stab_dev) + b.hourglass * (lam + 2.0 * mu) * at(b.stab_hourglass);
}

/// (C1) on lanes, one cell per lane (one point per cell), with the Flanagan–Belytschko hourglass forces.
template <class M, int D>
void cell_forces_lanes(const BlockView<M, D>& b, Chunk<M, D>& ch) {
  constexpr int n = BlockView<M, D>::n;
  constexpr int NH = BlockView<M, D>::NH;
  for (int j = 0; j * lane_count < ch.count; ++j) {
    if (ch.group_skipped[j]) continue;  // liquid cells only: (C2) resets them, nothing of (C1) is read
    int cell[lane_count];
    const PointResponse* r[lane_count];
    const double* grad[lane_count];
    const double* gam_row[lane_count];
    for (int l = 0; l < lane_count; ++l) {
      cell[l] = ch.lane_cell(j, l);
      r[l] = &ch.out[cell[l] - ch.c0];
      grad[l] = b.gradient_of(cell[l]);
      gam_row[l] = b.gamma_of(cell[l], 0);
    }
    auto at = [&](const double* x) { return gather_lanes([&](int l) { return x[cell[l]]; }); };
    Lanes sig[6];
    for (int i = 0; i < 6; ++i) sig[i] = gather_lanes([&](int l) { return r[l]->stress[i]; });
    const Lanes K_t = gather_lanes([&](int l) { return r[l]->bulk_modulus; });
    const Lanes G_t = gather_lanes([&](int l) { return r[l]->shear_modulus; });
    const Lanes w = at(b.point_weight);  // = V (one point)
    const Lanes lam = K_t - 2.0 * G_t / 3.0;
    const Lanes mu = G_t;
    // Elastic strain energy (2G p² + K s:s)/(4KG), as in the per-cell loop (ddot and deviator written out).
    const Lanes pr = (sig[0] + sig[1] + sig[2]) / 3.0;
    const Lanes d0 = sig[0] - pr, d1 = sig[1] - pr, d2 = sig[2] - pr;
    const Lanes dd = d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * (sig[3] * sig[3] + sig[4] * sig[4] + sig[5] * sig[5]);
    ch.strain_energy.store(j, 0, w * (2.0 * G_t * pr * pr + K_t * dd) / (4.0 * K_t * G_t));
    ch.dissipation.store(j, 0, w * gather_lanes([&](int l) { return r[l]->dissipation; }));
    const Lanes visc = b.b1 * stdx::sqrt((lam + 2.0 * mu) * at(b.scaled_density)) * at(b.length) * ch.div.load(j, 0);
    const Lanes st0 = sig[0] + visc, st1 = sig[1] + visc, st2 = sig[2] + visc;
    ch.gps_force.store(j, 0, -w * st2);
    ch.gps_stiffness.store(j, 0, w * (lam + 2.0 * mu));
    const Lanes S[3][3] = {{st0, sig[5], sig[4]}, {sig[5], st1, sig[3]}, {sig[4], sig[3], st2}};
    Lanes fe[n][D];
    for (int a = 0; a < n; ++a) {
      Lanes B[D];
      for (int d = 0; d < D; ++d) B[d] = gather_lanes([&](int l) { return grad[l][a * D + d]; });
      for (int i = 0; i < D; ++i) {
        Lanes t = 0.0;
        for (int k = 0; k < D; ++k) t += S[i][k] * B[k];
        fe[a][i] = 0.0 - w * t;
      }
    }
    const Lanes khg = b.hourglass * (lam + 2.0 * mu) * at(b.hourglass_scale) / 8.0;
    for (int h = 0; h < NH; ++h) {
      Lanes gam[n];
      for (int a = 0; a < n; ++a) gam[a] = gather_lanes([&](int l) { return gam_row[l][h * n + a]; });
      for (int d = 0; d < D; ++d) {
        Lanes qk = 0.0;
        for (int a = 0; a < n; ++a) qk += gam[a] * ch.ue.load(j, a * D + d);
        ch.hourglass_energy.store(j, h * D + d, 0.5 * khg * qk * qk);
        for (int a = 0; a < n; ++a) fe[a][d] -= khg * gam[a] * qk;
      }
    }
    for (int a = 0; a < n; ++a)
      for (int d = 0; d < D; ++d) ch.f.store(j, a * D + d, fe[a][d]);
    ch.irons.store(j, 0, irons_bound_of(b, at, lam, mu));
    for (int l = 0; l < ch.lanes_in(j); ++l) {
      const int c = cell[l];
      for (int i = 0; i < 6; ++i) b.stress[static_cast<std::size_t>(c) * 6 + i] = sig[i][l];  // w = V
      b.lame_lambda[c] = lam[l];
      b.lame_mu[c] = mu[l];
    }
  }
}

/// The block's running sums and limits, continued from the previous blocks and runs in the same order.
struct BlockSums {
  double strain_energy, dissipation, hourglass_energy;
  ExactSum gps_force, gps_stiffness;
  int max_iterations;
  double omega2_num = 0.0, omega2_rho = 1.0;  ///< the largest ω² = num/ρ as the pair (num, ρ), Pa/m² and kg/m³
  int omega2_cell = -1;
};

/// (C2) in increasing cell order: the sums, the scatter, the largest ω² (first such cell); a skipped cell adds
/// nothing.
template <class M, int D>
void sum_and_scatter(const BlockView<M, D>& b, const Chunk<M, D>& ch, int first_cell, bool gps,
                     const NodalSink& sink, int block_index, BlockSums& t, MechanicsSums& s) {
  constexpr int n = BlockView<M, D>::n;
  constexpr int NH = BlockView<M, D>::NH;
  for (int k = 0; k < ch.count; ++k) {
    const int c = ch.c0 + k;
    const int cell = first_cell + c;
    const std::int32_t* conn = b.nodes_of(c);
    if (ch.skipped[k]) {
      for (int i = 0; i < 6; ++i) b.stress[static_cast<std::size_t>(c) * 6 + i] = 0.0;
      sink.skip<D>(cell, n, conn);
      b.lame_lambda[c] = 0.0;
      b.lame_mu[c] = 0.0;
      b.liquid[c] = 1;
      continue;
    }
    b.liquid[c] = 0;
    const PointResponse& r = ch.out[k];
    if (!r.converged && !s.failed) {
      s.failed = true;
      s.failed_block = block_index;
      s.failed_cell = c;
      s.failed_point = 0;
      s.failed_input = ch.in[k];
    }
    if (r.iterations > t.max_iterations) t.max_iterations = r.iterations;
    t.strain_energy += ch.strain_energy(k, 0);
    t.dissipation += ch.dissipation(k, 0);
    if (gps) {
      t.gps_force.add(ch.gps_force(k, 0));
      t.gps_stiffness.add(ch.gps_stiffness(k, 0));
    }
    for (int h = 0; h < NH * D; ++h) t.hourglass_energy += ch.hourglass_energy(k, h);
    double fe[n * D];
    for (int i = 0; i < n * D; ++i) fe[i] = ch.f(k, i);
    sink.deposit<D>(cell, n, conn, fe, D);
    // Δt(ω²) falls monotonically, so the block's limit is that of its largest ω²: ρ > 0, so num_c ρ_max >
    // num_max ρ_c compares the quotients, and the block takes one division and square root, not one per cell.
    const double num = ch.irons(k, 0), rho_s = b.scaled_density[c];
    if (num * t.omega2_rho > t.omega2_num * rho_s) {
      t.omega2_num = num;
      t.omega2_rho = rho_s;
      t.omega2_cell = c;
    }
  }
}

template <class M, int D>
void update_block_chunked(Model& m, const NodalSink& forces, int block_index, Block& blk, MaterialPoints<M>& mp,
                  CellRange cells, double dt, double b1, MechanicsSums& s) {
  const BlockView<M, D> view(m, blk, dt, b1);
  const bool gps = D == 2 && blk.plane == PlaneMode::generalized_plane_strain;
  const NodalSink sink = forces;  // a local copy: its pointers stay in registers across the stores to f
  // The sums live in locals (stores to f or the corners could alias `s`).
  BlockSums t{s.strain_energy, s.dissipation, s.hourglass_energy, {}, {}, s.max_iterations};
  Chunk<M, D> ch;
  for (int c0 = cells.begin; c0 < cells.end; c0 += ch.K) {
    ch.c0 = c0;
    ch.count = std::min(ch.K, cells.end - c0);
    ch.any_skipped = false;
    gather_cells_lanes(view, ch);
    update_chunk_points(mp, ch);
    cell_forces_lanes(view, ch);
    sum_and_scatter(view, ch, blk.first_cell, gps, sink, block_index, t, s);
  }
  s.strain_energy = t.strain_energy;
  s.dissipation = t.dissipation;
  s.hourglass_energy = t.hourglass_energy;
  if (gps) {
    s.gps_force_terms += t.gps_force;
    s.gps_stiffness_terms += t.gps_stiffness;
  }
  s.max_iterations = t.max_iterations;
  if (t.omega2_num > 0.0) {
    const double dtc = 2.0 / std::sqrt(t.omega2_num / t.omega2_rho) * bulk_viscosity_reduction(b1);
    if (dtc < s.stable.dt) s.stable = {dtc, block_index, t.omega2_cell};
  }
}

}  // namespace

void compute_reduced_block_forces(Model& m, const NodalSink& forces, int block_index, Block& blk, CellRange cells,
                                  double dt, double b1, MechanicsSums& s) {
  std::visit(
      [&](auto& mp) {
        using M = typename std::decay_t<decltype(mp)>::model_type;
        if (m.dim == 2)
          update_block_chunked<M, 2>(m, forces, block_index, blk, mp, cells, dt, b1, s);
        else
          update_block_chunked<M, 3>(m, forces, block_index, blk, mp, cells, dt, b1, s);
      },
      blk.material);
}

}  // namespace meniscus
