// SPDX-License-Identifier: MIT
// Kozlowski model III for austenite, with its backward-Euler increment.
//
//   ε̇ = f_C (σ − f1 ε|ε|^(f2−1))^f3 exp(−Q/TK)                        Koric, Hibbeler & Thomas 2009, eq. (25)
//   Q = 44 465 K,  f1 = 130.5 − 5.128e-3 TK (MPa),  f2 = −0.6289 + 1.114e-3 TK,  f3 = 8.132 − 1.54e-3 TK,
//   f_C = 46 550 + 71 400 %C + 120 000 %C²   (MPa^−f3 / s)               [P]; Kozlowski et al. 1992 [R]
//
// Written, as the specification requires (steel-properties.md §1), in its odd form so that load reversal works:
//   F(σ, ε) = A sign(x) |x|^f3,  x = σ − h(ε),  h(ε) = sign(ε) f1 |ε|^f2,  A = f_C exp(−Q/TK).
// σ is the signed equivalent stress in MPa, ε the signed equivalent inelastic strain (the hardening variable).
//
// The increment solves the stress form of backward Euler (§3.2–3.3) for Δ = Δε̃:
//   Φ(Δ) = σ̃* − k Δ − h(ε̃_n + Δ) − (Δ/(A Δt))^(1/f3) = 0,
// with k = 3μ for a 3-D point and k = E for the 1-D reference, mirrored so that the unknown is non-negative and
// bracketed by [0, |x0|/k]; Φ is strictly decreasing, so the root is unique.
#pragma once
#include <cmath>

namespace meniscus {

inline constexpr double kozlowski_activation_temperature = 44465.0;  ///< Q/R, K

/// The law's constants at one temperature. Stress unit: MPa.
struct KozlowskiCoefficients {
  double f1 = 0.0;      ///< MPa
  double f2 = 0.0;      ///< −
  double f3 = 0.0;      ///< −
  double inv_f3 = 0.0;  ///< 1/f3
  double log_A = 0.0;   ///< ln A = ln f_C − Q/TK, A in 1/(s MPa^f3) (kept as a logarithm: the solver needs ln(A Δt))
};

/// f_C(%C), MPa^−f3 / s.
inline double kozlowski_fc(double carbon) { return 46550.0 + 71400.0 * carbon + 120000.0 * carbon * carbon; }

/// Coefficients at T (°C) from ln f_C (a block constant, so that no transcendental is spent here).
inline KozlowskiCoefficients kozlowski_coefficients_log_fc(double temperature_c, double log_fc) {
  const double tk = temperature_c + 273.15;
  KozlowskiCoefficients c;
  c.f1 = 130.5 - 5.128e-3 * tk;
  c.f2 = -0.6289 + 1.114e-3 * tk;
  c.f3 = 8.132 - 1.54e-3 * tk;
  const double r = 1.0 / (tk * c.f3);  // one division for both reciprocals
  c.inv_f3 = tk * r;
  c.log_A = log_fc - kozlowski_activation_temperature * (c.f3 * r);
  return c;
}

inline KozlowskiCoefficients kozlowski_coefficients(double temperature_c, double fc) {
  return kozlowski_coefficients_log_fc(temperature_c, std::log(fc));
}

/// A = f_C exp(−Q/TK), 1/(s MPa^f3).
inline double kozlowski_a(const KozlowskiCoefficients& c) { return std::exp(c.log_A); }

/// Odd hardening ("back-stress") term h(ε) = sign(ε) f1 |ε|^f2, MPa.
inline double kozlowski_hardening(const KozlowskiCoefficients& c, double eps) {
  return eps == 0.0 ? 0.0 : std::copysign(c.f1 * std::exp(c.f2 * std::log(std::abs(eps))), eps);
}

/// Inelastic rate F(σ, ε), 1/s.
inline double kozlowski_rate(const KozlowskiCoefficients& c, double sigma_mpa, double eps) {
  const double x = sigma_mpa - kozlowski_hardening(c, eps);
  return std::copysign(kozlowski_a(c) * std::pow(std::abs(x), c.f3), x);
}

/// Inverse law: the stress (MPa) that flows at rate r ≥ 0 with hardening variable ε: h(ε) + (r/A)^(1/f3).
inline double kozlowski_stress(const KozlowskiCoefficients& c, double rate, double eps) {
  return kozlowski_hardening(c, eps) + std::pow(rate / kozlowski_a(c), c.inv_f3);
}

/// Result of one backward-Euler creep increment.
struct CreepIncrement {
  double increment = 0.0;  ///< Δε̃, signed
  int iterations = 0;
  bool converged = true;
};

/// Backward-Euler increment of Kozlowski III from the signed trial stress `trial_mpa`, the old signed hardening
/// variable `eps_old`, the elastic stiffness `stiffness_mpa` (3μ or E, MPa) and the step `dt` (s).
CreepIncrement kozlowski_increment(const KozlowskiCoefficients& c, double trial_mpa, double eps_old,
                                   double stiffness_mpa, double dt);

}  // namespace meniscus
