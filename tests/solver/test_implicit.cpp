// SPDX-License-Identifier: MIT
// The implicit method through the Simulation (solver/implicit_stepper.hpp):
//  - a restrained bar cooled through its yield (σ_x = min(E α |ΔT|, σ_Y(T)), exact for a uniform field) agrees
//    with the closed form to the Newton tolerance and with the explicit method to the explicit's own error,
//    in 3D and in generalized plane strain;
//  - a forced non-convergence (at most three Newton iterations a step) cuts the step back and recovers: the run
//    ends at the same answer as the unforced one;
//  - a checkpointed implicit run restarts bit for bit; heat is conserved to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "meniscus/mesh/structured_mesh.hpp"
#include "meniscus/solver/implicit_stepper.hpp"
#include "meniscus/solver/load_case.hpp"
#include "meniscus/solver/output_fields.hpp"
#include "meniscus/solver/simulation.hpp"
#include "support/test_decks.hpp"

using namespace meniscus;

namespace {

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

constexpr double E = 200e9, alpha = 1.2e-5;

/// σ_Y falls from 150 MPa at 20 °C to 50 MPa at 220 °C: the bar, heated 200 K in 1 s, yields at ΔT ≈ 36 K and
/// then follows the falling yield stress down. One cell thick, every node prescribed: T is uniform.
struct Bar {
  Deck deck;
  Mesh mesh;
};
Bar heated_bar(int dim, TimeMethod method) {
  test::SimpleMaterial sm;
  sm.youngs_modulus = E;
  sm.expansion = alpha;
  Bar b;
  MaterialConfig m = test::make_material(sm);
  m.yield_stress = Table1D({20.0, 220.0}, {150e6, 50e6});
  b.deck = test::make_deck(m, dim == 3 ? Integration::full : Integration::reduced,
                           dim == 3 ? PlaneMode::plane_strain : PlaneMode::generalized_plane_strain);
  b.deck.mechanical_bcs = {test::fixed("xmin", true, false), test::fixed("xmax", true, false),
                           test::fixed("ymin", false, true)};
  if (dim == 3) b.deck.mechanical_bcs.push_back(test::fixed("zmin", false, false, true));
  b.deck.thermal_bcs = {ramp_temperature("ymin", 1.0, 20.0, 220.0), ramp_temperature("ymax", 1.0, 20.0, 220.0)};
  b.deck.initial.temperature = 20.0;
  b.deck.time.end_time = 1.0;
  b.deck.time.method = method;
  if (method == TimeMethod::explicit_dynamic) {
    b.deck.time.target_dt = Table1D(1e-4);
  } else {
    b.deck.time.bulk_viscosity = 0.0;
    b.deck.time.implicit.initial_dt = 1e-3;
    b.deck.time.implicit.max_dt = 0.02;
  }
  BoxSpec s;
  s.dim = dim;
  s.cells = {4, 1, 1};
  s.length = {0.04, 0.01, 0.01};
  b.mesh = make_box_mesh(s);
  return b;
}

/// σ_x of a uniform bar restrained in x: −E α ΔT elastically (3D, and GPS whose e_z is free: uniaxial stress),
/// capped at −σ_Y(T).
double bar_stress(double t) {
  const double dT = 200.0 * t, T = 20.0 + dT;
  const double yield = 150e6 + (50e6 - 150e6) * (T - 20.0) / 200.0;
  return -std::min(E * alpha * dT, yield);
}

}  // namespace

TEST(Implicit, RestrainedBarAgreesWithTheClosedFormAndWithTheExplicitMethod) {
  for (int dim : {3, 2}) {
    const Bar imp = heated_bar(dim, TimeMethod::implicit_static), exp = heated_bar(dim, TimeMethod::explicit_dynamic);
    Simulation si(imp.deck, imp.mesh, Communicator::world()), se(exp.deck, exp.mesh, Communicator::world());
    si.initialize();
    se.initialize();
    for (double t : {0.1, 0.3, 0.6, 1.0}) {
      run_to(si, t);
      run_to(se, t);
      const std::vector<double> a = cell_stress(si.model()), b = cell_stress(se.model());
      const double expect = bar_stress(t);
      double worst_closed = 0.0, worst_methods = 0.0;
      for (int c = 0; c < 4; ++c) {
        worst_closed = std::max(worst_closed, std::abs(a[c * 6] - expect) / std::abs(expect));
        worst_methods = std::max(worst_methods, std::abs(a[c * 6] - b[c * 6]) / std::abs(expect));
        for (int k = 1; k < 6; ++k) EXPECT_NEAR(a[c * 6 + k], 0.0, 1e-6 * std::abs(expect)) << "dim " << dim << " k " << k;
      }
      std::printf("%dD bar t = %.1f s: sigma_x implicit %.6g MPa, explicit %.6g MPa, closed form %.6g MPa: implicit "
                  "off %.1e, explicit off the implicit %.1e (relative)\n",
                  dim, t, a[0] * 1e-6, b[0] * 1e-6, expect * 1e-6, worst_closed, worst_methods);
      EXPECT_LE(worst_closed, 1e-6) << "dim " << dim << " t " << t;
      EXPECT_LE(worst_methods, 5e-3) << "dim " << dim << " t " << t;  // the explicit's own tolerance (test_mechanics)
    }
    std::printf("%dD bar: implicit %ld steps, explicit %ld steps\n", dim, si.steps(), se.steps());
    EXPECT_LT(si.steps() * 50, se.steps());
  }
}

TEST(Implicit, ForcedNonConvergenceCutsTheStepBackAndRecovers) {
  // Weiner–Boley by the implicit method to 1 s, with Newton allowed three iterations a step (the birth of a cell
  // needs up to five): the steps that need more fail, are cut back and retried, and the run ends at the same
  // answer as with the default twelve, to within the time-discretization error of that answer.
  const std::string deck = std::string(MENISCUS_SOURCE_DIR) + "/cases/weiner_boley_2d_implicit.toml";
  auto run = [&](int max_iterations, double max_dt) {
    const Case c = load_case(deck, {"time.end=1.0", "output.times=[1.0]", "time.max_dt=" + std::to_string(max_dt),
                                    "time.max_iterations=" + std::to_string(max_iterations)});
    auto sim = std::make_unique<Simulation>(c.deck, c.mesh, Communicator::world());
    sim->initialize();
    run_to(*sim, 1.0);
    return sim;
  };
  const auto forced = run(3, 0.005), free = run(12, 0.005), half = run(12, 0.0025);
  const ImplicitCounters& k = forced->implicit()->state.counters;
  const ImplicitCounters& f = free->implicit()->state.counters;
  std::printf("max 3 iterations: %ld steps, %ld attempts, %ld cut-backs; max 12: %ld steps, %ld attempts, %ld "
              "cut-backs\n", forced->steps(), k.attempts, k.cutbacks, free->steps(), f.attempts, f.cutbacks);
  EXPECT_GT(k.cutbacks, f.cutbacks + 10);
  EXPECT_DOUBLE_EQ(forced->time(), 1.0);
  // RMS over the cells of σ_y and over the nodes of T.
  auto rms_sy = [](const Simulation& a, const Simulation& b) {
    const std::vector<double> x = cell_stress(a.model()), y = cell_stress(b.model());
    double s = 0.0;
    for (std::size_t i = 0; i < x.size(); i += 6) s += (x[i + 1] - y[i + 1]) * (x[i + 1] - y[i + 1]);
    return std::sqrt(s / double(x.size() / 6));
  };
  auto rms_T = [](const Simulation& a, const Simulation& b) {
    double s = 0.0;
    for (std::size_t i = 0; i < a.model().T.size(); ++i) s += std::pow(a.model().T[i] - b.model().T[i], 2);
    return std::sqrt(s / double(a.model().T.size()));
  };
  const double d_sy = rms_sy(*forced, *free), e_sy = 2.0 * rms_sy(*free, *half);
  const double d_T = rms_T(*forced, *free), e_T = 2.0 * rms_T(*free, *half);
  std::printf("  RMS sigma_y: forced - free %.4f MPa, error of free (Richardson, 2 |free - half step|) %.4f MPa\n"
              "  RMS T: forced - free %.4f K, error of free %.4f K\n", d_sy * 1e-6, e_sy * 1e-6, d_T, e_T);
  // Both runs are converged and differ by their step sequences only (backward Euler, first order in time); the
  // forced run's steps are no longer than the free run's, so it lies no farther from the free one than the free
  // one lies from the time-converged answer.
  EXPECT_LE(d_sy, e_sy);
  EXPECT_LE(d_T, e_T);
}

TEST(Implicit, CheckpointRestartIsBitForBitAndHeatIsConserved) {
  const std::string deck = std::string(MENISCUS_SOURCE_DIR) + "/cases/weiner_boley_2d_implicit.toml";
  const Case c = load_case(deck, {"time.end=0.6", "output.times=[0.6]"});
  const std::filesystem::path dir = std::filesystem::path(MENISCUS_BINARY_DIR) / "implicit_restart";
  std::filesystem::create_directories(dir);
  Simulation whole(c.deck, c.mesh, Communicator::world());
  whole.initialize();
  run_to(whole, 0.3);
  whole.write_checkpoint(dir / "checkpoint.bin");
  run_to(whole, 0.6);
  Simulation restarted(c.deck, c.mesh, Communicator::world());
  restarted.initialize();
  restarted.read_checkpoint(dir / "checkpoint.bin");
  run_to(restarted, 0.6);
  EXPECT_EQ(restarted.steps(), whole.steps());
  EXPECT_EQ(restarted.model().u, whole.model().u);
  EXPECT_EQ(restarted.model().T, whole.model().T);
  EXPECT_EQ(cell_stress(restarted.model()), cell_stress(whole.model()));
  EXPECT_EQ(restarted.implicit()->state.counters.newton_iterations, whole.implicit()->state.counters.newton_iterations);
  const EnergyAudit& e = whole.energy();
  std::printf("implicit heat balance: boundary %.12g J, stored %.12g J\n", e.boundary_heat, e.stored_enthalpy_change);
  EXPECT_NEAR(e.stored_enthalpy_change, e.boundary_heat, 1e-12 * std::abs(e.boundary_heat));
}
