// SPDX-License-Identifier: MIT
// Backward-Euler increment of Zhu's δ-ferrite law (Zhu 1993), solved by bounded Newton (docs/materials.md).
#include "meniscus/material/zhu_delta_ferrite.hpp"

#include <limits>

#include "meniscus/material/bounded_newton.hpp"
#include "meniscus/material/pow1p.hpp"

namespace meniscus {

CreepIncrement zhu_increment(const ZhuCoefficients& c, double trial_mpa, double eps_old, double stiffness_mpa,
                             double dt) {
  // (1) the δ law has no back stress: the overstress is the trial stress itself
  if (trial_mpa == 0.0 || !(dt > 0.0)) return {0.0, 0, true};
  // (2) mirror
  const double sx = trial_mpa > 0.0 ? 1.0 : -1.0;
  const double sigma_m = sx * trial_mpa;
  const double eps_m = sx * eps_old;
  // (3) Lush–Zhu bracket: the stress stays between 0 and its trial value
  const double hi = sigma_m / stiffness_mpa;
  // (4) explicit estimate a0 = 0.1 Δt (σ*/K(ε_n))^n as the first guess and as the reference of the powers:
  // K(ε) = K(ε_n) ((1 + 1000|ε|)/(1 + 1000|ε_n|))^m and (a/(0.1 Δt))^(1/n) = (σ*/K(ε_n)) (a/a0)^(1/n).
  const double base_m = 1.0 + 1000.0 * std::abs(eps_m);
  const double k_m = zhu_strength(c, eps_m);
  const double ratio_m = sigma_m / k_m;
  const double log_rate_dt = std::log(0.1 * dt);
  const double a0 = std::exp(log_rate_dt + c.n * std::log(ratio_m));
  const bool a0_usable = a0 > 0.0 && a0 < std::numeric_limits<double>::infinity();
  const double inv_a0 = 1.0 / a0;
  const double dk_factor = 1000.0 * c.m;
  // linearised backward-Euler correction of the explicit estimate (a rate-form Newton step from 0):
  // a1 = a0 / (1 + a0 n (k + dK/dε σ*/K) / σ*)
  const double dk_m = std::copysign(dk_factor * k_m / base_m, eps_m == 0.0 ? 1.0 : eps_m);
  const double guess = a0 / (1.0 + a0 * c.n * (stiffness_mpa + dk_m * ratio_m) / sigma_m);
  const Pow1p strength_power(c.m), rate_power(c.inv_n);  // series coefficients once per solve
  const double inv_base_m = 1.0 / base_m;
  auto residual = [&](double a) -> ValueSlope {
    const double e = eps_m + a;
    const double base = 1.0 + 1000.0 * std::abs(e);
    const double k_eps = k_m * strength_power((base - base_m) * inv_base_m);  // K(ε), series or exp/log1p
    const double dk = std::copysign(dk_factor * k_eps / base, e);      // dK/dε
    const double v = a * inv_a0 - 1.0;
    const double rate_part = a0_usable && std::abs(v) < pow1p_series_limit
                                 ? ratio_m * rate_power.series(v)
                                 : std::exp((std::log(a) - log_rate_dt) * c.inv_n);  // (a/(0.1 dt))^(1/n)
    return {sigma_m - stiffness_mpa * a - k_eps * rate_part,
            -stiffness_mpa - dk * rate_part - k_eps * c.inv_n * rate_part / a};
  };
  BoundedNewtonOptions options;
  options.value_tolerance = 1e-12 * sigma_m;
  const ScalarRoot root = bounded_newton(residual, 0.0, hi, guess, /*f_lo_positive=*/true, options);
  return {sx * root.x, root.iterations, root.converged};
}

}  // namespace meniscus
