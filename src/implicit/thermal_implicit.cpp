// SPDX-License-Identifier: MIT
#include "meniscus/implicit/thermal_implicit.hpp"

#include <algorithm>
#include <cmath>

#include "meniscus/element/element_stiffness.hpp"
#include "meniscus/thermal/heat_conduction.hpp"

namespace meniscus {
namespace {

const ThermalMaterial& material_of(const Model& m, int node) {
  return m.thermal_materials[static_cast<std::size_t>(m.node_material[static_cast<std::size_t>(node)])];
}

/// R = C (H − Hⁿ)/Δt − Q at the free nodes (model.heat must hold Q at the iterate), 0 at the fixed ones; ‖R‖∞.
double heat_residual(const Model& m, double dt, const ImplicitHeatWorkspace& ws, std::vector<double>& r) {
  double norm = 0.0;
  for (int i = 0; i < m.num_nodes; ++i) {
    r[i] = ws.fixed[i] ? 0.0 : m.capacity[i] * (ws.enthalpy[i] - m.H[i]) / dt - m.heat[i];
    norm = std::max(norm, std::abs(r[i]));
  }
  return norm;
}

template <int N>
void add_conduction_jacobian(const Model& m, const Block& b, SparseMatrix& J) {
  const ThermalMaterial& mat = m.thermal_materials[b.thermal_material];
  double re[N], je[N * N], Te[N];
  for (int c = 0; c < b.num_cells(); ++c) {
    const std::int32_t* conn = &b.cells_to_nodes[static_cast<std::size_t>(c) * N];
    double Tm = 0.0;
    for (int a = 0; a < N; ++a) {
      Te[a] = m.T[conn[a]];
      Tm += Te[a];
    }
    Tm *= 1.0 / N;  // the explicit kernel's cell mean
    std::fill(je, je + N * N, 0.0);
    add_element_conduction(cell_geometry(b.geometry, c), mat.conductivity(Tm), mat.conductivity.slope(Tm), Te, re, je);
    J.add_block(conn, N, je);
  }
}

/// J = C (dH/dT)/Δt − ∂Q/∂T at model.T; ws.dhdt gets dH/dT per node.
void assemble_heat_jacobian(const Model& m, double dt, ImplicitHeatWorkspace& ws) {
  SparseMatrix& J = ws.jacobian;
  J.set_zero();
  for (const Block& b : m.blocks) {
    if (b.geometry.nodes == 4)
      add_conduction_jacobian<4>(m, b, J);
    else
      add_conduction_jacobian<8>(m, b, J);
  }
  // −∂Q/∂T of convection: Q = A h(T)(T_∞ − T)
  for (const SurfaceHeat& s : m.surface_heat) {
    if (s.kind != ThermalBcKind::convection) continue;
    for (std::size_t i = 0; i < s.nodes.size(); ++i) {
      const double T = m.T[s.nodes[i]];
      J.add(s.nodes[i], s.nodes[i], -s.area[i] * (s.h.slope(T) * (s.ambient - T) - s.h(T)));
    }
  }
  // capacity: the slope of the table the iterate lives on, T(H), so that ΔH = (dH/dT) ΔT is Newton's step in H;
  // and −∂Q/∂T of the gap heat (evaluate_heat_system left it in ws.contact_slope)
  const bool gap_heat = !ws.contacts.empty();
  for (int i = 0; i < m.num_nodes; ++i) {
    const ThermalMaterial& mat = material_of(m, i);
    const double dtdh = mat.temperature_of_enthalpy.slope(ws.enthalpy[i]);
    ws.dhdt[i] = dtdh > 0.0 ? 1.0 / dtdh : mat.enthalpy.slope(m.T[i]);
    J.add(i, i, m.capacity[i] * ws.dhdt[i] / dt + (gap_heat ? ws.contact_slope[i] : 0.0));
  }
  J.eliminate(ws.fixed);
}

}  // namespace

ImplicitHeatWorkspace make_implicit_heat_workspace(const Model& m, LinearSolverKind kind) {
  ImplicitHeatWorkspace ws;
  const int n = m.nodes_per_cell();
  std::vector<std::int32_t> cells;
  cells.reserve(static_cast<std::size_t>(m.num_cells) * n);
  for (const Block& b : m.blocks) cells.insert(cells.end(), b.cells_to_nodes.begin(), b.cells_to_nodes.end());
  ws.jacobian = SparseMatrix(m.num_nodes, n, cells);
  ws.solver = make_linear_solver(kind);
  const auto nodes = static_cast<std::size_t>(m.num_nodes);
  ws.enthalpy.resize(nodes);
  ws.residual.resize(nodes);
  ws.step.resize(nodes);
  ws.dhdt.resize(nodes);
  ws.history.reserve(256);
  ws.fixed.assign(nodes, 0);
  ws.contact_slope.assign(nodes, 0.0);
  for (const FixedTemperature& ft : m.fixed_temperatures)
    for (int node : ft.nodes) ws.fixed[node] = 1;
  return ws;
}

double evaluate_heat_system(Model& m, double dt, double t_new, ImplicitHeatWorkspace& ws, bool jacobian) {
  for (int i = 0; i < m.num_nodes; ++i)
    if (!ws.fixed[i]) m.T[i] = material_of(m, i).temperature_of_enthalpy(ws.enthalpy[i]);
  compute_heat_flow(m, t_new);
  if (!ws.contacts.empty()) {
    std::fill(ws.contact_slope.begin(), ws.contact_slope.end(), 0.0);
    for (const MoldContact& c : ws.contacts) c.add_implicit_heat(m, t_new, m.heat, ws.contact_slope, ws.trial_gaps);
  }
  const double norm = heat_residual(m, dt, ws, ws.residual);
  if (jacobian) assemble_heat_jacobian(m, dt, ws);
  return norm;
}

HeatStepReport advance_enthalpy_implicit(Model& m, double dt, double t_new, ImplicitHeatWorkspace& ws,
                                         const HeatNewtonOptions& options) {
  HeatStepReport report;
  ws.history.clear();
  // (i) the start: Hⁿ at the free nodes, the prescribed values at t_{n+1} at the fixed ones
  std::copy(m.H.begin(), m.H.end(), ws.enthalpy.begin());
  for (const FixedTemperature& ft : m.fixed_temperatures) {
    const double Tb = ft.value(t_new);
    for (int node : ft.nodes) {
      m.T[node] = Tb;
      ws.enthalpy[node] = material_of(m, node).enthalpy(Tb);
    }
  }
  double norm = evaluate_heat_system(m, dt, t_new, ws, /*jacobian=*/true);
  double scale = norm;  // the size of the nodal flow terms: what "small" means for R
  for (int i = 0; i < m.num_nodes; ++i)
    if (!ws.fixed[i]) scale = std::max(scale, std::abs(m.heat[i]));
  ws.history.push_back(norm);
  const int n = m.num_nodes;
  bool converged = norm <= options.relative_tolerance * scale;
  while (!converged && report.iterations < options.max_iterations) {
    // (ii) the Newton system of eq. 13 at the iterate (its Jacobian is current)
    if (!ws.analyzed) {
      ws.solver->analyze(ws.jacobian);
      ws.analyzed = true;
    }
    if (!ws.solver->factorize(ws.jacobian)) break;
    for (int i = 0; i < n; ++i) ws.residual[i] = -ws.residual[i];
    ws.solver->solve(ws.residual, ws.step);
    ++report.iterations;
    double max_dt = 0.0;
    for (int i = 0; i < n; ++i) max_dt = std::max(max_dt, ws.fixed[i] ? 0.0 : std::abs(ws.step[i]));
    // (iii) the step in H (no line search: a measured choice, docs/implicit.md)
    for (int i = 0; i < n; ++i)
      if (!ws.fixed[i]) ws.enthalpy[i] += ws.dhdt[i] * ws.step[i];
    norm = evaluate_heat_system(m, dt, t_new, ws, /*jacobian=*/false);
    ws.history.push_back(norm);
    converged = norm <= options.relative_tolerance * scale || max_dt <= options.temperature_tolerance;
    if (!converged) assemble_heat_jacobian(m, dt, ws);
  }
  report.converged = converged;
  if (!converged) return report;
  // (iv) end the step as the explicit one does: H = Hⁿ + Δt Q(T^{n+1})/C, T = T(H), the prescribed nodes
  // (model.heat holds Q at the last iterate)
  report.boundary_heat = advance_enthalpy(m, dt, t_new);
  return report;
}

}  // namespace meniscus
