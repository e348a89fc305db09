// SPDX-License-Identifier: MIT
#include "meniscus/thermal/heat_conduction.hpp"

#include <algorithm>

namespace meniscus {
namespace {

template <int N>
void conduct_block(const Block& b, CellRange cells, const ThermalMaterial& mat, const double* T,
                   const NodalSink& heat) {
  const NodalSink sink = heat;  // a local copy: its pointers stay in registers across the stores
  // Q_a = −k Σ_b G_ab T_b = k Σ_{b≠a} c_ab (T_b − T_a) with the pair conductances c_ab = −G_ab (element_geometry.hpp):
  // N(N−1)/2 stored numbers per cell instead of N², and each pair's flow enters its two nodes with opposite signs.
  for (int c = cells.begin; c < cells.end; ++c) {
    const std::int32_t* conn = b.nodes_of(c);
    const double* C = b.geometry.conduction_of(c);
    double Te[N], Tm = 0.0;
    for (int a = 0; a < N; ++a) {
      Te[a] = T[conn[a]];
      Tm += Te[a];
    }
    const double k = mat.conductivity(Tm * (1.0 / N));
    double q[N] = {};
    const double* pair = C;
    for (int a = 0; a < N; ++a)
      for (int bb = a + 1; bb < N; ++bb) {
        const double flow = *pair++ * (Te[bb] - Te[a]);  // into a, out of b
        q[a] += flow;
        q[bb] -= flow;
      }
    for (int a = 0; a < N; ++a) q[a] *= k;
    sink.deposit<1>(b.first_cell + c, N, conn, q, 1);
  }
}

}  // namespace

void compute_surface_heat(Model& m, double t) {
  std::fill(m.heat.begin(), m.heat.end(), 0.0);
  for (const SurfaceHeat& s : m.surface_heat) {
    if (s.kind == ThermalBcKind::flux) {
      const double q = s.value(t);
      for (std::size_t i = 0; i < s.nodes.size(); ++i) m.heat[s.nodes[i]] += s.area[i] * q;
    } else {
      for (std::size_t i = 0; i < s.nodes.size(); ++i) {
        const double Ts = m.T[s.nodes[i]];
        m.heat[s.nodes[i]] += s.area[i] * s.h(Ts) * (s.ambient - Ts);
      }
    }
  }
}

void add_conduction(Model& m, const NodalSink& heat, CellSubset subset) {
  for (const Block& b : m.blocks) {
    const ThermalMaterial& mat = m.thermal_materials[b.thermal_material];
    const CellRange whole{0, b.num_cells()};
    for (const CellRange& cells : cells_of(b, subset, whole)) {
      if (b.geometry.nodes == 4)
        conduct_block<4>(b, cells, mat, m.T.data(), heat);
      else
        conduct_block<8>(b, cells, mat, m.T.data(), heat);
    }
  }
}

void compute_heat_flow(Model& m, double t) {
  compute_surface_heat(m, t);
  add_conduction(m, NodalSink::direct(m.heat.data(), 1), CellSubset::all);
}

double advance_enthalpy(Model& m, double dt, double t_new) {
  double boundary = 0.0;
  // Surface flows are the only non-zero sum of Q (conduction rows sum to zero), so the boundary heat is ΣQ·Δt
  // over the free nodes plus the enthalpy the prescribed-temperature nodes had to receive, counted at the nodes
  // this rank owns (a node shared by several ranks carries the same total Q on each). T(H) is taken in the same
  // pass (one material: no per-node lookup of it) and again for the prescribed nodes below.
  const int n = m.num_nodes;
  double* H = m.H.data();
  double* T = m.T.data();
  const double* Q = m.heat.data();
  const double* inv_C = m.inverse_capacity.data();
  const std::uint8_t* owned = m.node_owned.data();
  if (m.thermal_materials.size() == 1) {
    const Table1D& t_of_h = m.thermal_materials.front().temperature_of_enthalpy;
    for (int i = 0; i < n; ++i) {
      H[i] += dt * Q[i] * inv_C[i];
      boundary += owned[i] ? dt * Q[i] : 0.0;
      T[i] = t_of_h(H[i]);
    }
  } else {
    for (int i = 0; i < n; ++i) {
      H[i] += dt * Q[i] * inv_C[i];
      boundary += owned[i] ? dt * Q[i] : 0.0;
      T[i] = m.thermal_materials[m.node_material[i]].temperature_of_enthalpy(H[i]);
    }
  }
  for (const FixedTemperature& ft : m.fixed_temperatures) {
    const double Tb = ft.value(t_new);
    for (int node : ft.nodes) {
      const ThermalMaterial& mat = m.thermal_materials[m.node_material[node]];
      const double Hb = mat.enthalpy(Tb);
      if (owned[node]) boundary += m.capacity[node] * (Hb - H[node]);
      H[node] = Hb;
      T[node] = mat.temperature_of_enthalpy(Hb);
    }
  }
  return boundary;
}

namespace {

template <int N>
void stable_step_block(const Model& m, int bi, StableStep& s) {
  const Block& b = m.blocks[bi];
  const ThermalMaterial& mat = m.thermal_materials[b.thermal_material];
  const double* stab = b.geometry.stab_thermal.data();
  const double* T = m.T.data();
  const bool k_constant = mat.conductivity.is_constant();
  const double k0 = mat.conductivity(0.0);
  // Δt_c = 2ρ c_p/(k s_c): the smallest is kept as the pair (c_p, k s_c) (both > 0), compared by
  // cross-multiplication, so the block takes one division, not one per cell.
  double best_cp = 0.0, best_den = 0.0;  // J/(kg K), W/(m K) · 1/m²
  int best = -1;
  for (int c = 0; c < b.geometry.cells; ++c) {
    const std::int32_t* conn = b.nodes_of(c);
    double Tm = 0.0;
    for (int a = 0; a < N; ++a) Tm += T[conn[a]];
    Tm *= 1.0 / N;
    const double cp = mat.sensible_heat(Tm);
    const double den = (k_constant ? k0 : mat.conductivity(Tm)) * stab[c];
    if (best < 0 || cp * best_den < best_cp * den) {
      best_cp = cp;
      best_den = den;
      best = c;
    }
  }
  if (best >= 0) {
    const double dt = 2.0 * mat.density * best_cp / best_den;
    if (dt < s.dt) s = {dt, bi, best};
  }
}

}  // namespace

StableStep thermal_stable_step(const Model& m) {
  StableStep s;
  for (std::size_t bi = 0; bi < m.blocks.size(); ++bi) {
    if (m.blocks[bi].geometry.nodes == 4)
      stable_step_block<4>(m, static_cast<int>(bi), s);
    else
      stable_step_block<8>(m, static_cast<int>(bi), s);
  }
  return s;
}

double stored_enthalpy(const Model& m) {
  double e = 0.0;
  for (int i = 0; i < m.num_nodes; ++i) e += m.capacity[i] * m.H[i];
  return e;
}

}  // namespace meniscus
