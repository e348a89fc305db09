// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>

#include "meniscus/core/table.hpp"

using meniscus::Table1D;

TEST(Table1D, InterpolatesLinearDataExactlyAndClampsOutside) {
  const Table1D t({0.0, 1.0, 3.0}, {1.0, 3.0, 7.0});  // y = 2x + 1, non-uniform
  for (double x : {0.0, 0.25, 1.0, 2.2, 3.0}) EXPECT_DOUBLE_EQ(t(x), 2.0 * x + 1.0);
  EXPECT_DOUBLE_EQ(t(-5.0), 1.0);
  EXPECT_DOUBLE_EQ(t(9.0), 7.0);
  EXPECT_DOUBLE_EQ(t.slope(2.0), 2.0);
}

TEST(Table1D, UniformSamplingMatchesNonUniformLookup) {
  const Table1D u = Table1D::sample([](double x) { return x * x; }, 0.0, 10.0, 101);
  const Table1D n(u.x(), u.y());  // same data, binary-search path forced off? both paths must agree
  for (double x = -1.0; x < 11.0; x += 0.0137) EXPECT_NEAR(u(x), n(x), 1e-12);
  EXPECT_NEAR(u(5.05), 0.5 * (25.0 + 5.1 * 5.1), 1e-12);
}

TEST(Table1D, InverseRoundTripsAnIncreasingTable) {
  const Table1D h({1000.0, 1494.35, 1494.45, 1600.0}, {0.0, 3.27e5, 5.99e5, 6.69e5});
  const Table1D t = h.inverse();
  for (double T : {1000.0, 1200.0, 1494.4, 1500.0}) EXPECT_NEAR(t(h(T)), T, 1e-9);
}

TEST(Table1D, RejectsNonMonotonicX) {
  EXPECT_THROW(Table1D({0.0, 2.0, 1.0}, {0.0, 1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(Table1D({}, {}), std::invalid_argument);
}
