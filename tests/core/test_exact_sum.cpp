// SPDX-License-Identifier: MIT
// ExactSum: the total of a set of doubles does not depend on their order or grouping (bit for bit), is
// exact where the exact total is a double, and keeps the terms that a double sum loses.
// And the corner gather (corner_sum.hpp): per node in key order, the same sequence as a scatter in cell order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "meniscus/core/corner_sum.hpp"
#include "meniscus/core/exact_sum.hpp"

namespace meniscus {
namespace {

double exact_total(const std::vector<double>& v) {
  ExactSum s;
  for (double x : v) s.add(x);
  return s.value();
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

TEST(ExactSum, OrderAndGroupingDoNotChangeTheBits) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> expo(-60, 60);
  std::vector<double> v(20000);
  for (double& x : v) x = std::ldexp(mant(rng), expo(rng));
  const double reference = exact_total(v);
  double naive_spread = 0.0;
  for (int trial = 0; trial < 5; ++trial) {
    std::shuffle(v.begin(), v.end(), rng);
    EXPECT_TRUE(same_bits(exact_total(v), reference)) << "shuffle " << trial;
    // Grouped as a partition over "ranks": partial accumulators merged, in any order.
    std::vector<ExactSum> parts(7);
    for (std::size_t i = 0; i < v.size(); ++i) parts[(i * 2654435761u) % parts.size()].add(v[i]);
    ExactSum merged;
    for (int k = 6; k >= 0; --k) {
      parts[k].normalize();
      merged += parts[k];
    }
    EXPECT_TRUE(same_bits(merged.value(), reference));
    double naive = 0.0;
    for (double x : v) naive += x;
    naive_spread = std::max(naive_spread, std::abs(naive - reference));
  }
  EXPECT_GT(naive_spread, 0.0) << "the plain double sum does depend on the order here (else the test shows nothing)";
}

TEST(ExactSum, ExactWhereTheTotalIsADouble) {
  EXPECT_EQ(exact_total({1e16, 1.0, -1e16}), 1.0);  // a double sum gives 0
  EXPECT_EQ(exact_total({0.1, 0.2, -0.1, -0.2}), 0.0);
  EXPECT_EQ(exact_total({-3.0, 1.0}), -2.0);
  EXPECT_EQ(exact_total({std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::denorm_min()}),
            2 * std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(exact_total({1e300, 1e300, -1e300}), 1e300);
  EXPECT_EQ(exact_total({}), 0.0);
  // 10⁶ terms of 2^-20 and one large term: exactly 2^40 + 1.
  std::vector<double> v(1 << 20, std::ldexp(1.0, -20));
  v.push_back(std::ldexp(1.0, 40));
  EXPECT_EQ(exact_total(v), std::ldexp(1.0, 40) + 1.0);
  EXPECT_TRUE(std::isnan(exact_total({1.0, std::numeric_limits<double>::quiet_NaN()})));
  EXPECT_TRUE(std::isnan(exact_total({1.0, std::numeric_limits<double>::infinity()})));
}

TEST(ExactSum, WithinAnUlpOfTheExactTotal) {
  // Terms of 53 bits at exponents −20 … 20: their exact total spans under 110 bits, so a __float128 sum
  // (113-bit mantissa) is exact and serves as the reference.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> expo(-20, 20);
  std::vector<double> v(20000);
  __float128 reference = 0;
  for (double& x : v) {
    x = std::ldexp(mant(rng), expo(rng));
    reference += x;
  }
  const double got = exact_total(v);
  const __float128 err = static_cast<__float128>(got) - reference;
  const double ulp = std::nextafter(std::abs(got), 1e300) - std::abs(got);
  EXPECT_LE(static_cast<double>(err < 0 ? -err : err), ulp);
}

TEST(CornerGather, KeyOrderGivesTheScatterInCellOrder) {
  // Three quads in a row (nodes 0..7), cells numbered 0, 1, 2 with global keys 2, 0, 1.
  const std::vector<std::int32_t> corners = {0, 1, 5, 4, 1, 2, 6, 5, 2, 3, 7, 6};
  const std::vector<std::int64_t> keys = {2, 0, 1};
  const CornerGather g = make_corner_gather(corners, 8, 4, keys);
  std::vector<double> value(corners.size());
  for (std::size_t s = 0; s < value.size(); ++s) value[s] = std::sin(1.0 + 0.7 * s);
  std::vector<double> gathered(8, 0.5), scattered(8, 0.5);
  add_corners(g, value.data(), 1, gathered.data(), 1);
  for (int key = 0; key < 3; ++key) {
    const int cell = static_cast<int>(std::find(keys.begin(), keys.end(), key) - keys.begin());
    for (int a = 0; a < 4; ++a) scattered[corners[cell * 4 + a]] += value[cell * 4 + a];
  }
  for (int i = 0; i < 8; ++i) EXPECT_TRUE(same_bits(gathered[i], scattered[i])) << "node " << i;
  // Only the listed nodes change.
  const std::vector<std::int32_t> listed = {2, 6};
  std::vector<double> partial(8, 0.5);
  add_corners(g, value.data(), 1, partial.data(), 1, listed);
  EXPECT_EQ(partial[1], 0.5);
  EXPECT_TRUE(same_bits(partial[2], scattered[2]));
  EXPECT_TRUE(same_bits(partial[6], scattered[6]));
}

}  // namespace
}  // namespace meniscus
