// SPDX-License-Identifier: MIT
// Mechanics verification through the full explicit step:
//  - a 1D dilatational wave arrives at c_d = √((λ+2μ)/ρ);
//  - a free body heated uniformly expands by α ΔT without stress;
//  - a bar restrained along x and heated carries σ_x = −E α ΔT until |σ_x| reaches the yield stress;
//  - generalized plane strain on a 2D slice equals a one-layer hex slice with tied out-of-plane faces;
//  - a checkpointed and restarted run equals the uninterrupted run bit for bit;
//  - a fixed step above the mechanical or thermal limit is refused, naming the limit; 0.9 × each runs stable.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <filesystem>

#include "meniscus/core/error.hpp"
#include "meniscus/mesh/structured_mesh.hpp"
#include "meniscus/solver/output_fields.hpp"
#include "meniscus/solver/simulation.hpp"
#include "support/test_decks.hpp"

using namespace meniscus;

namespace {

Mesh box(int dim, int nx, int ny, int nz, double lx, double ly, double lz) {
  BoxSpec s;
  s.dim = dim;
  s.cells = {nx, ny, nz};
  s.length = {lx, ly, lz};
  return make_box_mesh(s);
}

void run_to(Simulation& sim, double t) {
  while (sim.time() < t * (1 - 1e-14)) sim.step(t);
}

ThermalBc ramp_temperature(const std::string& group, double t1, double T0, double T1) {
  ThermalBc bc;
  bc.group = group;
  bc.kind = ThermalBcKind::temperature;
  bc.value = Table1D({0.0, t1}, {T0, T1});
  return bc;
}

MechanicalBc tie(const std::string& group, int component) {
  MechanicalBc bc;
  bc.group = group;
  bc.kind = MechanicalBcKind::tie;
  bc.components[component] = true;
  return bc;
}

}  // namespace

TEST(Mechanics, DilatationalWaveArrivesAtTheWaveSpeed) {
  // Uniaxial strain: y fixed on both long sides. Velocity v0 imposed at x = 0; the particle velocity at
  // x = L/2 reaches v0/2 when the front arrives, at t = (L/2)/c_d.
  test::SimpleMaterial sm;
  sm.youngs_modulus = 200e9;
  sm.density = 8000.0;
  Deck deck = test::make_deck(test::make_material(sm), Integration::reduced);
  deck.mechanical_bcs = {test::fixed("ymin", false, true), test::fixed("ymax", false, true)};
  MechanicalBc push;
  push.group = "xmin";
  push.kind = MechanicalBcKind::velocity;
  push.components = {true, false, false};
  push.value = Table1D(1.0);
  deck.mechanical_bcs.push_back(push);
  deck.time.bulk_viscosity = 0.06;
  const int nx = 400;
  const double L = 0.4, h = L / nx;
  const Mesh mesh = box(2, nx, 1, 1, L, h, 1);
  Simulation sim(deck, mesh, Communicator::world());
  sim.initialize();
  const double E = sm.youngs_modulus, nu = sm.poisson_ratio;
  const double lam = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  const double c = std::sqrt((lam + 2 * mu) / sm.density);
  const int probe = nx / 2;  // node at x = L/2, y = 0
  double t_prev = 0.0, v_prev = 0.0, t_arrival = -1.0;
  while (sim.time() < 0.8 * L / c && t_arrival < 0) {
    sim.step();
    const double vx = sim.model().v[probe * 3];
    if (vx >= 0.5 && v_prev < 0.5) t_arrival = t_prev + (sim.time() - t_prev) * (0.5 - v_prev) / (vx - v_prev);
    t_prev = sim.time();
    v_prev = vx;
  }
  const double t_exact = 0.5 * L / c;
  std::printf("wave: c_d = %.2f m/s, arrival %.4g s (exact %.4g s), dt %.3g s\n", c, t_arrival, t_exact, sim.last_dt());
  EXPECT_NEAR(t_arrival, t_exact, 0.02 * t_exact);
}

TEST(Mechanics, FreeBodyHeatedUniformlyExpandsWithoutStress) {
  for (int dim : {2, 3}) {
    test::SimpleMaterial sm;
    sm.expansion = 1.5e-5;
    Deck deck = test::make_deck(test::make_material(sm), Integration::reduced,
                                dim == 2 ? PlaneMode::generalized_plane_strain : PlaneMode::plane_strain);
    // Symmetry planes only: x on xmin, y on ymin (and z on zmin) — no restraint on expansion.
    deck.mechanical_bcs = {test::fixed("xmin", true, false), test::fixed("ymin", false, true)};
    if (dim == 3) deck.mechanical_bcs.push_back(test::fixed("zmin", false, false, true));
    // Heat every node (all lie on ymin or ymax: one cell thick) from 0 to 100 °C over 0.1 s.
    deck.thermal_bcs = {ramp_temperature("ymin", 0.1, 0.0, 100.0), ramp_temperature("ymax", 0.1, 0.0, 100.0)};
    deck.initial.temperature = 0.0;
    deck.time.end_time = 0.2;
    deck.time.target_dt = Table1D(2e-5);
    deck.time.bulk_viscosity = 0.06;
    const Mesh mesh = box(dim, 8, 1, 2, 0.08, 0.01, 0.02);
    Simulation sim(deck, mesh, Communicator::world());
    sim.initialize();
    run_to(sim, 0.2);
    const double strain = sm.expansion * 100.0, sigma_scale = sm.youngs_modulus * strain;
    double max_stress = 0.0;
    for (double s : cell_stress(sim.model())) max_stress = std::max(max_stress, std::abs(s));
    const Model& m = sim.model();
    double ux_end = 0.0;
    for (int i = 0; i < m.num_nodes; ++i)
      if (std::abs(m.x[i * 3] - 0.08) < 1e-12) ux_end = m.u[i * 3];
    std::printf("%dD free expansion: max |sigma| %.3g Pa (scale %.3g), ux(L) %.6g (exact %.6g), KE/SE max %.3g\n", dim,
                max_stress, sigma_scale, ux_end, strain * 0.08, sim.energy().ke_se.value);
    EXPECT_LT(max_stress, 2e-3 * sigma_scale);
    EXPECT_NEAR(ux_end, strain * 0.08, 2e-3 * strain * 0.08);
    if (dim == 2) {
      EXPECT_NEAR(sim.model().out_of_plane.strain, strain, 2e-3 * strain);
    }
  }
}

TEST(Mechanics, SkewMirrorPlaneOnAFixedNodeActsAsThePinBothImply) {
  // A free 2D body held by `fixed` x on xmin and a skew mirror plane, normal (1, −1), on the corner node at the
  // origin. The corner has u_x = 0 (fixed) and u_x = u_y (mirror): both hold only if it does not move, so the run
  // must be the one with that node pinned (fixed x and y), bit for bit, whatever the order of the conditions.
  test::SimpleMaterial sm;
  sm.expansion = 1.5e-5;
  auto run = [&](std::vector<MechanicalBc> bcs) {
    Deck deck = test::make_deck(test::make_material(sm), Integration::reduced, PlaneMode::generalized_plane_strain);
    deck.mechanical_bcs = std::move(bcs);
    deck.thermal_bcs = {ramp_temperature("ymin", 0.1, 0.0, 100.0), ramp_temperature("ymax", 0.1, 0.0, 100.0)};
    deck.initial.temperature = 0.0;
    deck.time.end_time = 0.2;
    deck.time.target_dt = Table1D(2e-5);
    auto sim = std::make_unique<Simulation>(deck, box(2, 8, 1, 1, 0.08, 0.01, 1.0), Communicator::world());
    sim->initialize();
    run_to(*sim, 0.2);
    return sim;
  };
  MechanicalBc mirror;
  mirror.group = "origin";
  mirror.kind = MechanicalBcKind::symmetry;
  mirror.normal = {1.0 / std::sqrt(2.0), -1.0 / std::sqrt(2.0), 0.0};
  const auto skew = run({mirror, test::fixed("xmin", true, false)});  // the mirror first: order must not matter
  const auto pin = run({test::fixed("xmin", true, false), test::fixed("origin", false, true)});
  ASSERT_EQ(skew->model().skew_constraints.size(), 1u);
  EXPECT_EQ(skew->model().u, pin->model().u);
  EXPECT_EQ(cell_stress(skew->model()), cell_stress(pin->model()));
  double ux_end = 0.0;
  for (int i = 0; i < skew->model().num_nodes; ++i)
    if (std::abs(skew->model().x[i * 3] - 0.08) < 1e-12) ux_end = skew->model().u[i * 3];
  EXPECT_NEAR(ux_end, sm.expansion * 100.0 * 0.08, 2e-3 * sm.expansion * 100.0 * 0.08) << "free expansion along x";
}

namespace {
/// A 3D bar (4 cells along x, one cell thick), x fixed on both ends, lateral faces free, heated uniformly to
/// 100 K over 1 s through its ymin and ymax faces (every node lies on one of them).
struct RestrainedBar {
  test::SimpleMaterial material;
  Deck deck;
  Mesh mesh;
};
RestrainedBar restrained_bar(double yield_stress, double end, Table1D target_dt) {
  RestrainedBar b;
  b.material.expansion = 1.2e-5;
  b.material.yield_stress = yield_stress;
  b.deck = test::make_deck(test::make_material(b.material), Integration::full);
  b.deck.mechanical_bcs = {test::fixed("xmin", true, false), test::fixed("xmax", true, false),
                           test::fixed("ymin", false, true), test::fixed("zmin", false, false, true)};
  b.deck.thermal_bcs = {ramp_temperature("ymin", 1.0, 0.0, 100.0), ramp_temperature("ymax", 1.0, 0.0, 100.0)};
  b.deck.initial.temperature = 0.0;
  b.deck.time.end_time = end;
  b.deck.time.target_dt = std::move(target_dt);
  b.mesh = box(3, 4, 1, 1, 0.04, 0.01, 0.01);
  return b;
}
}  // namespace

TEST(Mechanics, RestrainedBarHeatedFollowsThermalStressUntilYield) {
  // σ_x = −E α ΔT, σ_y = σ_z = 0, until |σ_x| = σ_Y (ΔT = σ_Y/(E α) = 62.5 K).
  const RestrainedBar bar = restrained_bar(150e6, 1.0, Table1D(1e-4));
  const test::SimpleMaterial& sm = bar.material;
  Simulation sim(bar.deck, bar.mesh, Communicator::world());
  sim.initialize();
  for (double t : {0.3, 0.5, 1.0}) {
    run_to(sim, t);
    const double dT = 100.0 * t;
    const double expect = -std::min(sm.youngs_modulus * sm.expansion * dT, sm.yield_stress);
    const std::vector<double> s = cell_stress(sim.model());
    for (int c = 0; c < 4; ++c) {
      EXPECT_NEAR(s[c * 6 + 0], expect, 5e-3 * std::abs(expect)) << "t = " << t << " cell " << c;
      EXPECT_NEAR(s[c * 6 + 1], 0.0, 5e-3 * std::abs(expect));
      EXPECT_NEAR(s[c * 6 + 2], 0.0, 5e-3 * std::abs(expect));
    }
    std::printf("restrained bar t = %.1f: sigma_x %.5g MPa (expected %.5g)\n", t, s[0] * 1e-6, expect * 1e-6);
  }
}

TEST(Mechanics, ScheduledTargetStepIsFollowedAndKeepsTheQuasiStaticAnswer) {
  // The restrained bar again, with a target step growing 4x over the run: every step takes the schedule's value
  // at its start (or lands on an output: the last step, and before it the first of two equal steps when the
  // output is less than two steps away), the masses follow without a forced pass each step, and the stress is
  // still −E α ΔT.
  const RestrainedBar bar = restrained_bar(1e30, 0.5, Table1D({0.0, 0.2}, {5e-5, 2e-4}));
  const test::SimpleMaterial& sm = bar.material;
  const Deck& deck = bar.deck;
  Simulation sim(bar.deck, bar.mesh, Communicator::world());
  sim.initialize();
  int off_schedule = 0, steps = 0;
  while (sim.time() < 0.5 - 1e-12) {
    const double expected = deck.time.target_dt(sim.time());
    const double t0 = sim.time();
    sim.step(0.5);
    ++steps;
    const double half_way = 0.5 * (0.5 - t0);  // the first of two equal steps to the output
    if (std::abs(sim.last_dt() - expected) > 1e-12 * expected && sim.time() < 0.5 - 1e-12 &&
        std::abs(sim.last_dt() - half_way) > 1e-12 * half_way)
      ++off_schedule;
    ASSERT_LE(sim.last_dt(), expected * (1.0 + 1e-12)) << "t = " << t0;
  }
  EXPECT_EQ(off_schedule, 0);
  // The ramp Δt(t) = a + b t over 0.2 s takes ∫ dt / Δt = ln(4) / b steps, then 0.3 s at 2e-4: 1848 + 1500.
  EXPECT_NEAR(steps, std::log(4.0) / 7.5e-4 + 1500, 3);
  const double expect = -sm.youngs_modulus * sm.expansion * 50.0;
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(cell_stress(sim.model())[c * 6], expect, 5e-3 * std::abs(expect)) << c;
  EXPECT_LT(sim.energy().ke_se.value, 0.05);
}

namespace {

/// A slice 10 mm long in x, one cell (0.5 mm) thick, with a through-thickness temperature gradient that
/// develops from a chilled face; the out-of-plane directions are generalized plane strain.
std::vector<double> slice_stress(int dim, std::vector<double>& ez_out) {
  test::SimpleMaterial sm;
  sm.expansion = 2e-5;
  sm.yield_stress = 1e30;
  sm.youngs_modulus = 40e9;
  Deck deck = test::make_deck(test::make_material(sm), Integration::reduced,
                              dim == 2 ? PlaneMode::generalized_plane_strain : PlaneMode::plane_strain);
  deck.initial.temperature = 1000.0;
  ThermalBc chill;
  chill.group = "xmin";
  chill.kind = ThermalBcKind::temperature;
  chill.value = Table1D(500.0);
  deck.thermal_bcs = {chill};
  deck.mechanical_bcs = {test::fixed("ymin", false, true), tie("ymax", 1), test::fixed("origin", true, false)};
  if (dim == 3) deck.mechanical_bcs.insert(deck.mechanical_bcs.end(), {test::fixed("zmin", false, false, true), tie("zmax", 2)});
  deck.time.end_time = 2.0;
  deck.time.target_dt = Table1D(1e-4);
  deck.time.bulk_viscosity = 0.06;
  const int nx = 20;
  const Mesh mesh = box(dim, nx, 1, 1, 0.01, 0.5e-3, 0.5e-3);
  Simulation sim(deck, mesh, Communicator::world());
  sim.initialize();
  run_to(sim, 2.0);
  ez_out.push_back(sim.model().out_of_plane.strain);
  return cell_stress(sim.model());
}

}  // namespace

TEST(Mechanics, GeneralizedPlaneStrainSliceEqualsTiedHexSlice) {
  std::vector<double> ez;
  const std::vector<double> s2 = slice_stress(2, ez), s3 = slice_stress(3, ez);
  double peak = 0.0, diff_zz = 0.0, diff_yy = 0.0;
  for (int c = 0; c < 20; ++c) {
    peak = std::max(peak, std::abs(s3[c * 6 + 2]));
    diff_zz = std::max(diff_zz, std::abs(s2[c * 6 + 2] - s3[c * 6 + 2]));
    diff_yy = std::max(diff_yy, std::abs(s2[c * 6 + 1] - s3[c * 6 + 1]));
  }
  std::printf("GPS vs hex slice: peak sigma_zz %.4g MPa, max difference zz %.3g MPa, yy %.3g MPa\n", peak * 1e-6,
              diff_zz * 1e-6, diff_yy * 1e-6);
  EXPECT_GT(peak, 1e6);  // the case does develop thermal stress
  EXPECT_LT(diff_zz, 0.01 * peak);
  EXPECT_LT(diff_yy, 0.01 * peak);
}

TEST(Mechanics, RestartFromCheckpointIsBitForBit) {
  test::SimpleMaterial sm;
  sm.expansion = 2e-5;
  sm.yield_stress = 5e6;
  Deck deck = test::make_deck(test::make_material(sm), Integration::reduced, PlaneMode::generalized_plane_strain);
  deck.initial.temperature = 1000.0;
  deck.thermal_bcs = {ramp_temperature("xmin", 0.05, 1000.0, 600.0)};
  deck.mechanical_bcs = {test::fixed("ymin", false, true), test::fixed("origin", true, false)};
  deck.time.end_time = 0.1;
  deck.time.target_dt = Table1D(1e-4);
  deck.time.mass_scaling_interval = 37;
  const Mesh mesh = box(2, 10, 3, 1, 0.01, 0.003, 1);
  // Checkpoints are taken at step boundaries (never by shortening a step), so the step sequences agree.
  Simulation full(deck, mesh, Communicator::world());
  full.initialize();
  for (int k = 0; k < 1000; ++k) full.step();

  const std::filesystem::path ck = std::filesystem::temp_directory_path() / "meniscus_restart_test.bin";
  {
    Simulation first(deck, mesh, Communicator::world());
    first.initialize();
    for (int k = 0; k < 437; ++k) first.step();
    first.write_checkpoint(ck);
  }
  Simulation second(deck, mesh, Communicator::world());
  second.initialize();
  second.read_checkpoint(ck);
  for (int k = 437; k < 1000; ++k) second.step();
  std::filesystem::remove(ck);
  EXPECT_EQ(full.steps(), second.steps());
  const Model &a = full.model(), &b = second.model();
  for (std::size_t i = 0; i < a.u.size(); ++i) ASSERT_EQ(a.u[i], b.u[i]) << "dof " << i;
  for (std::size_t i = 0; i < a.T.size(); ++i) ASSERT_EQ(a.T[i], b.T[i]) << "node " << i;
  const std::vector<double> sa = cell_stress(full.model()), sb = cell_stress(second.model());
  for (std::size_t i = 0; i < sa.size(); ++i) ASSERT_EQ(sa[i], sb[i]);
}

TEST(Stability, FixedStepAboveALimitIsRefusedAndBelowItRunsStable) {
  test::SimpleMaterial sm;
  sm.expansion = 2e-5;
  Deck deck = test::make_deck(test::make_material(sm), Integration::reduced, PlaneMode::plane_strain);
  deck.initial.temperature = 800.0;
  deck.thermal_bcs = {ramp_temperature("xmin", 1e-3, 800.0, 700.0)};
  deck.mechanical_bcs = {test::fixed("xmin", true, true)};
  deck.time.thermal_subcycling = false;
  const Mesh mesh = box(2, 10, 4, 1, 0.01, 0.004, 1);
  // The natural limits at t = 0.
  Simulation probe(deck, mesh, Communicator::world());
  probe.initialize();
  const double dt_mech = probe.mechanical_limit().dt * deck.time.safety_factor;
  const double dt_th = probe.thermal_limit().dt * deck.time.safety_factor;
  ASSERT_LT(dt_mech, dt_th);
  // Mechanical: 1.1 × limit refused with a message naming the limit; 0.9 × runs 2000 steps with bounded energy.
  for (double factor : {1.1, 0.9}) {
    Deck d = deck;
    d.time.fixed_dt = factor * dt_mech;
    d.time.end_time = 2000 * d.time.fixed_dt;
    Simulation sim(d, mesh, Communicator::world());
    sim.initialize();
    if (factor > 1) {
      try {
        sim.step();
        FAIL() << "a step above the mechanical limit was accepted";
      } catch (const NumericalError& e) {
        EXPECT_NE(std::string(e.what()).find("mechanical stability limit"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("cell"), std::string::npos) << e.what();
      }
    } else {
      EXPECT_NO_THROW(run_to(sim, d.time.end_time));
      EXPECT_LT(sim.energy().kinetic, 10.0 * (sim.energy().strain + 1e-30));
    }
  }
  // Thermal: make the mechanics irrelevant (E tiny: c_d ≈ 1 mm/s), then the same for the thermal limit.
  sm.youngs_modulus = 1e-2;
  deck = test::make_deck(test::make_material(sm), Integration::reduced, PlaneMode::plane_strain);
  deck.initial.temperature = 800.0;
  deck.thermal_bcs = {ramp_temperature("xmin", 1e-3, 800.0, 700.0)};
  deck.time.thermal_subcycling = false;
  Simulation probe2(deck, mesh, Communicator::world());
  probe2.initialize();
  const double dt_th2 = probe2.thermal_limit().dt * deck.time.safety_factor;
  for (double factor : {1.1, 0.9}) {
    Deck d = deck;
    d.time.fixed_dt = factor * dt_th2;
    d.time.end_time = 400 * d.time.fixed_dt;
    Simulation sim(d, mesh, Communicator::world());
    sim.initialize();
    if (factor > 1) {
      EXPECT_THROW(
          {
            try {
              sim.step();
            } catch (const NumericalError& e) {
              EXPECT_NE(std::string(e.what()).find("thermal stability limit"), std::string::npos) << e.what();
              throw;
            }
          },
          NumericalError);
    } else {
      EXPECT_NO_THROW(run_to(sim, d.time.end_time));
      for (double T : sim.model().T) {
        EXPECT_GE(T, 700.0 - 1e-6);  // discrete maximum principle holds for a stable step on squares
        EXPECT_LE(T, 800.0 + 1e-6);
      }
    }
  }
}
