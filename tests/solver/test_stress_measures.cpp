// SPDX-License-Identifier: MIT
// The output stress measures (mechanics/stress_measures.hpp) against stresses whose invariants are known: a
// uniaxial stress rotated arbitrarily, pure shear, a hydrostatic state, and random tensors checked against the
// invariants (the principal values must reproduce the trace, the second invariant and the determinant, and the
// von Mises stress computed from them).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "meniscus/mechanics/stress_measures.hpp"

namespace meniscus {
namespace {

/// R σ Rᵀ for a diagonal σ = diag(a, b, c) and the rotation R about the unit axis n by θ, as Voigt.
std::array<double, 6> rotated_diagonal(double a, double b, double c, std::array<double, 3> n, double theta) {
  const double cs = std::cos(theta), sn = std::sin(theta), t = 1 - cs;
  const double R[3][3] = {{cs + n[0] * n[0] * t, n[0] * n[1] * t - n[2] * sn, n[0] * n[2] * t + n[1] * sn},
                          {n[1] * n[0] * t + n[2] * sn, cs + n[1] * n[1] * t, n[1] * n[2] * t - n[0] * sn},
                          {n[2] * n[0] * t - n[1] * sn, n[2] * n[1] * t + n[0] * sn, cs + n[2] * n[2] * t}};
  const double d[3] = {a, b, c};
  double s[3][3] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) s[i][j] += R[i][k] * d[k] * R[j][k];
  return {s[0][0], s[1][1], s[2][2], s[1][2], s[0][2], s[0][1]};
}

TEST(StressMeasures, UniaxialShearAndHydrostatic) {
  const double sigma = 120e6;
  const auto u = rotated_diagonal(sigma, 0, 0, {0.48, 0.6, 0.64}, 0.7);
  EXPECT_NEAR(von_mises_stress(u.data()), sigma, 1e-9 * sigma);
  const auto p = principal_stresses(u.data());
  EXPECT_NEAR(p[0], sigma, 1e-9 * sigma);
  EXPECT_NEAR(p[1], 0.0, 1e-9 * sigma);
  EXPECT_NEAR(p[2], 0.0, 1e-9 * sigma);
  // Pure shear τ in the x-y plane: principal ±τ, von Mises √3 τ.
  const double tau = 30e6, shear[6] = {0, 0, 0, 0, 0, tau};
  EXPECT_NEAR(von_mises_stress(shear), std::sqrt(3.0) * tau, 1e-9 * tau);
  const auto ps = principal_stresses(shear);
  EXPECT_NEAR(ps[0], tau, 1e-9 * tau);
  EXPECT_NEAR(ps[1], 0.0, 1e-9 * tau);
  EXPECT_NEAR(ps[2], -tau, 1e-9 * tau);
  // Hydrostatic: three equal principal values, no von Mises stress.
  const double h[6] = {-5e6, -5e6, -5e6, 0, 0, 0};
  EXPECT_EQ(von_mises_stress(h), 0.0);
  for (double e : principal_stresses(h)) EXPECT_EQ(e, -5e6);
  // A 2D plane-strain state (σxz = σyz = 0) keeps σzz as one of the three.
  const double ps2[6] = {10e6, -20e6, 3e6, 0, 0, 0};
  const auto e2 = principal_stresses(ps2);
  EXPECT_EQ(e2[0], 10e6);
  EXPECT_EQ(e2[1], 3e6);
  EXPECT_EQ(e2[2], -20e6);
}

TEST(StressMeasures, PrincipalValuesReproduceTheInvariantsOfRandomStresses) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-100e6, 100e6);
  for (int k = 0; k < 1000; ++k) {
    double s[6];
    for (double& x : s) x = u(rng);
    const auto e = principal_stresses(s);
    ASSERT_GE(e[0], e[1]);
    ASSERT_GE(e[1], e[2]);
    const double i1 = s[0] + s[1] + s[2];
    const double i2 = s[0] * s[1] + s[1] * s[2] + s[2] * s[0] - s[3] * s[3] - s[4] * s[4] - s[5] * s[5];
    const double i3 = s[0] * (s[1] * s[2] - s[3] * s[3]) - s[5] * (s[5] * s[2] - s[3] * s[4]) +
                      s[4] * (s[5] * s[3] - s[1] * s[4]);
    const double scale = 300e6;
    EXPECT_NEAR(e[0] + e[1] + e[2], i1, 1e-12 * scale);
    EXPECT_NEAR(e[0] * e[1] + e[1] * e[2] + e[2] * e[0], i2, 1e-11 * scale * scale);
    EXPECT_NEAR(e[0] * e[1] * e[2], i3, 1e-10 * scale * scale * scale);
    const double vm = std::sqrt(0.5 * ((e[0] - e[1]) * (e[0] - e[1]) + (e[1] - e[2]) * (e[1] - e[2]) +
                                       (e[2] - e[0]) * (e[2] - e[0])));
    EXPECT_NEAR(von_mises_stress(s), vm, 1e-9 * scale);
  }
}

}  // namespace
}  // namespace meniscus
