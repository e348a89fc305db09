// SPDX-License-Identifier: MIT
// Steel by composition: the Won & Thomas (2001) liquidus and microsegregation solidus against their own limits
// (the lever rule and Scheil's equation, which the back-diffusion model spans), the trends the paper reports, the
// paper's 0.27 %C values, and the named grades: each gives a solidus below its liquidus, and the δ-ferrite law
// acts at the solidus exactly for the grades whose solidification ends with δ in the solid (δ-solidifying and
// peritectic grades), as the Fe–C diagram has it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "meniscus/material/steel.hpp"
#include "meniscus/material/steel_properties.hpp"
#include "meniscus/material/steel_solidification.hpp"

using namespace meniscus;

namespace {

const SteelComposition paper_steel{0.27, 1.52, 0.34, 0.015, 0.012};

// Table I of the paper: m (°C/wt%) and the partition coefficients, in the order C, Si, Mn, P, S.
constexpr double m[] = {78.0, 7.6, 4.9, 34.4, 38.0};
constexpr double k_delta[] = {0.19, 0.77, 0.76, 0.23, 0.05};
constexpr double k_gamma[] = {0.34, 0.52, 0.78, 0.13, 0.035};

double amount(const SteelComposition& c, int i) {
  const double x[] = {c.carbon, c.silicon, c.manganese, c.phosphorus, c.sulfur};
  return x[i];
}

}  // namespace

TEST(WonThomas, LiquidusIsTheLinearRelation) {
  EXPECT_DOUBLE_EQ(won_thomas_liquidus({0, 0, 0, 0, 0}), 1536.0);
  EXPECT_NEAR(won_thomas_liquidus({0.1, 0, 0, 0, 0}), 1528.2, 1e-12);
  // 1536 − (78·0.27 + 4.9·1.52 + 7.6·0.34 + 34.4·0.015 + 38·0.012) = 1503.936
  EXPECT_NEAR(won_thomas_liquidus(paper_steel), 1503.936, 1e-9);
  // The paper's steel: the relation is 3.2 °C above the published 1500.7 °C (composition guessed for it).
  EXPECT_NEAR(won_thomas_liquidus(paper_steel) - 1500.7, 3.2, 0.05);
}

TEST(WonThomas, LeverRuleAndScheilLimitsOfTheEnrichment) {
  // β = 1 is the lever rule: at f_s = 1 the last liquid holds C_0/k. 0.27 %C solidifies as austenite at the end.
  double lever = 1536.0;
  for (int i = 0; i < 5; ++i) lever -= m[i] * amount(paper_steel, i) / k_gamma[i];
  EXPECT_NEAR(won_thomas_interface_temperature(paper_steel, 1.0, 1.0, 1e-4, 1400.0, 1.0), lever, 1e-9);
  // β → 0 is Scheil: C_L = C_0 (1 − f_s)^(k − 1); a 0.01 %C steel is δ-ferrite at half solid.
  const SteelComposition low{0.01, 0.2, 0.02, 0.01, 0.005};
  double scheil = 1536.0;
  for (int i = 0; i < 5; ++i) scheil -= m[i] * amount(low, i) * std::pow(0.5, k_delta[i] - 1.0);
  EXPECT_NEAR(won_thomas_interface_temperature(low, 0.5, 1.0, 1e-4, 1500.0, 1e-12), scheil, 1e-6);
  // With back-diffusion the solidus lies between the two limits at f_s = 1 (Scheil diverges there: use 0.99).
  double scheil99 = 1536.0, lever_low = 1536.0;
  for (int i = 0; i < 5; ++i) {
    scheil99 -= m[i] * amount(low, i) * std::pow(0.01, k_delta[i] - 1.0);
    lever_low -= m[i] * amount(low, i) / k_delta[i];
  }
  const double ts = won_thomas_solidus(low, 10.0);
  EXPECT_LT(ts, lever_low);
  EXPECT_GT(ts, scheil99);
}

TEST(WonThomas, SolidusIsAFixedPointAndFollowsThePapersTrends) {
  // A pure metal freezes at one temperature.
  EXPECT_DOUBLE_EQ(won_thomas_solidus({0, 0, 0, 0, 0}, 10.0), 1536.0);
  // T_sol = T(f_s = 1) with t_f = (T_liq − T_sol)/C_R and the diffusivities at T_sol.
  const double rate = 10.0, ts = won_thomas_solidus(paper_steel, rate);
  const double tf = (won_thomas_liquidus(paper_steel) - ts) / rate;
  EXPECT_NEAR(won_thomas_interface_temperature(paper_steel, 1.0, tf, won_thomas_arm_spacing(0.27, rate), ts), ts, 1e-6);
  // "The solidus temperature ... does not change much during solidification of a real casting": it falls with
  // the cooling rate, by a few °C per decade.
  const double slow = won_thomas_solidus(paper_steel, 0.1), fast = won_thomas_solidus(paper_steel, 100.0);
  EXPECT_GT(slow, ts);
  EXPECT_GT(ts, fast);
  EXPECT_LT(slow - fast, 20.0);
  // More carbon, lower solidus and a wider mushy zone.
  double last_ts = 1e9, last_range = 0.0;
  for (double c : {0.02, 0.1, 0.2, 0.4, 0.8}) {
    const SteelComposition s{c, 0.5, 0.2, 0.01, 0.01};
    const double sol = won_thomas_solidus(s, rate), liq = won_thomas_liquidus(s);
    EXPECT_LT(sol, last_ts) << c;
    EXPECT_GT(liq - sol, last_range) << c;
    last_ts = sol, last_range = liq - sol;
  }
  // The paper's steel: the relation gives 1424.5 °C at 10 °C/s, 12.7 °C above the published 1411.79 °C (which
  // came from a full microsegregation run of a composition that is not published); the paper_0.27C grade keeps
  // the published values.
  EXPECT_NEAR(ts - 1411.79, 12.7, 0.1);
}

TEST(SteelGrades, EachGradeHasItsCompositionAndTheDeltaLawWhereTheDiagramPutsDelta) {
  struct Expect {
    const char* name;
    double carbon;
    bool delta_at_solidus;  // δ in the solid at the end of solidification (C below ≈ 0.17 %, the peritectic γ)
  };
  const Expect grades[] = {{"ultra_low_carbon", 0.003, true}, {"low_carbon", 0.05, true}, {"peritectic", 0.12, true},
                           {"paper_0.27C", 0.27, false},      {"medium_carbon", 0.40, false}, {"high_carbon", 0.80, false}};
  for (const Expect& e : grades) {
    SCOPED_TRACE(e.name);
    MaterialConfig mc;
    mc.name = e.name;
    ASSERT_TRUE(apply_steel_grade(e.name, mc));
    EXPECT_EQ(mc.model, MaterialModel::steel);
    EXPECT_DOUBLE_EQ(mc.steel.carbon, e.carbon);
    const SteelComposition c{mc.steel.carbon, mc.steel.manganese, mc.steel.silicon, mc.steel.phosphorus, mc.steel.sulfur};
    if (std::string(e.name) == "paper_0.27C") {
      EXPECT_DOUBLE_EQ(mc.thermal.solidus, 1411.79);  // the published values, not the relation's
      EXPECT_DOUBLE_EQ(mc.thermal.liquidus, 1500.7);
    } else {
      EXPECT_EQ(mc.thermal.solidus, 0.0);  // left to the composition
      mc.thermal.liquidus = won_thomas_liquidus(c);
      mc.thermal.solidus = won_thomas_solidus(c, mc.steel.cooling_rate);
    }
    ASSERT_LT(mc.thermal.solidus, mc.thermal.liquidus);
    const Steel::Params p = Steel::make_params(mc);
    // Just below the solidus (the shell the mold sees) and in the middle of the austenite range.
    const ActiveLaw at_solidus = Steel::select_law(p, mc.thermal.solidus - 1.0);
    EXPECT_EQ(at_solidus == ActiveLaw::delta_ferrite, e.delta_at_solidus)
        << "law " << static_cast<int>(at_solidus) << ", ferrite share " << p.ferrite_fraction(mc.thermal.solidus - 1.0);
    EXPECT_EQ(Steel::select_law(p, mc.thermal.solidus + 1.0), ActiveLaw::liquid);
    // Every grade is austenite (Kozlowski III) at 1100 °C, below the δ and above the α range.
    EXPECT_EQ(Steel::select_law(p, 1100.0), ActiveLaw::kozlowski);
  }
  MaterialConfig unknown;
  EXPECT_FALSE(apply_steel_grade("stainless_304", unknown));
  EXPECT_NE(steel_grade_names().find("peritectic"), std::string::npos);
}
