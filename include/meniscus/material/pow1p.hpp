// SPDX-License-Identifier: MIT
// (1 + u)^p, cheap and exact to round-off for small u.
//
// The local Newton of the creep laws evaluates powers like |ε_n + Δ|^f2 and (Δ/(A Δt))^(1/f3) at iterates
// that differ from a known reference (ε_n, the explicit estimate) by a relative amount u that, at explicit
// time steps, is ~1e-6. Writing them as reference × (1 + u)^p and using the binomial series for |u| < 1e-3
// replaces an exp/log pair (~20 ns) by a few multiplications. Terms up to u⁴ leave a truncation error below
// |p(p−1)(p−2)(p−3)(p−4)/120| |u|^5, which for the exponents used here (|p| ≤ 2: f2, 1/f3, m, 1/n) is below
// 2e-15 at |u| = 1e-3, i.e. round-off; larger |u| takes exp(p log1p(u)).
#pragma once
#include <cmath>

namespace meniscus {

inline constexpr double pow1p_series_limit = 1e-3;

inline double pow1p(double u, double p) {
  if (std::abs(u) < pow1p_series_limit) {
    const double c1 = p;
    const double c2 = c1 * (p - 1.0) * 0.5;
    const double c3 = c2 * (p - 2.0) * (1.0 / 3.0);
    const double c4 = c3 * (p - 3.0) * 0.25;
    return 1.0 + u * (c1 + u * (c2 + u * (c3 + u * c4)));
  }
  return std::exp(p * std::log1p(u));
}

}  // namespace meniscus
