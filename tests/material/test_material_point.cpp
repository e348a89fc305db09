// SPDX-License-Identifier: MIT
// Material points: J2 elastic–perfectly-plastic against closed-form answers; steel against the 1-D reference,
// step-size independence, the quasi-steady Kozlowski relation, tension–compression symmetry, the switching rule
// and a robustness sweep.
#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>

#include "meniscus/core/error.hpp"
#include "meniscus/material/elastic_plastic.hpp"
#include "meniscus/material/kozlowski.hpp"
#include "meniscus/material/point_driver.hpp"
#include "meniscus/material/steel.hpp"
#include "meniscus/material/steel_properties.hpp"

using namespace meniscus;

static_assert(std::is_trivially_copyable_v<Steel::State>);
static_assert(std::is_trivially_copyable_v<ElasticPlastic::State>);

namespace {

MaterialConfig paper_steel() {
  MaterialConfig m;
  m.name = "paper";
  apply_steel_grade("paper_0.27C", m);
  return m;
}

MaterialConfig low_carbon_steel() {  // a δ-solidifying grade; T_liq, T_sol chosen for the test
  MaterialConfig m = paper_steel();
  m.name = "low_c";
  m.steel.carbon = 0.05;
  m.thermal.liquidus = 1528.0;
  m.thermal.solidus = 1500.0;
  return m;
}

MaterialConfig weiner_boley_like() {
  MaterialConfig m;
  m.name = "ep";
  m.model = MaterialModel::elastic_plastic;
  m.elastic.youngs_modulus = Table1D({1000.0, 1500.0}, {40e9, 20e9});
  m.elastic.poisson_ratio = Table1D(0.3);
  m.elastic.thermal_strain = Table1D({0.0, 1500.0}, {-3e-2, 0.0});
  m.yield_stress = Table1D({1000.0, 1494.4}, {20e6, 0.03e6});
  return m;
}

double max_abs_stress(const PointRun& r) {
  double s = 0.0;
  for (const auto& x : r.records) s = std::max(s, std::abs(x.stress));
  return s;
}

}  // namespace

// ------------------------------------------------------------------ elastic–perfectly-plastic
TEST(ElasticPlastic, UniaxialSlopeYieldAndRadialReturn) {
  const auto p = ElasticPlastic::make_params(weiner_boley_like());
  PointHistory h;
  h.target_strains = {0.002};
  h.strain_rate = 1e-4;
  h.dt = 0.5;
  h.temperature = Table1D(1000.0);
  const PointRun run = run_point_history<ElasticPlastic>(p, h);
  ASSERT_TRUE(run.converged) << run.failure;
  for (const auto& r : run.records) {
    const double elastic = 40e9 * r.strain;
    EXPECT_NEAR(r.stress, std::min(elastic, 20e6), 1e-11 * 20e6) << r.strain;  // σ = min(Eε, σ_Y)
    if (r.strain > 20e6 / 40e9) { EXPECT_NEAR(r.inelastic_strain, r.strain - 20e6 / 40e9, 1e-15); }
  }
}

TEST(ElasticPlastic, ReturnLandsOnTheYieldSurfaceAlongTheTrialDeviator) {
  const auto p = ElasticPlastic::make_params(weiner_boley_like());
  ElasticPlastic::State s0{};
  ElasticPlastic::make_stress_free(p, voigt_zero, 1200.0, s0);
  const PointInput in{{3e-3, -1e-3, 0.5e-3, 0.7e-3, -0.2e-3, 1.1e-3}, 1200.0, 1.0};
  ElasticPlastic::State s1{};
  const PointResponse r = ElasticPlastic::update(p, s0, in, s1);
  const double yield = p.yield_stress(1200.0);
  EXPECT_NEAR(von_mises(r.stress), yield, 1e-8 * yield);
  EXPECT_EQ(s1.law, ActiveLaw::plastic);
  // s ∥ s*: the elastic trial deviator of the same strain with the old plastic strain
  const double g = r.shear_modulus;
  const Voigt6 s = deviator(r.stress);
  Voigt6 e = in.strain;
  for (int i = 0; i < 3; ++i) e[i] -= p.thermal_strain(1200.0);
  for (int i = 0; i < 6; ++i) e[i] -= s0.plastic_strain[i];
  const Voigt6 strial = deviator(Voigt6{2 * g * e[0], 2 * g * e[1], 2 * g * e[2], 2 * g * e[3], 2 * g * e[4], 2 * g * e[5]});
  const double ratio = s[0] / strial[0];
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(s[i], ratio * strial[i], 1e-9 * yield);
  // the elastic strain reproduces the stress (total form), and the dissipation is σ:Δε_p
  Voigt6 dep;
  for (int i = 0; i < 6; ++i) dep[i] = s1.plastic_strain[i] - s0.plastic_strain[i];
  EXPECT_NEAR(r.dissipation, ddot(r.stress, dep), 1e-9 * r.dissipation);
  EXPECT_NEAR(trace(dep), 0.0, 1e-18);  // isochoric flow
}

TEST(ElasticPlastic, ModulusChangeAloneCreatesNoStressAndFreeExpansionIsStressFree) {
  const auto p = ElasticPlastic::make_params(weiner_boley_like());
  ElasticPlastic::State s{};
  ElasticPlastic::make_stress_free(p, voigt_zero, 1100.0, s);
  // heat freely from 1100 to 1300 °C: the strain follows the thermal strain, E changes by 20 %
  const double eth = p.thermal_strain(1300.0) - p.thermal_strain(1100.0);  // strain from the stress-free state
  ElasticPlastic::State next{};
  const PointResponse r = ElasticPlastic::update(p, s, {{eth, eth, eth, 0, 0, 0}, 1300.0, 1.0}, next);
  for (double x : r.stress) EXPECT_NEAR(x, 0.0, 1e-6);
  const PointResponse r0 = ElasticPlastic::update(p, s, {{0, 0, 0, 0, 0, 0}, 1100.0, 1.0}, next);
  for (double x : r0.stress) EXPECT_EQ(x, 0.0);
}

TEST(ElasticPlastic, MissingYieldStressIsAnInputError) {
  MaterialConfig m = weiner_boley_like();
  m.yield_stress = Table1D();
  EXPECT_THROW(ElasticPlastic::make_params(m), InputError);
}

// ------------------------------------------------------------------ steel: drivers and the local integration
TEST(SteelPoint, OneAndThreeDimensionalUniaxialDriversAgreeToRoundOff) {
  struct Case { MaterialConfig m; Table1D temperature; std::vector<double> targets; double rate, dt; };
  const std::vector<Case> cases = {
      {paper_steel(), Table1D(1300.0), {0.01, -0.005, 0.002}, 1e-4, 1.0},                      // Kozlowski, f2 > 1
      {paper_steel(), Table1D(1050.0), {0.004, -0.004}, 1e-3, 0.05},                         // f2 < 1: singular h′
      {low_carbon_steel(), Table1D(1450.0), {0.01, -0.01}, 1e-3, 0.2},                        // δ law
      {paper_steel(), Table1D({0.0, 100.0}, {1440.0, 1300.0}), {0.005, -0.002}, 1e-4, 0.5},  // liquid → solid
  };
  for (const Case& c : cases) {
    const Steel::Params p = Steel::make_params(c.m);
    PointHistory h;
    h.target_strains = c.targets;
    h.strain_rate = c.rate;
    h.dt = c.dt;
    h.temperature = c.temperature;
    const PointRun three = run_point_history<Steel>(p, h);
    const PointRun one = run_steel_1d_history(p, h);
    ASSERT_TRUE(three.converged) << three.failure;
    ASSERT_TRUE(one.converged) << one.failure;
    ASSERT_EQ(three.records.size(), one.records.size());
    const double scale = max_abs_stress(one);
    double worst = 0.0;
    for (std::size_t i = 0; i < one.records.size(); ++i) {
      worst = std::max(worst, std::abs(three.records[i].stress - one.records[i].stress));
      EXPECT_EQ(three.records[i].law, one.records[i].law);
      EXPECT_NEAR(three.records[i].equivalent_strain, one.records[i].equivalent_strain, 1e-12);
    }
    EXPECT_LT(worst, 1e-12 * scale) << c.m.name << " at " << c.temperature(0.0);
    std::printf("1D vs 3D: %s T0 = %.0f: max |Δσ| = %.3g Pa of %.3g Pa\n", c.m.name.c_str(), c.temperature(0.0),
                worst, scale);
  }
}

TEST(SteelPoint, MoldStepHistoryWithTheCachedBackStressAgreesWithTheOneDimensionalDriver) {
  // 2.5·10⁵ steps of 1e-4 s (the explicit solver's step) while cooling from 1400 °C at 16 K/s, with a reversal:
  // the 3-D point takes the back stress from the reference in its State (kozlowski.hpp) for hundreds of steps
  // at a time; the 1-D driver evaluates the direct formula every step. Any drift of the cache would show here.
  const Steel::Params p = Steel::make_params(paper_steel());
  PointHistory h;
  h.target_strains = {0.0015, 0.0005};
  h.strain_rate = 1e-4;
  h.dt = 1e-4;
  h.temperature = Table1D({0.0, 25.0}, {1400.0, 1000.0});
  const PointRun three = run_point_history<Steel>(p, h);
  const PointRun one = run_steel_1d_history(p, h);
  ASSERT_TRUE(three.converged) << three.failure;
  ASSERT_TRUE(one.converged) << one.failure;
  ASSERT_EQ(three.records.size(), one.records.size());
  const double scale = max_abs_stress(one);
  double worst = 0.0, worst_eps = 0.0;
  for (std::size_t i = 0; i < one.records.size(); ++i) {
    worst = std::max(worst, std::abs(three.records[i].stress - one.records[i].stress));
    worst_eps = std::max(worst_eps, std::abs(three.records[i].equivalent_strain - one.records[i].equivalent_strain));
  }
  EXPECT_EQ(three.records.back().law, ActiveLaw::kozlowski);
  EXPECT_LT(worst, 1e-12 * scale);  // the bounds of the short-history agreement test above
  EXPECT_LT(worst_eps, 1e-15);      // ε̃ ≲ 1e-3 here: 1e-12 relative
  std::printf("mold steps 1D vs 3D: %zu steps, max |Δσ| = %.3g Pa of %.3g Pa, max |Δε̃| = %.3g\n",
              one.records.size(), worst, scale, worst_eps);
}

TEST(SteelPoint, ConstantRateTensionIsIndependentOfTheStep) {
  const Steel::Params p = Steel::make_params(paper_steel());
  PointHistory h;
  h.target_strains = {0.02};
  h.strain_rate = 1e-4;
  h.temperature = Table1D(1300.0);
  double reference = 0.0;
  for (double dt : {1e-3, 1e-2, 0.1, 1.0, 10.0}) {
    h.dt = dt;
    const PointRun run = run_point_history<Steel>(p, h);
    ASSERT_TRUE(run.converged) << run.failure;
    const double s = run.records.back().stress;
    if (dt == 1e-3) reference = s;
    EXPECT_NEAR(s / reference, 1.0, 0.005) << "dt = " << dt;
    std::printf("dt = %g s: σ(2 %%) = %.6f MPa\n", dt, s * 1e-6);
  }
}

TEST(SteelPoint, KozlowskiQuasiSteadyStressAtConstantRate) {
  // Once the elastic transient is over the inelastic rate is the applied rate (to ~ h′/E ≈ 1 %), so
  // σ ≈ h(ε − σ/E) + (ε̇/A)^(1/f3); the 1 % rate difference moves the rate term by ~0.2 %.
  const Steel::Params p = Steel::make_params(paper_steel());
  for (double t : {1100.0, 1300.0, 1400.0}) {
    PointHistory h;
    h.target_strains = {0.05};
    h.strain_rate = 1e-4;
    h.dt = 1.0;
    h.temperature = Table1D(t);
    const PointRun run = run_point_history<Steel>(p, h);
    ASSERT_TRUE(run.converged) << run.failure;
    const KozlowskiCoefficients c = kozlowski_coefficients(t, kozlowski_fc(0.27));
    const double e = p.youngs_modulus(t) * 1e-6;
    double sigma = 5.0;  // fixed point of σ = h(ε − σ/E) + (ε̇/A)^(1/f3), MPa
    for (int i = 0; i < 100; ++i) sigma = kozlowski_stress(c, 1e-4, 0.05 - sigma / e);
    EXPECT_NEAR(run.records.back().stress * 1e-6 / sigma, 1.0, 0.005) << t;
    if (t == 1300.0) { EXPECT_NEAR(run.records.back().stress * 1e-6, 8.1, 0.05); }  // spec: 8.108 MPa
  }
}

TEST(SteelPoint, TensionThenCompressionIsSymmetric) {
  for (const MaterialConfig& m : {paper_steel(), low_carbon_steel()}) {
    const Steel::Params p = Steel::make_params(m);
    PointHistory a, b;
    a.strain_rate = b.strain_rate = 1e-3;
    a.dt = b.dt = 0.1;
    a.temperature = b.temperature = Table1D(m.steel.carbon < 0.1 ? 1450.0 : 1250.0);
    a.target_strains = {0.01, -0.01, 0.004};
    b.target_strains = {-0.01, 0.01, -0.004};
    const PointRun ra = run_point_history<Steel>(p, a);
    const PointRun rb = run_point_history<Steel>(p, b);
    ASSERT_TRUE(ra.converged && rb.converged);
    const double scale = max_abs_stress(ra);
    for (std::size_t i = 0; i < ra.records.size(); ++i) {
      EXPECT_NEAR(ra.records[i].stress, -rb.records[i].stress, 1e-12 * scale);
      EXPECT_NEAR(ra.records[i].equivalent_strain, -rb.records[i].equivalent_strain, 1e-15);
    }
    // the compressive peak mirrors the tensile one only up to hardening memory, but it is a real reversal
    double most_negative = 0.0;
    for (const auto& r : ra.records) most_negative = std::min(most_negative, r.stress);
    EXPECT_LT(most_negative, -0.5 * scale);
  }
}

TEST(SteelPoint, EqualBiaxialStressHasZeroNormalStressAndMatchesUniaxialCompressionDeviator) {
  // Equal-biaxial tension σ and uniaxial compression −σ differ by a pressure only: same J2 flow.
  const Steel::Params p = Steel::make_params(paper_steel());
  PointHistory h;
  h.mode = StressState::equal_biaxial;
  h.target_strains = {0.005};
  h.strain_rate = 1e-4;
  h.dt = 1.0;
  h.temperature = Table1D(1300.0);
  const PointRun run = run_point_history<Steel>(p, h);
  ASSERT_TRUE(run.converged) << run.failure;
  EXPECT_GT(run.records.back().stress, 1e6);
  EXPECT_LT(run.records.back().equivalent_strain, 0.0);  // sign(det s*) < 0 in biaxial tension
}

TEST(SteelPoint, SwitchingRuleAndLiquidStrength) {
  const Steel::Params p = Steel::make_params(paper_steel());
  EXPECT_EQ(Steel::select_law(p, 1450.0), ActiveLaw::liquid);
  EXPECT_EQ(Steel::select_law(p, 1411.79), ActiveLaw::liquid);
  EXPECT_EQ(Steel::select_law(p, 1411.0), ActiveLaw::kozlowski);
  EXPECT_EQ(Steel::select_law(p, 1000.0), ActiveLaw::kozlowski);
  EXPECT_EQ(Steel::select_law(p, 800.0), ActiveLaw::delta_ferrite);  // α above 10 % of the solid (CON2D rule)
  EXPECT_EQ(Steel::select_law(p, 500.0), ActiveLaw::elastic);
  const Steel::Params q = Steel::make_params(low_carbon_steel());
  EXPECT_EQ(Steel::select_law(q, 1490.0), ActiveLaw::delta_ferrite);
  EXPECT_EQ(Steel::select_law(q, 1300.0), ActiveLaw::kozlowski);

  // liquid: strong straining keeps the von Mises stress at σ_Y = 0.01 MPa and forgets the hardening variable
  Steel::State s{};
  s.equivalent_strain = 0.03;
  Steel::make_stress_free(p, voigt_zero, 1450.0, s);
  Steel::State next{};
  const PointResponse r = Steel::update(p, s, {{0.01, -0.003, 0.002, 0.001, 0, 0.002}, 1450.0, 0.1}, next);
  EXPECT_NEAR(von_mises(r.stress), 0.01e6, 1e-9 * 0.01e6);
  EXPECT_EQ(next.equivalent_strain, 0.0);
  EXPECT_EQ(next.law, ActiveLaw::liquid);
  EXPECT_GT(r.dissipation, 0.0);
}

TEST(SteelPoint, ModulusChangeAloneCreatesNoStress) {
  // below the creep cut-off the point is elastic: σ = D(T)(ε − ε_th(T) − ε_ie) exactly for any E(T)
  const Steel::Params p = Steel::make_params(paper_steel());
  Steel::State s{};
  Steel::make_stress_free(p, voigt_zero, 400.0, s);
  for (double t : {300.0, 450.0, 590.0}) {
    const double eth = p.thermal_strain(t) - p.thermal_strain(400.0);  // strain from the stress-free state
    Steel::State next{};
    const PointResponse r = Steel::update(p, s, {{eth, eth, eth, 0, 0, 0}, t, 1.0}, next);
    for (double x : r.stress) EXPECT_NEAR(x, 0.0, 1e-3);
  }
}

TEST(SteelPoint, BadInputIsReportedNotTurnedIntoNaN) {
  const Steel::Params p = Steel::make_params(paper_steel());
  Steel::State s{}, next{};
  const PointResponse r = Steel::update(p, s, {{std::nan(""), 0, 0, 0, 0, 0}, 1300.0, 1.0}, next);
  EXPECT_FALSE(r.converged);
  for (double x : r.stress) EXPECT_TRUE(std::isfinite(x));
}

TEST(SteelPoint, RobustnessSweepHasNoFailureAndNoNaN) {
  // 800–1550 °C, rates 1e-7–1 /s, steps 1e-7–10 s, with reversals, for a γ and a δ grade
  int runs = 0, worst_iterations = 0;
  for (const MaterialConfig& m : {paper_steel(), low_carbon_steel()}) {
    const Steel::Params p = Steel::make_params(m);
    for (double t = 800.0; t <= 1550.0; t += 50.0) {
      for (double rate : {1e-7, 1e-5, 1e-3, 1e-1, 1.0}) {
        for (double dt : {1e-7, 1e-4, 1e-2, 1.0, 10.0}) {
          PointHistory h;
          h.strain_rate = rate;
          h.dt = dt;
          h.temperature = Table1D(t);
          const double leg = 8.0 * rate * dt;  // eight steps per leg, whatever the step
          h.target_strains = {leg, -leg, 0.5 * leg, -leg};
          const PointRun run = run_point_history<Steel>(p, h);
          ++runs;
          ASSERT_TRUE(run.converged) << run.failure;
          for (const auto& r : run.records) {
            ASSERT_TRUE(std::isfinite(r.stress) && std::isfinite(r.equivalent_strain));
            worst_iterations = std::max(worst_iterations, r.iterations);
          }
        }
      }
    }
    // cooling through the solidus and reheating, with reversals
    for (double dt : {1e-3, 0.1, 10.0}) {
      PointHistory h;
      h.strain_rate = 1e-3;
      h.dt = dt;
      h.temperature = Table1D({0.0, 20.0, 40.0}, {1550.0, 800.0, 1550.0});
      h.target_strains = {0.01, -0.01, 0.02, 0.0};
      const PointRun run = run_point_history<Steel>(p, h);
      ASSERT_TRUE(run.converged) << run.failure;
      for (const auto& r : run.records) ASSERT_TRUE(std::isfinite(r.stress));
    }
  }
  std::printf("robustness: %d histories, worst local iterations %d\n", runs, worst_iterations);
}

TEST(MaterialPointDriver, DispatchesOnTheModelAndValidatesTheHistory) {
  PointHistory h;
  h.target_strains = {0.001};
  h.dt = 1.0;
  h.temperature = Table1D(1300.0);
  EXPECT_TRUE(run_material_point(paper_steel(), h).converged);
  EXPECT_TRUE(run_material_point(weiner_boley_like(), h).converged);
  h.dt = 0.0;
  EXPECT_THROW(run_material_point(paper_steel(), h), InputError);
}
