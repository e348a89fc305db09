// SPDX-License-Identifier: MIT
// (1 + u)^p, cheap and exact to round-off for small u.
//
// The local Newton of the creep laws evaluates powers like |ε_n + Δ|^f2 and (Δ/(A Δt))^(1/f3) at iterates
// that differ from a known reference (ε_n, the explicit estimate) by a relative amount u that, at explicit
// time steps, is ~1e-6. Writing them as reference × (1 + u)^p and using the binomial series for |u| < 1e-3
// replaces an exp/log pair by a few multiplications. Terms up to u⁴ leave a truncation error below
// |p(p−1)(p−2)(p−3)(p−4)/120| |u|^5, which for the exponents used here (|p| ≤ 2: f2, 1/f3, m, 1/n) is below
// 2e-15 at |u| = 1e-3, i.e. round-off; larger |u| takes exp(p log1p(u)).
#pragma once
#include <cmath>

namespace meniscus {

inline constexpr double pow1p_series_limit = 1e-3;

/// (1 + u)^p for one exponent p at many u: the binomial coefficients are computed once (a Newton solve
/// evaluates the same power at every iterate).
struct Pow1p {
  double p = 0.0, c2 = 0.0, c3 = 0.0, c4 = 0.0;
  explicit Pow1p(double exponent) : p(exponent) {
    c2 = p * (p - 1.0) * 0.5;
    c3 = c2 * (p - 2.0) * (1.0 / 3.0);
    c4 = c3 * (p - 3.0) * 0.25;
  }
  /// The series; only for |u| < pow1p_series_limit.
  double series(double u) const { return 1.0 + u * (p + u * (c2 + u * (c3 + u * c4))); }
  double operator()(double u) const {
    return std::abs(u) < pow1p_series_limit ? series(u) : std::exp(p * std::log1p(u));
  }
};

inline double pow1p(double u, double p) { return Pow1p(p)(u); }

}  // namespace meniscus
