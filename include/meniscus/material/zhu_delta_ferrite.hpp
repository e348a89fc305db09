// SPDX-License-Identifier: MIT
// Zhu's modified power law for δ-ferrite, with its backward-Euler increment.
//
//   ε̇ = 0.1 |σ / (f_δc (TK/300)^−5.52 (1 + 1000 ε)^m)|^n             Koric, Hibbeler & Thomas 2009, eq. (26)
//   f_δc = 1.3678e4 %C^−5.56e-2 (MPa),  m = −9.4156e-5 TK + 0.3495,  n = 1/(1.617e-4 TK − 0.06166)   [P]; Zhu 1993 [R]
//
// Odd form (docs/materials.md): F = 0.1 sign(σ) |σ/K(ε)|^n, K(ε) = K0 (1 + 1000|ε|)^m, K0 = f_δc (TK/300)^−5.52.
// n is singular at TK = 381 K: the law is only called above the steel model's creep cut-off temperature.
//
// The increment solves Φ(Δ) = σ̃* − k Δ − K(ε̃_n + Δ) (Δ/(0.1 Δt))^(1/n) = 0 on the Lush–Zhu bracket
// [0, |σ̃*|/k] (mirrored, §3.3): the stress stays between zero and its trial value.
#pragma once
#include <algorithm>
#include <cmath>

#include "meniscus/material/kozlowski.hpp"  // CreepIncrement

namespace meniscus {

struct ZhuCoefficients {
  double K0 = 0.0;     ///< f_δc (TK/300)^−5.52, MPa
  double m = 0.0;      ///< strain-hardening exponent, −
  double n = 0.0;      ///< stress exponent, −
  double inv_n = 0.0;  ///< 1/n
};

/// f_δc(%C), MPa. Carbon is clamped to ≥ 0.001 % (the power of a zero carbon content is infinite).
inline double zhu_fdc(double carbon) { return 1.3678e4 * std::pow(std::max(carbon, 0.001), -5.56e-2); }

inline ZhuCoefficients zhu_coefficients(double temperature_c, double fdc) {
  const double tk = temperature_c + 273.15;
  ZhuCoefficients c;
  c.K0 = fdc * std::exp(-5.52 * std::log(tk / 300.0));
  c.m = -9.4156e-5 * tk + 0.3495;
  c.inv_n = 1.617e-4 * tk - 0.06166;
  c.n = 1.0 / c.inv_n;
  return c;
}

/// Strength K(ε) = K0 (1 + 1000|ε|)^m, MPa.
inline double zhu_strength(const ZhuCoefficients& c, double eps) {
  return c.K0 * std::exp(c.m * std::log1p(1000.0 * std::abs(eps)));
}

/// Inelastic rate F(σ, ε), 1/s.
inline double zhu_rate(const ZhuCoefficients& c, double sigma_mpa, double eps) {
  return std::copysign(0.1 * std::pow(std::abs(sigma_mpa) / zhu_strength(c, eps), c.n), sigma_mpa);
}

/// Inverse law: the stress (MPa) that flows at rate r ≥ 0 with hardening variable ε.
inline double zhu_stress(const ZhuCoefficients& c, double rate, double eps) {
  return zhu_strength(c, eps) * std::pow(rate / 0.1, c.inv_n);
}

/// Backward-Euler increment of the δ law; arguments as for kozlowski_increment.
CreepIncrement zhu_increment(const ZhuCoefficients& c, double trial_mpa, double eps_old, double stiffness_mpa,
                             double dt);

}  // namespace meniscus
