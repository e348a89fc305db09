// SPDX-License-Identifier: MIT
// Backward-Euler enthalpy Newton on whole meshes:
//  - the Jacobian of eq. 13 equals Richardson-extrapolated central differences of the residual (relative 1e-6),
//    with k(T), h(T) and the steel's enthalpy through solid, mushy and liquid nodes, quad4 and hex8;
//  - the one-phase Stefan problem with a 0.1 K mushy range (Weiner–Boley): Newton converges at every step, the
//    front follows Neumann's solution as the explicit run's does (within half a cell), and Σ C ΔH equals the
//    boundary heat to round-off;
//  - a smooth problem (semi-infinite slab): implicit and explicit results agree, and their difference falls at
//    first order with the implicit step;
//  - the steel's 89 K mushy range: a convection-cooled slab converges at steps 10–50× the explicit limit and
//    stays within a few kelvin of the explicit run; the heat balance with convection, flux and a fixed temperature
//    closes to round-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "implicit/implicit_models.hpp"
#include "support/neumann.hpp"
#include "meniscus/implicit/thermal_implicit.hpp"
#include "meniscus/solver/simulation.hpp"
#include "meniscus/thermal/heat_conduction.hpp"

using namespace meniscus;

namespace {

Mesh strip(int nx, double h) {
  BoxSpec s;
  s.cells = {nx, 1, 1};
  s.length = {nx * h, h, h};
  return make_box_mesh(s);
}

test::SimpleMaterial thermal_only() {
  test::SimpleMaterial m;
  m.youngs_modulus = 1e-2;  // mechanics irrelevant in the explicit reference runs
  m.conductivity = 30.0;
  m.specific_heat = 600.0;
  m.density = 7800.0;
  return m;
}

/// The steel's thermal tables (k(T), H(T) with L_f over 1411.79–1500.7 °C) on a mechanically irrelevant solid.
MaterialConfig steel_thermal() {
  MaterialConfig m = test::steel_material();
  MaterialConfig e = test::make_material(thermal_only(), "steel");
  e.thermal = m.thermal;
  return e;
}

ThermalBc fixed_temperature(const std::string& group, double T) {
  ThermalBc bc;
  bc.group = group;
  bc.kind = ThermalBcKind::temperature;
  bc.value = Table1D(T);
  return bc;
}

ThermalBc convection(const std::string& group, Table1D h, double ambient) {
  ThermalBc bc;
  bc.group = group;
  bc.kind = ThermalBcKind::convection;
  bc.h = std::move(h);
  bc.ambient = ambient;
  return bc;
}

struct ImplicitRun {
  int steps = 0, max_iterations = 0, total_iterations = 0;
  bool converged = true;
  double boundary_heat = 0.0, stored_change = 0.0;
};

/// Backward-Euler steps of dt from 0 to t_end on a model built from the deck.
ImplicitRun run_implicit(Model& m, double dt, double t_end, LinearSolverKind kind = default_general_solver()) {
  ImplicitHeatWorkspace ws = make_implicit_heat_workspace(m, kind);
  ImplicitRun run;
  const double stored0 = stored_enthalpy(m);
  const int steps = static_cast<int>(std::lround(t_end / dt));
  for (int s = 1; s <= steps; ++s) {
    const HeatStepReport r = advance_enthalpy_implicit(m, dt, s * dt, ws);
    run.converged = run.converged && r.converged;
    if (!r.converged) break;
    ++run.steps;
    run.max_iterations = std::max(run.max_iterations, r.iterations);
    run.total_iterations += r.iterations;
    run.boundary_heat += r.boundary_heat;
  }
  run.stored_change = stored_enthalpy(m) - stored0;
  return run;
}

std::vector<double> run_explicit(const Deck& deck, const Mesh& mesh, double t_end) {
  Simulation sim(deck, mesh, Communicator::world());
  sim.initialize();
  while (sim.time() < t_end * (1 - 1e-14)) sim.step(t_end);
  return sim.model().T;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

}  // namespace

TEST(ThermalImplicit, JacobianMatchesFiniteDifferencesOfTheResidual) {
  for (int dim : {2, 3}) {
    Deck deck = test::make_deck(steel_thermal());
    deck.thermal_bcs.push_back(convection("xmax", Table1D({20.0, 1600.0}, {800.0, 1500.0}), 150.0));
    ThermalBc flux;
    flux.group = "ymax";
    flux.kind = ThermalBcKind::flux;
    flux.value = Table1D(-1e6);
    deck.thermal_bcs.push_back(flux);
    Model m = build_model(deck, test::distorted_box(dim, dim == 2 ? 5 : 3));
    // temperatures across solid, mushy and liquid steel
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> t(1380.0, 1530.0);
    for (int i = 0; i < m.num_nodes; ++i) {
      m.T[i] = t(rng);
      m.H[i] = m.thermal_materials[0].enthalpy(m.T[i]) - 2e3;  // Hⁿ: the step has cooled the nodes a little
    }
    ImplicitHeatWorkspace ws = make_implicit_heat_workspace(m, LinearSolverKind::eigen_lu);
    const double dt = 0.05;
    for (int i = 0; i < m.num_nodes; ++i) ws.enthalpy[i] = m.thermal_materials[0].enthalpy(m.T[i]);
    evaluate_heat_system(m, dt, dt, ws, true);
    const std::vector<double> J = test::dense(ws.jacobian), dhdt = ws.dhdt, h0 = ws.enthalpy;
    const int n = m.num_nodes;
    double largest = 0.0, worst = 0.0;
    for (double x : J) largest = std::max(largest, std::abs(x));
    std::vector<double> rp(n), rm(n), rp2(n), rm2(n);
    for (int j = 0; j < n; ++j) {
      // J/kg: ≈ 1e-5 K, far inside the tables' 1 K segments, and 1e8 ulps of H ≈ 1e6 J/kg (a smaller step
      // is quantized: 1e-4 J/kg would carry a 2e-6 rounding error)
      const double delta = 2e-2;
      auto residual_at = [&](double h, std::vector<double>& out) {
        ws.enthalpy = h0;
        ws.enthalpy[j] += h;
        evaluate_heat_system(m, dt, dt, ws, false);
        out = ws.residual;
      };
      residual_at(delta, rp);
      residual_at(-delta, rm);
      residual_at(0.5 * delta, rp2);
      residual_at(-0.5 * delta, rm2);
      for (int i = 0; i < n; ++i) {
        const double fd = (4 * (rp2[i] - rm2[i]) / delta - (rp[i] - rm[i]) / (2 * delta)) / 3;  // ∂R_i/∂H_j
        // eq. 13 is written in T: ∂R/∂H_j = J[:, j] (dT/dH)_j
        worst = std::max(worst, std::abs(fd * dhdt[j] - J[static_cast<std::size_t>(i) * n + j]));
      }
    }
    std::printf("%dD: %d nodes, |J_fd - J|/|J| = %.2e, asymmetry %.2e\n", dim, n, worst / largest,
                ws.jacobian.asymmetry());
    EXPECT_LT(worst, 1e-6 * largest);
    EXPECT_GT(ws.jacobian.asymmetry(), 1e-6);  // k′(T) and h′(T) make it unsymmetric: LU, not LDLᵀ
  }
}

TEST(ThermalImplicit, StefanProblemWithATenthOfAKelvinMushyRange) {
  // Liquid at its melting point (0.1 K mushy range), surface quenched 500 K below: the explicit test's case.
  test::SimpleMaterial sm = thermal_only();
  sm.latent_heat = 272e3;
  sm.solidus = 1494.35;
  sm.liquidus = 1494.45;
  const double Tm = 1494.4, Ts = 994.4, t_end = 10.0, h = 2.5e-4;
  Deck deck = test::make_deck(test::make_material(sm));
  deck.initial.temperature = sm.liquidus;
  deck.thermal_bcs.push_back(fixed_temperature("xmin", Ts));
  deck.time.end_time = t_end;
  const Mesh mesh = strip(120, h);
  const std::vector<double> T_explicit = run_explicit(deck, mesh, t_end);
  const double alpha = sm.conductivity / (sm.density * sm.specific_heat);
  const double lambda = test::neumann_lambda(sm.specific_heat * (Tm - Ts) / sm.latent_heat);
  const double s_exact = 2 * lambda * std::sqrt(alpha * t_end);
  const double dt_explicit = sm.density * sm.specific_heat * h * h / (2 * sm.conductivity);
  for (double dt : {0.01, 0.05, 0.25}) {
    Model m = build_model(deck, mesh);
    const ImplicitRun run = run_implicit(m, dt, t_end);
    ASSERT_TRUE(run.converged) << "dt " << dt;
    double front = 0.0;
    for (int i = 0; i + 1 < 121; ++i) {
      const double T0 = m.T[i], T1 = m.T[i + 1];
      if (T0 < Tm && T1 >= Tm) front = m.x[i * 3] + h * (Tm - T0) / (T1 - T0);
    }
    const double imbalance = std::abs(run.boundary_heat - run.stored_change) / std::abs(run.stored_change);
    std::printf("Stefan dt %.3g s (%.0f x explicit limit): Newton its mean %.2f max %d; front %.4f mm "
                "(Neumann %.4f); max |T - T_explicit| %.3g K; heat imbalance %.1e\n",
                dt, dt / dt_explicit, double(run.total_iterations) / run.steps, run.max_iterations,
                front * 1e3, s_exact * 1e3, max_difference(m.T, T_explicit), imbalance);
    EXPECT_LT(imbalance, 1e-12);
    EXPECT_LE(run.max_iterations, 12);
    if (dt <= 0.05) {
      EXPECT_NEAR(front, s_exact, 0.5 * h) << "dt " << dt;  // the explicit test's criterion
    }
  }
}

TEST(ThermalImplicit, SmoothSlabApproachesTheExplicitResultAtFirstOrder) {
  const test::SimpleMaterial sm = thermal_only();
  Deck deck = test::make_deck(test::make_material(sm));
  deck.initial.temperature = 100.0;
  deck.thermal_bcs.push_back(fixed_temperature("xmin", 0.0));
  const double t_end = 2.0, h = 5e-4;
  deck.time.end_time = t_end;
  deck.time.thermal_subcycling = false;
  const Mesh mesh = strip(80, h);
  // the explicit reference at a tenth of its stable step, so that its own O(Δt) error is small
  const double dt_explicit = sm.density * sm.specific_heat * h * h / (2 * sm.conductivity);
  deck.time.fixed_dt = 0.1 * dt_explicit;
  const std::vector<double> T_explicit = run_explicit(deck, mesh, t_end);
  std::vector<double> diff;
  for (double dt : {0.2, 0.1, 0.05, 0.025}) {
    Model m = build_model(deck, mesh);
    const ImplicitRun run = run_implicit(m, dt, t_end);
    ASSERT_TRUE(run.converged);
    diff.push_back(max_difference(m.T, T_explicit));
    std::printf("slab dt %.3g s: max |T - T_explicit| = %.4g K (Newton its max %d)\n", dt, diff.back(),
                run.max_iterations);
  }
  for (std::size_t k = 1; k < diff.size(); ++k) {
    const double ratio = diff[k - 1] / diff[k];
    EXPECT_GT(ratio, 1.7);  // first order in Δt: halving the step halves the difference
    EXPECT_LT(ratio, 2.3);
  }
  EXPECT_LT(diff.back(), 0.2);  // K, of a 100 K step
}

TEST(ThermalImplicit, SteelSlabCoolsThroughItsMushyRange) {
  // cases/solidifying_slab_steel.toml's thermal problem: 1540 °C steel, convection to a 150 °C mould
  Deck deck = test::make_deck(steel_thermal());
  deck.initial.temperature = 1540.0;
  deck.thermal_bcs.push_back(convection("xmin", Table1D(1500.0), 150.0));
  const double t_end = 10.0, h = 2.5e-4;
  deck.time.end_time = t_end;
  const Mesh mesh = strip(120, h);
  const std::vector<double> T_explicit = run_explicit(deck, mesh, t_end);
  for (double dt : {0.05, 0.25}) {
    Model m = build_model(deck, mesh);
    const ImplicitRun run = run_implicit(m, dt, t_end);
    ASSERT_TRUE(run.converged) << dt;
    const double imbalance = std::abs(run.boundary_heat - run.stored_change) / std::abs(run.stored_change);
    const double d = max_difference(m.T, T_explicit);
    std::printf("steel slab dt %.3g s: Newton its mean %.2f max %d; surface %.2f C (explicit %.2f); "
                "max |T - T_explicit| %.3g K; heat imbalance %.1e\n",
                dt, double(run.total_iterations) / run.steps, run.max_iterations, m.T[0], T_explicit[0],
                d, imbalance);
    EXPECT_LT(imbalance, 1e-12);
    EXPECT_LE(run.max_iterations, 12);
    EXPECT_LT(d, dt <= 0.05 ? 2.0 : 8.0);  // K: backward Euler's O(Δt) lag against forward Euler's
  }
}

TEST(ThermalImplicit, BoundaryHeatEqualsStoredEnthalpyChangeToRoundOff) {
  // the explicit heat-balance test's block: phase change, convection, a prescribed flux, a fixed temperature
  test::SimpleMaterial sm = thermal_only();
  sm.latent_heat = 2.7e5;
  sm.solidus = 1400.0;
  sm.liquidus = 1480.0;
  Deck deck = test::make_deck(test::make_material(sm));
  deck.initial.temperature = 1500.0;
  ThermalBc flux;
  flux.group = "ymax";
  flux.kind = ThermalBcKind::flux;
  flux.value = Table1D({0.0, 1.0}, {-2e6, 5e5});
  deck.thermal_bcs = {convection("xmax", Table1D({20.0, 1600.0}, {800.0, 1500.0}), 150.0), flux,
                      fixed_temperature("xmin", 1000.0)};
  BoxSpec s;
  s.cells = {12, 10, 1};
  s.length = {0.012, 0.01, 1.0};
  const Mesh mesh = make_box_mesh(s);
  for (LinearSolverKind kind : {LinearSolverKind::eigen_lu, LinearSolverKind::umfpack}) {
    Model m = build_model(deck, mesh);
    const ImplicitRun run = run_implicit(m, 0.05, 1.0, kind);
    ASSERT_TRUE(run.converged);
    std::printf("heat balance (%s): boundary %.12g J, stored %.12g J\n", linear_solver_name(kind), run.boundary_heat,
                run.stored_change);
    EXPECT_NEAR(run.boundary_heat, run.stored_change, 1e-11 * std::abs(run.stored_change));
    EXPECT_LT(run.stored_change, 0.0);  // it cooled
  }
}
