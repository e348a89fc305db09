// SPDX-License-Identifier: MIT
// Kozlowski III and Zhu's δ law: coefficients against the specification's spot values, and the backward-Euler
// increments against an independent check (the rate-form residual evaluated with the law's own rate function).
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "meniscus/material/kozlowski.hpp"
#include "meniscus/material/zhu_delta_ferrite.hpp"

using namespace meniscus;

TEST(Kozlowski, SpotValuesFor027C) {
  const double fc = kozlowski_fc(0.27);
  EXPECT_NEAR(fc, 74576.0, 0.5);
  struct Row { double t, f1, f2, f3, a, rate; };
  const Row rows[] = {{1100, 123.458, 0.9008, 6.0173, 6.447e-10, 1.820e-4},
                      {1300, 122.433, 1.1236, 5.7093, 3.956e-8, 1.345e-2},
                      {1400, 121.920, 1.2350, 5.5553, 2.143e-7, 6.089e-2}};
  for (const Row& r : rows) {
    SCOPED_TRACE(r.t);
    const KozlowskiCoefficients c = kozlowski_coefficients(r.t, fc);
    EXPECT_NEAR(c.f1, r.f1, 1e-3);
    EXPECT_NEAR(c.f2, r.f2, 1e-4);
    EXPECT_NEAR(c.f3, r.f3, 1e-4);
    EXPECT_NEAR(kozlowski_a(c) / r.a, 1.0, 1e-3);
    EXPECT_NEAR(kozlowski_rate(c, 10.0, 0.01) / r.rate, 1.0, 1e-3);
  }
}

TEST(Kozlowski, QuasiSteadyStressAndOddness) {
  const KozlowskiCoefficients c = kozlowski_coefficients(1300.0, kozlowski_fc(0.27));
  // spec §1: 8.108 MPa (f_C with 1.2e5) and 8.185 MPa (with 1.2e4) quasi-steady at 5 %, 1300 °C, 1e-4 /s, i.e.
  // the fixed point σ = h(ε − σ/E) + (ε̇/A)^(1/f3) with E(1300 °C) = 11.95 GPa
  for (auto [fc, expected] : {std::pair{kozlowski_fc(0.27), 8.108}, std::pair{46550.0 + 71400.0 * 0.27 + 12000.0 * 0.0729, 8.185}}) {
    const KozlowskiCoefficients k = kozlowski_coefficients(1300.0, fc);
    double sigma = 8.0;
    for (int i = 0; i < 50; ++i) sigma = kozlowski_stress(k, 1e-4, 0.05 - sigma / 11.95e3);
    EXPECT_NEAR(sigma, expected, 2e-3);
  }
  EXPECT_NEAR(kozlowski_stress(kozlowski_coefficients(1400.0, kozlowski_fc(0.27)), 1e-4, 0.05), 6.0, 0.05);
  // the inverse law inverts the law
  EXPECT_NEAR(kozlowski_rate(c, kozlowski_stress(c, 3e-3, 0.02), 0.02), 3e-3, 1e-15);
  EXPECT_EQ(kozlowski_rate(c, -7.0, -0.03), -kozlowski_rate(c, 7.0, 0.03));
  EXPECT_EQ(kozlowski_hardening(c, -0.01), -kozlowski_hardening(c, 0.01));
}

TEST(Zhu, SpotValuesFor027C) {
  const double fdc = zhu_fdc(0.27);
  EXPECT_NEAR(fdc, 14710.9, 0.1);
  EXPECT_NEAR(zhu_coefficients(1100.0, fdc).n, 6.235, 1e-3);
  EXPECT_NEAR(zhu_coefficients(1300.0, fdc).n, 5.189, 1e-3);
  EXPECT_NEAR(zhu_coefficients(1400.0, fdc).n, 4.787, 1e-3);
  EXPECT_NEAR(zhu_coefficients(1500.0, fdc).n, 4.44, 1e-2);
  EXPECT_NEAR(zhu_coefficients(1100.0, fdc).K0, 3.320, 1e-3);
  EXPECT_NEAR(zhu_coefficients(1300.0, fdc).K0, 1.567, 1e-3);
  EXPECT_NEAR(zhu_coefficients(1400.0, fdc).K0, 1.115, 1e-3);
  // δ is about ten times weaker than austenite at 1400 °C, 1e-4 /s, 5 %
  EXPECT_NEAR(zhu_stress(zhu_coefficients(1400.0, fdc), 1e-4, 0.05), 0.56, 0.01);
  const ZhuCoefficients c = zhu_coefficients(1450.0, fdc);
  EXPECT_NEAR(zhu_rate(c, zhu_stress(c, 2e-3, 0.01), 0.01), 2e-3, 1e-15);
  EXPECT_EQ(zhu_rate(c, -0.4, -0.02), -zhu_rate(c, 0.4, 0.02));
}

namespace {

/// Rate form of backward Euler, R(Δ) = Δ − Δt F(σ* − kΔ, ε_n + Δ), normalised by the size of Δ.
template <class Rate>
double rate_form_error(Rate&& rate, double trial, double eps, double k, double dt, double d) {
  const double r = d - dt * rate(trial - k * d, eps + d);
  return std::abs(r) / std::max(std::abs(d), 1e-300);
}

}  // namespace

TEST(CreepIncrements, SolveBackwardEulerOverAWideRangeOfSteps) {
  const double k = 3.0 * 12e3 / 2.6;  // 3μ for E = 12 GPa, MPa
  int worst_kozlowski = 0, worst_zhu = 0;
  for (double t : {950.0, 1100.0, 1300.0, 1400.0}) {
    const KozlowskiCoefficients kc = kozlowski_coefficients(t, kozlowski_fc(0.27));
    const ZhuCoefficients zc = zhu_coefficients(t, zhu_fdc(0.05));
    for (double trial : {0.01, 0.5, 5.0, 20.0, 200.0, -3.0}) {
      for (double eps : {0.0, 1e-5, 0.003, 0.05, -0.02}) {
        for (double dt : {1e-7, 1e-4, 1e-2, 1.0, 100.0}) {
          SCOPED_TRACE(testing::Message() << t << " " << trial << " " << eps << " " << dt);
          const CreepIncrement a = kozlowski_increment(kc, trial, eps, k, dt);
          ASSERT_TRUE(a.converged);
          ASSERT_TRUE(std::isfinite(a.increment));
          worst_kozlowski = std::max(worst_kozlowski, a.iterations);
          auto kr = [&](double s, double e) { return kozlowski_rate(kc, s, e); };
          if (a.increment != 0.0) { EXPECT_LT(rate_form_error(kr, trial, eps, k, dt, a.increment), 1e-9); }
          // odd: the mirrored problem gives the mirrored increment
          EXPECT_EQ(kozlowski_increment(kc, -trial, -eps, k, dt).increment, -a.increment);
          const CreepIncrement b = zhu_increment(zc, trial, eps, k, dt);
          ASSERT_TRUE(b.converged);
          worst_zhu = std::max(worst_zhu, b.iterations);
          auto zr = [&](double s, double e) { return zhu_rate(zc, s, e); };
          if (b.increment != 0.0) { EXPECT_LT(rate_form_error(zr, trial, eps, k, dt, b.increment), 1e-9); }
          // Lush–Zhu bound: the stress stays between 0 and its trial value
          EXPECT_GE((trial - k * b.increment) / trial, -1e-12);
          EXPECT_LE((trial - k * b.increment) / trial, 1.0);
        }
      }
    }
  }
  EXPECT_LE(worst_kozlowski, 40);
  EXPECT_LE(worst_zhu, 40);
  std::printf("worst local iterations: Kozlowski %d, Zhu %d\n", worst_kozlowski, worst_zhu);
}

TEST(CreepIncrements, NoTimeOrNoOverstressIsElastic) {
  const KozlowskiCoefficients kc = kozlowski_coefficients(1300.0, kozlowski_fc(0.27));
  EXPECT_EQ(kozlowski_increment(kc, 5.0, 0.01, 1e4, 0.0).increment, 0.0);
  EXPECT_EQ(kozlowski_increment(kc, kozlowski_hardening(kc, 0.01), 0.01, 1e4, 1.0).increment, 0.0);
  // a back stress larger than the trial stress flows backwards (load reversal)
  EXPECT_LT(kozlowski_increment(kc, 1.0, 0.05, 1e4, 1.0).increment, 0.0);
}

TEST(Kozlowski, CachedStrainPowerDoesNotDriftOverALongHistory) {
  // The back stress' |ε|^f2 from a reference kept in the history (as Steel::State keeps it, f2_r as a float),
  // along a mold-like history of 10⁶ steps: ε from 0.1 % to 2 % with small reversals, T from 1400 to 1000 °C. Every step is compared with the direct formula std::pow; the error must stay at round-off
  // at the end as at the start (an accumulated logarithm would grow like the number of steps).
  const double log_fc = std::log(kozlowski_fc(0.27));
  KozlowskiStrainPower ref;  // value-initialised: no reference, the first step refreshes
  const int steps = 1000000;
  int refreshes = 0;
  double worst_first_half = 0.0, worst = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double s = double(k) / steps;
    const double eps = 0.001 + 0.019 * s + 2e-4 * std::sin(40.0 * s);  // creeping, with small reversals
    const double t = 1400.0 - 400.0 * s;
    const KozlowskiCoefficients c = kozlowski_coefficients_log_fc(t, log_fc);
    double power = 0.0;
    if (kozlowski_strain_power(c, Pow1p(c.f2), eps, double(static_cast<float>(c.f2)), ref, power)) ++refreshes;
    const double error = std::abs(power / std::pow(eps, c.f2) - 1.0);
    worst = std::max(worst, error);
    if (k < steps / 2) worst_first_half = std::max(worst_first_half, error);
  }
  std::printf("cached |ε|^f2 over %d steps: %d refreshes, worst relative error %.3g (first half %.3g)\n", steps,
              refreshes, worst, worst_first_half);
  EXPECT_LT(worst, 4e-15);
  EXPECT_GT(refreshes, 10);           // the reference did move, with T and with ε
  EXPECT_LT(refreshes, steps / 100);  // and the series did the work
}
