// SPDX-License-Identifier: MIT
// Cheaper models must not change the answer: thermal sub-cycling and skipping fully liquid cells are compared
// with the full computation on a small Weiner–Boley slice (Table I, 0.25 mm cells, 2 s).
#include <gtest/gtest.h>

#include <cmath>

#include "meniscus/mesh/structured_mesh.hpp"
#include "meniscus/solver/output_fields.hpp"
#include "meniscus/solver/simulation.hpp"
#include "support/test_decks.hpp"

using namespace meniscus;

namespace {

Deck weiner_boley_slice() {
  test::SimpleMaterial sm;
  sm.density = 7500.0;
  sm.conductivity = 33.0;
  sm.specific_heat = 661.0;
  sm.latent_heat = 272e3;
  sm.solidus = 1494.35;
  sm.liquidus = 1494.45;
  sm.poisson_ratio = 0.3;
  sm.expansion = 2e-5;
  sm.reference_temperature = 1494.4;
  MaterialConfig m = test::make_material(sm, "table1");
  m.elastic.youngs_modulus = Table1D({1494.35, 1494.45}, {40e9, 14e9});
  m.yield_stress = Table1D({1000.0, 1494.35}, {20e6, 0.03e6});
  Deck d = test::make_deck(m, Integration::reduced, PlaneMode::generalized_plane_strain);
  d.blocks[0].skip_liquid = true;
  d.initial.temperature = 1495.0;
  ThermalBc chill;
  chill.group = "xmin";
  chill.kind = ThermalBcKind::temperature;
  chill.value = Table1D(1000.0);
  d.thermal_bcs = {chill};
  MechanicalBc tie;
  tie.group = "ymax";
  tie.kind = MechanicalBcKind::tie;
  tie.components = {false, true, false};
  d.mechanical_bcs = {test::fixed("ymin", false, true), tie, test::fixed("xmax", true, false)};
  d.time.end_time = 2.0;
  d.time.target_dt = Table1D(1e-4);
  d.time.bulk_viscosity = 0.06;
  return d;
}

struct Result {
  std::vector<double> T, sy;
  double peak = 0.0;
  long steps = 0, substeps = 0;
};

Result run(const Deck& d) {
  BoxSpec s;
  s.cells = {40, 1, 1};
  s.length = {0.01, 0.25e-3, 1.0};
  const Mesh mesh = make_box_mesh(s);
  Simulation sim(d, mesh, Communicator::world());
  const RunSummary sum = sim.run(RunOptions{.output_dir = {}, .restart_dir = {}, .progress = false});
  Result r;
  r.T = sim.model().T;
  const std::vector<double> st = cell_stress(sim.model());
  for (std::size_t c = 0; c < st.size() / 6; ++c) {
    r.sy.push_back(st[c * 6 + 1]);
    r.peak = std::max(r.peak, std::abs(st[c * 6 + 1]));
  }
  r.steps = sum.steps;
  r.substeps = sum.thermal_substeps;
  return r;
}

double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace

TEST(Coupling, ThermalSubcyclingLeavesTheTemperatureFieldUnchanged) {
  // Both ask for a 1e-2 s step, above the thermal limit (0.9 ρ c h²/2k ≈ 4.2e-3 s at 0.25 mm). Without
  // sub-cycling the whole increment drops to the thermal limit; with it, the mechanics takes 1e-2 s steps and the
  // heat equation three sub-steps inside each.
  Deck a = weiner_boley_slice();
  a.time.target_dt = Table1D(1e-2);
  a.time.thermal_subcycling = false;
  Deck b = a;
  b.time.thermal_subcycling = true;
  const Result ra = run(a), rb = run(b);
  const double dT = max_diff(ra.T, rb.T), ds = max_diff(ra.sy, rb.sy);
  std::printf("sub-cycling: %ld steps/%ld thermal vs %ld/%ld; max |dT| %.3g K, max |d sigma_y| %.3g MPa (peak %.3g)\n",
              ra.steps, ra.substeps, rb.steps, rb.substeps, dT, ds * 1e-6, ra.peak * 1e-6);
  EXPECT_GT(rb.substeps, rb.steps);  // it did sub-cycle
  EXPECT_LT(rb.steps, ra.steps);     // and took fewer mechanical steps
  // The heat equation sees only its own (smaller) sub-step: the temperature field is unchanged to within a few
  // hundredths of a kelvin. The stresses differ by what a 1e-2 s vs a 4e-3 s mechanical step does with mass
  // scaling (several MPa here), which is the subject of the step study in docs/verification.md, not of sub-cycling.
  EXPECT_LT(dT, 0.05);
}

TEST(Coupling, SkippingLiquidCellsMatchesTheNearZeroStrengthLiquid) {
  Deck a = weiner_boley_slice();
  a.blocks[0].skip_liquid = false;
  Deck b = weiner_boley_slice();
  b.blocks[0].skip_liquid = true;
  const Result ra = run(a), rb = run(b);
  const double dT = max_diff(ra.T, rb.T), ds = max_diff(ra.sy, rb.sy);
  std::printf("skip liquid: max |dT| %.3g K, max |d sigma_y| %.3g MPa (peak %.3g MPa)\n", dT, ds * 1e-6, ra.peak * 1e-6);
  EXPECT_EQ(dT, 0.0);  // the thermal field does not see the mechanics
  EXPECT_LT(ds, 0.03 * ra.peak);
}
