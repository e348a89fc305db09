// SPDX-License-Identifier: MIT
// Property tables from scalars, against the closed-form integrals they must reproduce.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "meniscus/input/material_tables.hpp"

using namespace meniscus;

TEST(MaterialTables, EnthalpyIntegratesPiecewiseLinearSpecificHeatExactlyAtEveryNode) {
  // cp(T) = 500 + 0.25 T on [0, 800], then 700 constant: H(T) = 500 T + T²/8 below 800 °C.
  const Table1D cp({0.0, 800.0}, {500.0, 700.0});
  const double L = 2.5e5, Ts = 1450.0, Tl = 1500.0;
  const Table1D H = enthalpy_from_specific_heat(cp, L, Ts, Tl, -200.0, 2100.0, 8);
  const auto exact = [&](double T) {
    double h;
    if (T <= 0.0) h = 500.0 * T;
    else if (T <= 800.0) h = 500.0 * T + T * T / 8.0;
    else h = 500.0 * 800.0 + 800.0 * 800.0 / 8.0 + 700.0 * (T - 800.0);
    if (T >= Tl) h += L;
    else if (T > Ts) h += L * (T - Ts) / (Tl - Ts);
    return h;
  };
  for (std::size_t i = 0; i < H.x().size(); ++i) EXPECT_NEAR(H.y()[i], exact(H.x()[i]), 1e-7) << H.x()[i];
  // Between nodes the quadratic part is interpolated: error ≤ cp'·w²/8 with w = 100 °C → 312.5 J/kg.
  for (double T = 0.0; T <= 800.0; T += 7.3) EXPECT_NEAR(H(T), exact(T), 0.25 * 100.0 * 100.0 / 8.0 + 1e-9);
  EXPECT_NEAR(H(Tl) - H(Ts), L + 700.0 * (Tl - Ts), 1e-8);
  EXPECT_DOUBLE_EQ(H(0.0), 0.0);
  EXPECT_TRUE(H.is_increasing());
  // Break points are nodes: 0, 800 (cp), the solidus and the liquidus.
  for (double T : {0.0, 800.0, Ts, Tl})
    EXPECT_NE(std::find(H.x().begin(), H.x().end(), T), H.x().end()) << T;
}

TEST(MaterialTables, EnthalpySlopeIsTheEffectiveHeatCapacity) {
  // In the mushy interval dH/dT = cp + L/(T_l − T_s): the relation eq. 19 of the paper inverts.
  const Table1D H = enthalpy_from_specific_heat(Table1D(661.0), 272.0e3, 1494.35, 1494.45, -100.0, 2100.0);
  EXPECT_NEAR(H.slope(1494.4), 661.0 + 272.0e3 / 0.1, 1e-3);
  EXPECT_NEAR(H.slope(1200.0), 661.0, 1e-9);
  EXPECT_NEAR(H.slope(1600.0), 661.0, 1e-9);
}

TEST(MaterialTables, LiquidFractionAndFrozenThermalStrain) {
  const Table1D fl = linear_liquid_fraction(1400.0, 1500.0);
  EXPECT_DOUBLE_EQ(fl(1300.0), 0.0);
  EXPECT_DOUBLE_EQ(fl(1425.0), 0.25);
  EXPECT_DOUBLE_EQ(fl(1600.0), 1.0);

  const Table1D eps = thermal_strain_from_expansion(2.0e-5, 1494.4, 1494.35, -100.0);
  EXPECT_NEAR(eps(20.0), 2.0e-5 * (20.0 - 1494.4), 1e-16);
  EXPECT_NEAR(eps(1494.4), 2.0e-5 * (1494.35 - 1494.4), 1e-16);  // frozen at the solidus value
  EXPECT_EQ(eps(1494.4), eps(1800.0));
}
