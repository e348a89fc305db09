// SPDX-License-Identifier: MIT
#include "meniscus/thermal/heat_conduction.hpp"

#include <algorithm>

namespace meniscus {
namespace {

template <int N>
void conduct_block(const Block& b, const ThermalMaterial& mat, const double* T, double* Q) {
  const int nc = b.geometry.cells;
  const std::int32_t* conn = b.cells_to_nodes.data();
  const double* G = b.geometry.conduction.data();
  for (int c = 0; c < nc; ++c, conn += N, G += N * N) {
    double Te[N], Tm = 0.0;
    for (int a = 0; a < N; ++a) {
      Te[a] = T[conn[a]];
      Tm += Te[a];
    }
    const double k = mat.conductivity(Tm * (1.0 / N));
    for (int a = 0; a < N; ++a) {
      double s = 0.0;
      for (int bb = 0; bb < N; ++bb) s += G[a * N + bb] * Te[bb];
      Q[conn[a]] -= k * s;
    }
  }
}

}  // namespace

void compute_heat_flow(Model& m, double t) {
  std::fill(m.heat.begin(), m.heat.end(), 0.0);
  for (const Block& b : m.blocks) {
    const ThermalMaterial& mat = m.thermal_materials[b.thermal_material];
    if (b.geometry.nodes == 4)
      conduct_block<4>(b, mat, m.T.data(), m.heat.data());
    else
      conduct_block<8>(b, mat, m.T.data(), m.heat.data());
  }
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

double advance_enthalpy(Model& m, double dt, double t_new) {
  double boundary = 0.0;
  // Surface flows are the only non-zero sum of Q (conduction rows sum to zero), so the boundary heat is ΣQ·Δt
  // over the free nodes plus the enthalpy the prescribed-temperature nodes had to receive.
  for (int i = 0; i < m.num_nodes; ++i) {
    m.H[i] += dt * m.heat[i] / m.capacity[i];
    boundary += dt * m.heat[i];
  }
  for (const FixedTemperature& ft : m.fixed_temperatures) {
    const double Tb = ft.value(t_new);
    for (int node : ft.nodes) {
      const double Hb = m.thermal_materials[m.node_material[node]].enthalpy(Tb);
      boundary += m.capacity[node] * (Hb - m.H[node]);
      m.H[node] = Hb;
    }
  }
  for (int i = 0; i < m.num_nodes; ++i)
    m.T[i] = m.thermal_materials[m.node_material[i]].temperature_of_enthalpy(m.H[i]);
  return boundary;
}

StableStep thermal_stable_step(const Model& m) {
  StableStep s;
  for (std::size_t bi = 0; bi < m.blocks.size(); ++bi) {
    const Block& b = m.blocks[bi];
    const ThermalMaterial& mat = m.thermal_materials[b.thermal_material];
    const int n = b.geometry.nodes;
    for (int c = 0; c < b.geometry.cells; ++c) {
      double Tm = 0.0;
      for (int a = 0; a < n; ++a) Tm += m.T[b.cells_to_nodes[static_cast<std::size_t>(c) * n + a]];
      Tm /= n;
      const double cp = mat.sensible_heat(Tm);
      const double dt = 2.0 * mat.density * cp / (mat.conductivity(Tm) * b.geometry.stab_thermal[c]);
      if (dt < s.dt) s = {dt, static_cast<int>(bi), c};
    }
  }
  return s;
}

double stored_enthalpy(const Model& m) {
  double e = 0.0;
  for (int i = 0; i < m.num_nodes; ++i) e += m.capacity[i] * m.H[i];
  return e;
}

}  // namespace meniscus
