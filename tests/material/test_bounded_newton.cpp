// SPDX-License-Identifier: MIT
// The bounded Newton solver against equations with known roots, including infinite and zero slopes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "meniscus/material/bounded_newton.hpp"

using namespace meniscus;

TEST(BoundedNewton, CubeRootOfTwoToRoundOff) {
  // f(x) = 2 − x³ is decreasing on [0, 2], root 2^(1/3)
  auto f = [](double x) { return ValueSlope{2.0 - x * x * x, -3.0 * x * x}; };
  BoundedNewtonOptions o;
  o.value_tolerance = 1e-15;
  const ScalarRoot r = bounded_newton(f, 0.0, 2.0, 1.0, true, o);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x, std::cbrt(2.0), 4e-16);
  EXPECT_LE(r.iterations, 8);  // quadratic convergence from a fair guess
}

TEST(BoundedNewton, InfiniteSlopeAtTheStartFallsBackToBisection) {
  // f(x) = 0.5 − x^(1/6): f′ → −∞ at 0, the shape of the creep rate term; root 1/64
  auto f = [](double x) { return ValueSlope{0.5 - std::pow(x, 1.0 / 6.0), -std::pow(x, 1.0 / 6.0) / (6.0 * x)}; };
  BoundedNewtonOptions o;
  o.value_tolerance = 1e-14;
  const ScalarRoot r = bounded_newton(f, 0.0, 1.0, 0.0 /*outside the open bracket*/, true, o);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x, 1.0 / 64.0, 1e-15);
}

TEST(BoundedNewton, NanSlopeAndIncreasingFunction) {
  // increasing f(x) = x − 0.3 with a useless (NaN) derivative: pure bisection must still find it
  auto f = [](double x) { return ValueSlope{x - 0.3, std::numeric_limits<double>::quiet_NaN()}; };
  BoundedNewtonOptions o;
  const ScalarRoot r = bounded_newton(f, 0.0, 1.0, 0.9, false, o);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x, 0.3, 1e-15);
  EXPECT_LE(r.iterations, 55);
}

TEST(BoundedNewton, ZeroSlopePlateauDoesNotEscapeTheBracket) {
  // f(x) = cos(x) on [0, 3]: at x = π the slope is 0; a guess near it must not jump outside [0, 3]
  auto f = [](double x) { return ValueSlope{std::cos(x), -std::sin(x)}; };
  BoundedNewtonOptions o;
  o.value_tolerance = 1e-15;
  const ScalarRoot r = bounded_newton(f, 0.0, 3.0, 2.999, true, o);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x, std::acos(0.0), 1e-15);
}

TEST(BoundedNewton, IterationCapIsReportedWithAnEstimateInsideTheBracket) {
  auto f = [](double x) { return ValueSlope{x - 0.3, std::numeric_limits<double>::quiet_NaN()}; };
  BoundedNewtonOptions o;
  o.max_iterations = 3;
  const ScalarRoot r = bounded_newton(f, 0.0, 1.0, 0.5, false, o);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 3);
  EXPECT_GT(r.x, 0.0);
  EXPECT_LT(r.x, 1.0);
  EXPECT_NEAR(r.x, 0.3, 0.125);  // three bisections
}
