// SPDX-License-Identifier: MIT
// Thermal verification through the full explicit step:
//  - semi-infinite slab with a fixed surface temperature against T = T_s + (T_0 − T_s) erf(x / 2√(αt)), with the
//    observed convergence order under refinement;
//  - one-phase Stefan problem against the Neumann front s = 2λ√(αt), λ e^{λ²} erf λ = St/√π;
//  - enthalpy balance: heat in through the boundary equals the change of stored enthalpy to round-off.
#include <gtest/gtest.h>

#include <cmath>

#include "meniscus/mesh/structured_mesh.hpp"
#include "meniscus/solver/simulation.hpp"
#include "support/neumann.hpp"
#include "support/test_decks.hpp"

using namespace meniscus;

namespace {

/// A strip of nx × 1 cells of size h along x, thermally 1D. The mechanics is made irrelevant (tiny E, no
/// expansion) so that only the thermal limit sets the step.
Mesh strip(int nx, double h) {
  BoxSpec s;
  s.cells = {nx, 1, 1};
  s.length = {nx * h, h, h};
  return make_box_mesh(s);
}

test::SimpleMaterial thermal_only() {
  test::SimpleMaterial m;
  m.youngs_modulus = 1e-2;  // c_d ≈ 1 mm/s: the mechanical limit is far above the thermal one
  m.conductivity = 30.0;
  m.specific_heat = 600.0;
  m.density = 7800.0;
  return m;
}

ThermalBc fixed_temperature(const std::string& group, double T) {
  ThermalBc bc;
  bc.group = group;
  bc.kind = ThermalBcKind::temperature;
  bc.value = Table1D(T);
  return bc;
}

double max_erf_error(int nx, double h, double t_end) {
  const test::SimpleMaterial sm = thermal_only();
  Deck deck = test::make_deck(test::make_material(sm));
  deck.initial.temperature = 100.0;
  deck.thermal_bcs.push_back(fixed_temperature("xmin", 0.0));
  deck.time.end_time = t_end;
  deck.time.thermal_subcycling = false;
  const Mesh mesh = strip(nx, h);
  Simulation sim(deck, mesh, Communicator::world());
  sim.initialize();
  while (sim.time() < t_end * (1 - 1e-14)) sim.step(t_end);
  const double alpha = sm.conductivity / (sm.density * sm.specific_heat);
  double err = 0.0;
  const Model& m = sim.model();
  for (int i = 0; i < m.num_nodes; ++i) {
    const double x = m.x[i * 3];
    err = std::max(err, std::abs(m.T[i] - 100.0 * std::erf(x / (2.0 * std::sqrt(alpha * t_end)))));
  }
  return err;
}

}  // namespace

TEST(Thermal, SemiInfiniteSlabMatchesErfWithSecondOrderConvergence) {
  // α = 6.4e-6 m²/s; at 2 s the 1 % penetration depth 4√(αt) ≈ 14 mm stays well inside the 40 mm strip.
  const double L = 0.04, t = 2.0;
  double e[3];
  int k = 0;
  for (int nx : {40, 80, 160}) e[k++] = max_erf_error(nx, L / nx, t);
  const double rate1 = std::log2(e[0] / e[1]), rate2 = std::log2(e[1] / e[2]);
  std::printf("erf slab: max error %.4g %.4g %.4g K (h = 1, 0.5, 0.25 mm), observed order %.2f %.2f\n", e[0], e[1],
              e[2], rate1, rate2);
  EXPECT_LT(e[2], 0.1);     // K, of a 100 K step
  EXPECT_GT(rate2, 1.7);    // second order in h (Δt ∝ h², so first order in Δt is second order in h)
}

TEST(Thermal, OnePhaseStefanFrontFollowsNeumann) {
  // Liquid at its melting point (0.1 K mushy range), surface quenched 500 K below: the enthalpy method must
  // track the front without resolving the mushy range in time.
  test::SimpleMaterial sm = thermal_only();
  sm.latent_heat = 272e3;
  sm.solidus = 1494.35;
  sm.liquidus = 1494.45;
  const double Tm = 1494.4, Ts = 994.4;
  Deck deck = test::make_deck(test::make_material(sm));
  deck.initial.temperature = sm.liquidus;
  deck.thermal_bcs.push_back(fixed_temperature("xmin", Ts));
  const double t_end = 10.0, h = 2.5e-4;
  deck.time.end_time = t_end;
  const Mesh mesh = strip(120, h);  // 30 mm
  Simulation sim(deck, mesh, Communicator::world());
  sim.initialize();
  while (sim.time() < t_end * (1 - 1e-14)) sim.step(t_end);
  const double alpha = sm.conductivity / (sm.density * sm.specific_heat);
  const double lambda = test::neumann_lambda(sm.specific_heat * (Tm - Ts) / sm.latent_heat);
  const double s_exact = 2 * lambda * std::sqrt(alpha * t_end);
  // Front: where the bottom row of nodes crosses Tm.
  const Model& m = sim.model();
  double s_fe = 0.0, err_solid = 0.0;
  for (int i = 0; i + 1 < 121; ++i) {
    const double T0 = m.T[i], T1 = m.T[i + 1];
    if (T0 < Tm && T1 >= Tm) s_fe = m.x[i * 3] + h * (Tm - T0) / (T1 - T0);
  }
  for (int i = 0; i < 121; ++i) {
    const double x = m.x[i * 3];
    if (x < s_exact - 2 * h) {
      const double T_exact = Ts + (Tm - Ts) * std::erf(x / (2 * std::sqrt(alpha * t_end))) / std::erf(lambda);
      err_solid = std::max(err_solid, std::abs(m.T[i] - T_exact));
    }
  }
  std::printf("Stefan: lambda %.6f, front %.4f mm (Neumann %.4f mm), max solid error %.3f K\n", lambda, s_fe * 1e3,
              s_exact * 1e3, err_solid);
  EXPECT_NEAR(s_fe, s_exact, 0.5 * h);
  EXPECT_LT(err_solid, 2.0);
}

TEST(Thermal, BoundaryHeatEqualsStoredEnthalpyChangeToRoundOff) {
  // 2D block with phase change, convection on one side, a prescribed flux on another, a fixed temperature on a
  // third: every joule that enters is stored.
  test::SimpleMaterial sm = thermal_only();
  sm.latent_heat = 2.7e5;
  sm.solidus = 1400.0;
  sm.liquidus = 1480.0;
  Deck deck = test::make_deck(test::make_material(sm));
  deck.initial.temperature = 1500.0;
  ThermalBc conv;
  conv.group = "xmax";
  conv.kind = ThermalBcKind::convection;
  conv.h = Table1D({20.0, 1600.0}, {800.0, 1500.0});
  conv.ambient = 150.0;
  ThermalBc flux;
  flux.group = "ymax";
  flux.kind = ThermalBcKind::flux;
  flux.value = Table1D({0.0, 1.0}, {-2e6, 5e5});
  deck.thermal_bcs = {conv, flux, fixed_temperature("xmin", 1000.0)};
  deck.time.end_time = 1.0;
  BoxSpec s;
  s.cells = {12, 10, 1};
  s.length = {0.012, 0.01, 1.0};
  const Mesh mesh = make_box_mesh(s);
  Simulation sim(deck, mesh, Communicator::world());
  sim.initialize();
  while (sim.time() < 1.0 * (1 - 1e-14)) sim.step(1.0);
  const EnergyAudit& e = sim.energy();
  std::printf("heat balance: boundary %.12g J, stored %.12g J\n", e.boundary_heat, e.stored_enthalpy_change);
  EXPECT_NEAR(e.boundary_heat, e.stored_enthalpy_change, 1e-11 * std::abs(e.stored_enthalpy_change));
  EXPECT_LT(e.stored_enthalpy_change, 0.0);  // it cooled
}
