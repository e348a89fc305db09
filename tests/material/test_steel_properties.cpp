// SPDX-License-Identifier: MIT
// Phase fractions and property tables of plain-carbon steel against values worked by hand from the formulas of
// docs/materials.md (the Fe–C lines of model PB, Harste's conductivity, the enthalpy), plus the structural properties: fractions sum to one, the solidus and
// liquidus are hit exactly, thermal expansion is continuous, enthalpy is monotonic.
#include <gtest/gtest.h>

#include <cmath>

#include "meniscus/core/error.hpp"
#include "meniscus/material/steel_properties.hpp"

using namespace meniscus;

namespace {
const PhaseModel paper{0.27, 1500.7, 1411.79, 10.0};
}

TEST(PhaseFractions, SpecificationTableFor027C) {
  struct Row { double t, l, d, g, a; };
  const Row rows[] = {{1500.7, 1, 0, 0, 0},          {1490, 0.8797, 0.1203, 0, 0},   {1480, 0.7672, 0.2328, 0, 0},
                      {1475, 0.7109, 0.1559, 0.1331, 0}, {1470, 0.6547, 0.0136, 0.3317, 0}, {1450, 0.4298, 0, 0.5702, 0},
                      {1411.79, 0, 0, 1, 0},          {800, 0, 0, 0.5586, 0.4414}};
  for (const Row& r : rows) {
    const PhaseFractions f = steel_phase_fractions(r.t, 0.27, 1500.7, 1411.79);
    SCOPED_TRACE(r.t);
    EXPECT_NEAR(f.liquid, r.l, 6e-5);  // the table is printed to 4 decimals
    EXPECT_NEAR(f.delta, r.d, 6e-5);
    EXPECT_NEAR(f.gamma, r.g, 6e-5);
    EXPECT_NEAR(f.alpha, r.a, 6e-5);
  }
}

TEST(PhaseFractions, SumToOneAndHitSolidusAndLiquidusExactly) {
  for (double c : {0.0, 0.05, 0.1, 0.27, 0.6, 0.9}) {
    const PhaseModel m{c, 1500.0 - 50.0 * c, 1440.0 - 60.0 * c, 10.0};
    for (double t = 0.0; t <= 1700.0; t += 0.37) {
      const PhaseFractions f = steel_phase_fractions(m, t);
      EXPECT_NEAR(f.liquid + f.delta + f.gamma + f.alpha, 1.0, 1e-15) << c << " " << t;
      EXPECT_GE(std::min({f.liquid, f.delta, f.gamma, f.alpha}), 0.0) << c << " " << t;
    }
    EXPECT_EQ(steel_phase_fractions(m, m.solidus).liquid, 0.0);
    EXPECT_EQ(steel_phase_fractions(m, m.liquidus).liquid, 1.0);
    EXPECT_GT(steel_phase_fractions(m, std::nextafter(m.solidus, 2000.0)).liquid, 0.0);
    EXPECT_LT(steel_phase_fractions(m, std::nextafter(m.liquidus, 0.0)).liquid, 1.0);
  }
}

TEST(PhaseFractions, PeritecticOf027CAndLowCarbonTransformation) {
  // δ peaks at f_s at the shifted peritectic, T′ = 1495 °C ↔ T = 1495 + (1500.7 − 1516.094) °C
  const double t_peritectic = 1495.0 + 1500.7 - binary_liquidus(0.27);
  EXPECT_NEAR(t_peritectic, 1479.6, 0.01);
  EXPECT_NEAR(steel_phase_fractions(paper, t_peritectic).delta, 0.237, 5e-4);
  EXPECT_EQ(steel_phase_fractions(paper, t_peritectic - 10.0 - 1e-9).delta, 0.0);  // δ gone at 1469.6 °C
  // 0.05 %C: γ appears at T′ = 1394 + 1122 %C, δ gone at T′ = 1394 + 594.1 %C (both below the blend)
  const PhaseModel low{0.05, 1530.0, 1500.0, 10.0};
  const double shift = low.liquidus - binary_liquidus(0.05);
  EXPECT_NEAR(delta_share_of_solid(1394.0 + 1122.2 * 0.05 + shift + 0.01, low), 1.0, 1e-12);
  EXPECT_LT(delta_share_of_solid(1394.0 + 1122.2 * 0.05 + shift - 0.1, low), 1.0);
  EXPECT_EQ(delta_share_of_solid(1394.0 + 594.1 * 0.05 + shift - 0.01, low), 0.0);
  // α starts at A3 = 912 − 240.26 %C = 847 °C for 0.27 %C, and is complete 10 °C below A1
  EXPECT_EQ(alpha_share_of_austenite(847.2, 0.27), 0.0);
  EXPECT_GT(alpha_share_of_austenite(846.8, 0.27), 0.0);
  EXPECT_EQ(alpha_share_of_austenite(716.9, 0.27), 1.0);
}

TEST(SteelProperties, ConductivitySpotValues) {
  auto k = [](double t) { return steel_conductivity(t, 0.27, steel_phase_fractions(paper, t)); };
  EXPECT_NEAR(k(20.0), 54.65, 0.005);  // the spec prints 54.6; its formula gives 54.65 by hand
  EXPECT_NEAR(k(1000.0), 29.95, 0.01);
  EXPECT_NEAR(k(1400.0), 33.3, 0.05);
  EXPECT_NEAR(k(1550.0), 39.0, 1e-12);
}

TEST(SteelProperties, EnthalpySpotValuesAndMonotonicTable) {
  auto h = [](double t) { return steel_enthalpy(t, 1500.7, steel_phase_fractions(paper, t)); };
  EXPECT_NEAR(eurocode_enthalpy(20.0), 0.0, 1e-9);
  EXPECT_NEAR(h(900.0), 632.1e3, 0.1e3);
  EXPECT_NEAR(h(1411.79), 968.7e3, 0.1e3);
  EXPECT_NEAR(h(1500.7), 1323e3, 1e3);
  EXPECT_NEAR(h(1550.0), 1364e3, 1e3);
  EXPECT_NEAR(h(1500.7) - h(1411.79), 355e3, 1e3);
  // EN 1993-1-2 c(T) is the derivative of the integrated enthalpy (central difference, away from the breaks)
  EXPECT_NEAR((eurocode_enthalpy(300.001) - eurocode_enthalpy(299.999)) / 0.002,
              425 + 0.773 * 300 - 1.69e-3 * 9e4 + 2.22e-6 * 2.7e7, 1e-3);
  EXPECT_NEAR((eurocode_enthalpy(700.001) - eurocode_enthalpy(699.999)) / 0.002, 666 + 13002.0 / 38.0, 1e-3);
  MaterialConfig m;
  ASSERT_TRUE(apply_steel_grade("paper_0.27C", m));
  resolve_steel_tables(m);
  EXPECT_TRUE(m.thermal.enthalpy.is_increasing());
  for (double t = 0.0; t < 1999.0; t += 0.013) ASSERT_GT(h(t + 0.013), h(t)) << t;
}

TEST(SteelProperties, ThermalExpansionValuesContinuityAndFreeze) {
  auto tle = [](double t) { return steel_thermal_strain(t, 1411.79, paper); };
  EXPECT_NEAR(tle(1300.0), -0.256e-2, 0.002e-2);
  EXPECT_NEAR(tle(1000.0), -0.930e-2, 0.005e-2);
  EXPECT_NEAR(tle(20.0), -2.11e-2, 0.01e-2);
  EXPECT_EQ(tle(1411.79), 0.0);
  EXPECT_EQ(tle(1550.0), 0.0);  // frozen above the solidus
  EXPECT_NEAR((tle(1400.0) - tle(1000.0)) / 400.0, 2.3e-5, 0.1e-5);
  // continuous: no jump at any of the model's breaks, and bounded slope everywhere
  for (double t : {1411.79, 912.0 - 240.26 * 0.27, 727.0, 717.0, 900.0, 800.0, 20.0}) {
    EXPECT_NEAR(tle(t + 1e-9), tle(t - 1e-9), 1e-12) << t;  // slope ≤ 1e-4/K gives 2e-13
  }
  double max_slope = 0.0;
  for (double t = 0.0; t < 1411.0; t += 0.05) max_slope = std::max(max_slope, std::abs(tle(t + 0.05) - tle(t)) / 0.05);
  EXPECT_LT(max_slope, 2e-4);  // steepest in the pearlite ramp below A1; a jump of 1e-5 would show as 2e-4
}

TEST(SteelProperties, YoungsModulusSpotValues) {
  const double gpa = 1e9;
  EXPECT_NEAR(steel_youngs_modulus(800.0, 1411.79), 54.8 * gpa, 0.05 * gpa);
  EXPECT_NEAR(steel_youngs_modulus(1000.0, 1411.79), 20.0 * gpa, 0.05 * gpa);
  EXPECT_NEAR(steel_youngs_modulus(1300.0, 1411.79), 11.95 * gpa, 0.05 * gpa);
  EXPECT_NEAR(steel_youngs_modulus(1400.0, 1411.79), 8.61 * gpa, 0.05 * gpa);
  EXPECT_NEAR(steel_youngs_modulus(1411.79, 1411.79), 7.91 * gpa, 0.05 * gpa);
  EXPECT_EQ(steel_youngs_modulus(1550.0, 1411.79), steel_youngs_modulus(1411.79, 1411.79));
  EXPECT_EQ(steel_youngs_modulus(20.0, 1411.79), 210.0 * gpa);
}

TEST(SteelTables, ResolveFillsEmptyTablesKeepsUserTablesAndHitsTheTransitions) {
  MaterialConfig m;
  m.name = "shell";
  ASSERT_FALSE(apply_steel_grade("no_such_grade", m));
  ASSERT_TRUE(apply_steel_grade("paper_0.27C", m));
  EXPECT_EQ(m.model, MaterialModel::steel);
  EXPECT_EQ(m.thermal.density, 7400.0);
  m.thermal.conductivity = Table1D({0.0, 2000.0}, {30.0, 40.0});  // the user's
  resolve_steel_tables(m);
  EXPECT_EQ(m.thermal.conductivity.x().size(), 2u);
  EXPECT_EQ(m.thermal.conductivity(1000.0), 35.0);
  for (const Table1D* t : {&m.thermal.enthalpy, &m.thermal.liquid_fraction, &m.elastic.youngs_modulus,
                           &m.elastic.poisson_ratio, &m.elastic.thermal_strain, &m.steel.ferrite_fraction})
    EXPECT_FALSE(t->empty());
  // the generated grid has T_sol and T_liq as nodes, so the kinks of the liquid fraction are reproduced
  EXPECT_NEAR(m.thermal.liquid_fraction(1411.79), 0.0, 1e-12);
  EXPECT_NEAR(m.thermal.liquid_fraction(1500.7), 1.0, 1e-12);
  EXPECT_NEAR(m.thermal.liquid_fraction(1456.245), 0.5, 1e-12);
  EXPECT_NEAR(m.elastic.thermal_strain(20.0), steel_thermal_strain(20.0, 1411.79, paper), 1e-6);
  EXPECT_EQ(m.elastic.poisson_ratio(1000.0), 0.3);
  // enthalpy from the table against the function, within the 1 °C sampling error
  EXPECT_NEAR(m.thermal.enthalpy(1450.3), steel_enthalpy(1450.3, 1500.7, steel_phase_fractions(paper, 1450.3)), 50.0);
}

TEST(SteelTables, MissingSolidusIsAnInputErrorNamingTheMaterial) {
  MaterialConfig m;
  m.name = "mystery";
  m.model = MaterialModel::steel;
  try {
    resolve_steel_tables(m);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mystery"), std::string::npos);
  }
}
