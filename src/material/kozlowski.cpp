// SPDX-License-Identifier: MIT
// Backward-Euler increment of Kozlowski III (steel-properties.md §3.3), solved by bounded Newton.
#include "meniscus/material/kozlowski.hpp"

#include <algorithm>
#include <limits>

#include "meniscus/material/bounded_newton.hpp"
#include "meniscus/material/pow1p.hpp"

namespace meniscus {

CreepIncrement kozlowski_increment(const KozlowskiCoefficients& c, double trial_mpa, double eps_old,
                                   double stiffness_mpa, double dt) {
  // (1) overstress at the trial state; none (or no time) means an elastic step
  const double h_old = kozlowski_hardening(c, eps_old);
  const double x0 = trial_mpa - h_old;
  if (x0 == 0.0 || !(dt > 0.0)) return {0.0, 0, true};
  // (2) mirror so that the unknown a = sx Δε̃ is non-negative (the law is odd)
  const double sx = x0 > 0.0 ? 1.0 : -1.0;
  const double sigma_m = sx * trial_mpa;
  const double eps_m = sx * eps_old;
  const double abs_eps_m = std::abs(eps_m);
  const double abs_h_m = std::abs(h_old);
  const double x_m = sx * x0;
  // (3) bracket: at a = x0/k elastic relaxation alone has removed the overstress
  const double hi = x_m / stiffness_mpa;
  // (4) first guess: the explicit rate a0 = A Δt x0^f3, corrected by one linearised backward-Euler step (a
  // rate-form Newton step from 0, no transcendental), a1 = a0 / (1 + a0 f3 (k + h′(ε_n)) / x0). a0 is also the
  // reference of the rate term: (a/(A Δt))^(1/f3) = x0 (a/a0)^(1/f3), so near a0 no exp/log is needed (pow1p.hpp).
  const double log_a_dt = c.log_A + std::log(dt);
  const double a0 = std::exp(log_a_dt + c.f3 * std::log(x_m));
  const bool a0_usable = a0 > 0.0 && a0 < std::numeric_limits<double>::infinity();
  const double inv_a0 = 1.0 / a0;
  const double inv_abs_eps_m = abs_eps_m > 0.0 ? 1.0 / abs_eps_m : 0.0;
  const double dh_m = abs_eps_m > 0.0 ? c.f2 * abs_h_m * inv_abs_eps_m : 0.0;
  const double guess = a0 / (1.0 + a0 * c.f3 * (stiffness_mpa + dh_m) / x_m);
  const double f1f2 = c.f1 * c.f2;
  auto residual = [&](double a) -> ValueSlope {
    const double e = eps_m + a;
    const double abs_e = std::abs(e);
    double h = 0.0;
    double dh = std::numeric_limits<double>::infinity();  // f2 < 1: infinite slope at ε = 0, handled by bisection
    const double u = abs_eps_m > 0.0 ? (abs_e - abs_eps_m) * inv_abs_eps_m : 1.0;
    if (std::abs(u) < pow1p_series_limit) {  // same sign as ε_n: h = h_n (|ε|/|ε_n|)^f2
      const double abs_h = abs_h_m * pow1p(u, c.f2);
      h = std::copysign(abs_h, e);
      dh = c.f2 * abs_h / abs_e;
    } else if (abs_e > 0.0) {
      const double p = std::exp(c.f2 * std::log(abs_e));
      h = std::copysign(c.f1 * p, e);
      dh = f1f2 * p / abs_e;
    }
    const double v = a * inv_a0 - 1.0;
    const double over = a0_usable && std::abs(v) < pow1p_series_limit
                            ? x_m * pow1p(v, c.inv_f3)
                            : std::exp((std::log(a) - log_a_dt) * c.inv_f3);  // (a/(A dt))^(1/f3), MPa
    return {sigma_m - stiffness_mpa * a - h - over, -stiffness_mpa - dh - c.inv_f3 * over / a};
  };
  BoundedNewtonOptions options;
  options.value_tolerance = 1e-12 * std::max(std::abs(sigma_m), x_m);
  const ScalarRoot root = bounded_newton(residual, 0.0, hi, guess, /*f_lo_positive=*/true, options);
  return {sx * root.x, root.iterations, root.converged};
}

}  // namespace meniscus
