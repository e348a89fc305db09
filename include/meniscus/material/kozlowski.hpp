// SPDX-License-Identifier: MIT
// Kozlowski model III for austenite, with its backward-Euler increment.
//
//   ε̇ = f_C (σ − f1 ε|ε|^(f2−1))^f3 exp(−Q/TK)                        Koric, Hibbeler & Thomas 2009, eq. (25)
//   Q = 44 465 K,  f1 = 130.5 − 5.128e-3 TK (MPa),  f2 = −0.6289 + 1.114e-3 TK,  f3 = 8.132 − 1.54e-3 TK,
//   f_C = 46 550 + 71 400 %C + 120 000 %C²   (MPa^−f3 / s)               [P]; Kozlowski et al. 1992 [R]
//
// Written in its odd form (docs/materials.md) so that unloading and load reversal flow backwards:
//   F(σ, ε) = A sign(x) |x|^f3,  x = σ − h(ε),  h(ε) = sign(ε) f1 |ε|^f2,  A = f_C exp(−Q/TK).
// σ is the signed equivalent stress in MPa, ε the signed equivalent inelastic strain (the hardening variable).
//
// The increment solves the stress form of backward Euler (§3.2–3.3) for Δ = Δε̃:
//   Φ(Δ) = σ̃* − k Δ − h(ε̃_n + Δ) − (Δ/(A Δt))^(1/f3) = 0,
// with k = 3μ for a 3-D point and k = E for the 1-D reference, mirrored so that the unknown is non-negative and
// bracketed by [0, |x0|/k]; Φ is strictly decreasing, so the root is unique.
#pragma once
#include <cmath>

#include "meniscus/material/pow1p.hpp"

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

/// |ε|^f2 of the back stress from a reference ε_r kept in the point's history, so that a step spends no exp/log
/// on it (f2 changes with T, ε changes a little every step):
///   |ε|^f2 = P_r · exp((f2 − f2_r) L_r) · (1 + u)^f2,   P_r = |ε_r|^f2_r,  L_r = ln|ε_r|,  u = |ε|/|ε_r| − 1.
/// Both factors are series (|u| < pow1p_series_limit, |(f2 − f2_r) L_r| < kozlowski_reference_exp_limit); outside
/// them the reference moves to ε, at the cost of the exp/log pair. Every value is one series away from an exactly
/// computed reference, so no error accumulates along a history (test_creep_laws bounds it against the direct
/// formula). A zero reference (a value-initialised State) always refreshes.
struct KozlowskiStrainPower {
  double inv_abs_strain = 0.0;  ///< 1/|ε_r|; 0: no reference
  double log_abs_strain = 0.0;  ///< L_r = ln|ε_r|
  double power = 0.0;           ///< P_r = |ε_r|^f2_r
  double f2 = 0.0;              ///< f2_r, the exponent P_r holds for
};

/// exp(δ) to round-off for |δ| < this: Taylor to δ⁶ leaves δ⁷/7! < 2e-18.
inline constexpr double kozlowski_reference_exp_limit = 1e-2;

/// |ε|^c.f2 for |ε| = abs_eps > 0, with `hardening_power` = Pow1p(c.f2). Refreshes `ref` (to ε, f2 = `f2_stored`,
/// the exponent as the caller will store it) when the series do not reach; returns whether it did.
inline bool kozlowski_strain_power(const KozlowskiCoefficients& c, const Pow1p& hardening_power, double abs_eps,
                                   double f2_stored, KozlowskiStrainPower& ref, double& power) {
  const double u = abs_eps * ref.inv_abs_strain - 1.0;
  const double d = (c.f2 - ref.f2) * ref.log_abs_strain;
  if (std::abs(u) < pow1p_series_limit && std::abs(d) < kozlowski_reference_exp_limit) {
    const double exp_d =
        1.0 + d * (1.0 + d * (0.5 + d * (1.0 / 6 + d * (1.0 / 24 + d * (1.0 / 120 + d * (1.0 / 720))))));
    power = ref.power * exp_d * hardening_power.series(u);
    return false;
  }
  ref.inv_abs_strain = 1.0 / abs_eps;
  ref.log_abs_strain = std::log(abs_eps);
  ref.f2 = f2_stored;
  ref.power = std::exp(f2_stored * ref.log_abs_strain);
  // the power at c.f2 itself: f2_stored is c.f2 to float precision, so this is a short series
  const double e = (c.f2 - f2_stored) * ref.log_abs_strain;
  power = ref.power * (1.0 + e * (1.0 + e * (0.5 + e * (1.0 / 6))));
  return true;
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
/// The same with the back stress h(ε_n) (MPa, signed like ε_n) already known, e.g. from kozlowski_strain_power.
CreepIncrement kozlowski_increment(const KozlowskiCoefficients& c, double trial_mpa, double eps_old, double h_old,
                                   double stiffness_mpa, double dt);

}  // namespace meniscus
