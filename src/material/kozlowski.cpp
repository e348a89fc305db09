// SPDX-License-Identifier: MIT
// Backward-Euler increment of Kozlowski III (Kozlowski et al. 1992), solved by bounded Newton (docs/materials.md).
#include "meniscus/material/kozlowski.hpp"

#include <algorithm>
#include <limits>

#include "meniscus/material/bounded_newton.hpp"
#include "meniscus/material/pow1p.hpp"

namespace meniscus {

CreepIncrement kozlowski_increment(const KozlowskiCoefficients& c, double trial_mpa, double eps_old,
                                   double stiffness_mpa, double dt) {
  return kozlowski_increment(c, trial_mpa, eps_old, kozlowski_hardening(c, eps_old), stiffness_mpa, dt);
}

CreepIncrement kozlowski_increment(const KozlowskiCoefficients& c, double trial_mpa, double eps_old, double h_old,
                                   double stiffness_mpa, double dt) {
  // (1) overstress at the trial state; none (or no time) means an elastic step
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
  double hi = x_m / stiffness_mpa;
  // (4) first guess: the explicit rate a0 = A Δt x0^f3, corrected by one linearised backward-Euler step (a
  // rate-form Newton step from 0, no transcendental), a1 = a0 / (1 + a0 f3 (k + h′(ε_n)) / x0). a0 is also the
  // reference of the rate term: (a/(A Δt))^(1/f3) = x0 (a/a0)^(1/f3), so near a0 no exp/log is needed (pow1p.hpp).
  // Near the references the slopes use 1/(1+u) ≈ 1 − u + u² (relative error u³ ≤ 1e-9: a slope only steers
  // Newton, the root is set by the residual), which spares two divisions per evaluation.
  const double a0 = dt * std::exp(c.log_A + c.f3 * std::log(x_m));
  const bool a0_usable = a0 > 0.0 && a0 < std::numeric_limits<double>::infinity();
  const double inv_a0 = 1.0 / a0;
  const double inv_abs_eps_m = abs_eps_m > 0.0 ? 1.0 / abs_eps_m : 0.0;
  const double dh_m = c.f2 * abs_h_m * inv_abs_eps_m;
  const double guess = a0 * x_m / (x_m + a0 * c.f3 * (stiffness_mpa + dh_m));
  const double f1f2 = c.f1 * c.f2;
  const Pow1p hardening_power(c.f2), rate_power(c.inv_f3);
  double log_a_dt = std::numeric_limits<double>::quiet_NaN();  // ln(A Δt), only off the series path
  bool on_series = false;  // the last evaluation had both powers on their series (near ε_n and a0)
  double curvature = 0.0;  // there: a bound of |Φ″| = |h″| + |over″|
  auto residual = [&](double a) -> ValueSlope {
    const double e = eps_m + a;
    const double abs_e = std::abs(e);
    double h = 0.0, abs_h = 0.0;
    double dh = std::numeric_limits<double>::infinity();  // f2 < 1: infinite slope at ε = 0, handled by bisection
    const double u = abs_eps_m > 0.0 ? (abs_e - abs_eps_m) * inv_abs_eps_m : 1.0;
    if (std::abs(u) < pow1p_series_limit) {  // same sign as ε_n: h = h_n (|ε|/|ε_n|)^f2
      abs_h = abs_h_m * hardening_power.series(u);
      h = std::copysign(abs_h, e);
      dh = c.f2 * abs_h * inv_abs_eps_m * (1.0 - u * (1.0 - u));  // f2 |h| / |ε|
    } else if (abs_e > 0.0) {
      const double p = std::exp(c.f2 * std::log(abs_e));
      h = std::copysign(c.f1 * p, e);
      dh = f1f2 * p / abs_e;
    }
    const double v = a * inv_a0 - 1.0;
    double over, dover;  // (a/(A dt))^(1/f3), MPa, and its slope
    if (a0_usable && std::abs(v) < pow1p_series_limit) {
      over = x_m * rate_power.series(v);
      dover = c.inv_f3 * over * inv_a0 * (1.0 - v * (1.0 - v));  // over / (f3 a)
      on_series = std::abs(u) < pow1p_series_limit;
      // h″ = f2(f2−1) h/ε², over″ = (1/f3)(1/f3−1) over/a²; |ε| ≥ 0.999|ε_n|, a ≥ 0.999 a0 here
      curvature = 1.01 * (std::abs(c.f2 * (c.f2 - 1.0)) * abs_h * inv_abs_eps_m * inv_abs_eps_m +
                          std::abs(c.inv_f3 * (c.inv_f3 - 1.0)) * over * inv_a0 * inv_a0);
    } else {
      on_series = false;
      if (std::isnan(log_a_dt)) log_a_dt = c.log_A + std::log(dt);
      over = std::exp((std::log(a) - log_a_dt) * c.inv_f3);
      dover = c.inv_f3 * over / a;
    }
    return {sigma_m - stiffness_mpa * a - h - over, -stiffness_mpa - dh - dover};
  };
  BoundedNewtonOptions options;
  options.value_tolerance = 1e-12 * std::max(std::abs(sigma_m), x_m);
  // (5) explicit steps: the root is within a relative 1e-6 or so of the guess. One Newton step from the guess
  // is taken without evaluating Φ again when Taylor's remainder bounds the residual there,
  // |Φ(a1)| ≤ ½ max|Φ″| (a1 − a_g)² ≤ tol/2 (both powers on their series over the step, so Φ″ varies by < 1 %:
  // the bound carries that margin, and the third-order term is smaller by another factor |Δa|/a ≤ 1e-3).
  // This is the iterate bounded_newton would return after its next evaluation; otherwise it runs as usual.
  double lo = 0.0, start = guess;
  int spent = 0;
  if (guess > 0.0 && guess < hi) {
    const ValueSlope r = residual(guess);
    if (std::abs(r.value) <= options.value_tolerance) return {sx * guess, 1, true};
    const double step = -r.value / r.slope;
    const double a1 = guess + step;
    if (on_series && a1 > 0.0 && a1 < hi && std::abs(step * inv_a0) < 0.5 * pow1p_series_limit &&
        0.5 * curvature * step * step <= 0.5 * options.value_tolerance)
      return {sx * a1, 1, true};
    // not yet: the evaluation still shrinks the bracket (Φ decreases), and the Newton iterate starts the search
    if (r.value > 0.0) {
      lo = guess;
    } else {
      hi = guess;
    }
    start = a1;
    spent = 1;
  }
  const ScalarRoot root = bounded_newton(residual, lo, hi, start, /*f_lo_positive=*/true, options);
  return {sx * root.x, spent + root.iterations, root.converged};
}

}  // namespace meniscus
