// SPDX-License-Identifier: MIT
// Gap heat transfer (paper eq. 28) and the mold polyline geometry against hand-computed values.
#include <gtest/gtest.h>

#include <array>

#include <cmath>

#include "meniscus/contact/gap_conductance.hpp"
#include "meniscus/contact/mold_surface.hpp"

namespace meniscus {
namespace {

TEST(GapConductance, RadiationMatchesAHandCalculation) {
  // σ (T_s² + T_m²)(T_s + T_m)/(1/ε_s + 1/ε_m − 1) with T_s = 1373.15 K, T_m = 473.15 K, ε = 0.8 / 0.5:
  // 5.670e-8 × 2.109e6 × 1846.3 / 2.25 = 98.1 W/m² K.
  EXPECT_NEAR(radiation_coefficient(1100.0, 200.0, 0.8, 0.5), 98.0, 1.0);
}

TEST(GapConductance, AirTableHoldsTheIncroperaPoints) {
  const Table1D k = air_conductivity_table();
  EXPECT_NEAR(k(300.0 - 273.15), 0.0263, 1e-12);
  EXPECT_NEAR(k(1000.0 - 273.15), 0.0667, 1e-12);
  // Between points the table interpolates linearly: 700 K lies half-way between 600 K and 800 K.
  EXPECT_NEAR(k(700.0 - 273.15), 0.5 * (0.0469 + 0.0573), 1e-12);
}

TEST(GapConductance, EqualsEquation28ForPrescribedGaps) {
  GapConductance h;
  h.critical_gap = 1e-4;
  h.gas_conductivity = Table1D(0.065);
  h.contact_resistance = 2e-4;
  const double ts = 1200.0, tm = 150.0;
  const double hr = radiation_coefficient(ts, tm, 0.8, 0.5);
  for (double d : {2e-4, 5e-4, 1e-3, 3e-3}) {
    const double expected = 1.0 / (d / 0.065 + 2e-4) + hr;
    EXPECT_NEAR(h(d, ts, tm), expected, 1e-12 * expected) << "d = " << d;
  }
  // At and below d0 (and under penetration) the coefficient is h0 = h(d0): continuous, constant.
  const double h0 = 1.0 / (1e-4 / 0.065 + 2e-4) + hr;
  for (double d : {1e-4, 5e-5, 0.0, -1e-5}) EXPECT_NEAR(h(d, ts, tm), h0, 1e-12 * h0) << "d = " << d;
  // The gas conductivity is taken at the mean temperature.
  h.gas_conductivity = Table1D({0.0, 2000.0}, {0.0, 0.2});
  const double k_mean = 0.2 * 0.5 * (ts + tm) / 2000.0;
  EXPECT_NEAR(h(1e-3, ts, tm), 1.0 / (1e-3 / k_mean + 2e-4) + hr, 1e-9);
}

TEST(GapConductance, ExplicitH0HoldsToD0AndJoinsEquation28Continuously) {
  // With h0 the touching interface conducts h0; a wider gap adds (d − d0)/k in series with the contact's own
  // 1/(h0 − h_rad), radiation in parallel: eq. 28 with R_c = 1/(h0 − h_rad) − d0/k.
  GapConductance h;
  h.critical_gap = 1e-4;
  h.gas_conductivity = air_conductivity_table();
  h.contact_conductance = 2000.0;
  const double ts = 1250.0, tm = 150.0;
  const double hr = radiation_coefficient(ts, tm, 0.8, 0.5), k = h.gas_conductivity(0.5 * (ts + tm));
  for (double d : {-1e-5, 0.0, 5e-5, 1e-4}) EXPECT_EQ(h(d, ts, tm), 2000.0) << "d = " << d;
  EXPECT_NEAR(h(1e-4 * (1 + 1e-12), ts, tm), 2000.0, 1e-6) << "continuous at d0";
  const double rc = 1.0 / (2000.0 - hr) - 1e-4 / k;
  for (double d : {2e-4, 5e-4, 2e-3}) EXPECT_NEAR(h(d, ts, tm), 1.0 / (d / k + rc) + hr, 1e-9) << "d = " << d;
  EXPECT_NEAR(h(1.0, ts, tm), hr, 0.1) << "a wide gap conducts by radiation";
  // Air alone at d0 = 0.1 mm: about 800 W/m² K, the reason the contact value is a deck value.
  GapConductance air;
  air.gas_conductivity = air_conductivity_table();
  EXPECT_NEAR(air(1e-4, 1250.0, 150.0), 800.0, 150.0);
}

// ------------------------------------------------------------------ mold polyline
MoldSurface square_corner(double taper = 0.0, double vc = 0.0) {
  // Mold walls x = 1 (walking up) then y = 1 (walking left), strand towards the origin.
  return MoldSurface({{1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}, Table1D(0.0), Table1D(0.0), taper, vc, {0.0, 0.0},
                     {0.0, 0.0});
}

TEST(MoldSurface, SignedGapAndNormalOnFlatWalls) {
  const MoldSurface s = square_corner();
  MoldPoint p = s.closest(0.9, 0.0);
  EXPECT_NEAR(p.gap, 0.1, 1e-14);
  EXPECT_NEAR(p.normal[0], -1.0, 1e-14);
  p = s.closest(1.05, 0.2);  // penetrating the x = 1 wall
  EXPECT_NEAR(p.gap, -0.05, 1e-14);
  p = s.closest(0.3, 0.7);
  EXPECT_NEAR(p.gap, 0.3, 1e-14);
  EXPECT_NEAR(p.normal[1], -1.0, 1e-14);
  // The orientation comes from the strand-side point, not from the vertex order.
  const MoldSurface r({{-1.0, 1.0}, {1.0, 1.0}, {1.0, -1.0}}, Table1D(0.0), Table1D(0.0), 0.0, 0.0, {0, 0}, {0, 0});
  EXPECT_NEAR(r.closest(0.9, 0.0).gap, 0.1, 1e-14);
}

TEST(MoldSurface, GapFromReferenceAndDisplacementKeepsTheDisplacementsLastBits) {
  // A node on the x = 1 wall pushed into it by 1e-20 m: X + u rounds back to X (the ulp of 1 is 2.2e-16), so a gap
  // from the current position sees nothing, while (X − a)·n + u·n is exactly the penetration. A penalty of
  // 1e11 N/m would turn that lost ulp into forces far above the round-off of u.
  const MoldSurface s = square_corner();
  EXPECT_EQ(s.closest(1.0 + 1e-20, 0.3).gap, 0.0);
  EXPECT_EQ(s.closest(1.0, 0.3, 1e-20, 0.0).gap, -1e-20);
  // Elsewhere both forms agree to round-off.
  for (const auto& [x, y, ux, uy] : {std::array<double, 4>{0.9, 0.0, 1e-4, -2e-5}, {0.3, 0.7, 2e-5, 0.01}})
    EXPECT_NEAR(s.closest(x, y, ux, uy).gap, s.closest(x + ux, y + uy).gap, 1e-15);
}

TEST(MoldSurface, ConvexCornerGapIsTheDistanceToTheVertex) {
  // A polyline bending the other way (strand outside the corner): beyond the vertex the gap is the distance.
  const MoldSurface s({{0.0, -1.0}, {0.0, 0.0}, {-1.0, 0.0}}, Table1D(0.0), Table1D(0.0), 0.0, 0.0, {0, 0},
                      {1.0, 1.0});
  const MoldPoint p = s.closest(0.3, 0.4);
  EXPECT_NEAR(p.gap, 0.5, 1e-14);
  EXPECT_NEAR(p.normal[0], 0.6, 1e-14);
  EXPECT_NEAR(p.normal[1], 0.8, 1e-14);
}

TEST(MoldSurface, TaperShrinksTowardsTheCentreAndTranslationIntegratesTheVelocity) {
  const double taper = 0.01, vc = 0.05;  // 1 %/m at 3 m/min
  MoldSurface s = square_corner(taper, vc);
  for (int k = 0; k < 100; ++k) s.advance(k * 0.1, 0.1);
  EXPECT_NEAR(s.vertices()[1][0], 1.0 - taper * vc * 10.0, 1e-12);
  // Mold velocity at a wall point: −τ V_c (P₀ − c) in the normal direction.
  EXPECT_NEAR(s.closest(0.5, 0.0).velocity[0], -taper * vc * 1.0, 1e-12);
  // A ramp v_x = 2t integrated by velocity: x = t².
  MoldSurface m({{1.0, -1.0}, {1.0, 1.0}}, Table1D({0.0, 10.0}, {0.0, 20.0}), Table1D(0.0), 0.0, 0.0, {0, 0},
                {0, 0});
  for (int k = 0; k < 30; ++k) m.advance(k * 0.1, 0.1);
  EXPECT_NEAR(m.vertices()[0][0], 1.0 + 9.0, 1e-9);
  MoldSurface r = m;
  r.set_time(3.0);
  EXPECT_NEAR(r.vertices()[0][0], 10.0, 1e-9);
}

}  // namespace
}  // namespace meniscus
