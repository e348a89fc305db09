// SPDX-License-Identifier: MIT
// Weiner & Boley (1963) solidifying-plate solution; derivation in docs/verification.md, summary in the header.
//
// Everything reduces to one-dimensional roots (GSL Brent): λ from the Stefan condition, then for a trial strain
// coefficient B = 2 E' b the zone boundaries ξ2(B), ξ1(B), and finally B from zero net force, which is a closed
// form in erf, exp and ln. Uniqueness of each root follows from ξ φ'(ξ) increasing on [0, 1] (λ ≤ 1/√2); the
// constructor checks that and the other conditions of the three-zone regime rather than assuming them.
#include "meniscus/verification/weiner_boley.hpp"

#include <fmt/format.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_erf.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

#include "meniscus/core/error.hpp"

namespace meniscus {
namespace {

constexpr double sqrt_pi = 1.7724538509055160273;

/// Brent's method on a bracket [lo, hi] with f(lo), f(hi) of opposite sign, to full double precision. The bracket
/// is checked here, so GSL's error handler (abort by default) is never reached for a bad bracket.
template <class F>
double find_root(F&& f, double lo, double hi, const char* what) {
  const double f_lo = f(lo);
  const double f_hi = f(hi);
  if (f_lo == 0.0) return lo;
  if (f_hi == 0.0) return hi;
  if (!std::isfinite(f_lo) || !std::isfinite(f_hi) || (f_lo > 0.0) == (f_hi > 0.0)) {
    throw NumericalError(fmt::format("Weiner-Boley: {} is not bracketed by [{:.6g}, {:.6g}] (f = {:.6g}, {:.6g})",
                                     what, lo, hi, f_lo, f_hi));
  }
  using Fn = std::remove_reference_t<F>;
  gsl_function fn;
  fn.function = [](double x, void* params) { return (*static_cast<Fn*>(params))(x); };
  fn.params = const_cast<void*>(static_cast<const void*>(&f));
  gsl_root_fsolver* solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_root_fsolver_set(solver, &fn, lo, hi);
  double root = 0.5 * (lo + hi);
  int status = GSL_CONTINUE;
  for (int iter = 0; iter < 300 && status == GSL_CONTINUE; ++iter) {
    status = gsl_root_fsolver_iterate(solver);
    if (status != GSL_SUCCESS) break;
    root = gsl_root_fsolver_root(solver);
    status = gsl_root_test_interval(gsl_root_fsolver_x_lower(solver), gsl_root_fsolver_x_upper(solver), 1e-300,
                                    4.0 * std::numeric_limits<double>::epsilon());
  }
  gsl_root_fsolver_free(solver);
  if (status != GSL_SUCCESS) {
    throw NumericalError(fmt::format("Weiner-Boley: root finding for {} did not converge (GSL status {})", what,
                                     status));
  }
  return root;
}

/// Normalised solid temperature φ(ξ) = erf(λξ)/erf λ, its derivative and its integral Φ(ξ) = ∫₀^ξ φ.
struct Shape {
  double lambda;
  double erf_lambda;

  double phi(double xi) const { return gsl_sf_erf(lambda * xi) / erf_lambda; }
  double dphi(double xi) const {
    return 2.0 * lambda * std::exp(-lambda * lambda * xi * xi) / (sqrt_pi * erf_lambda);
  }
  double integral_phi(double xi) const {
    // ∫ erf(λξ) dξ = ξ erf(λξ) + (e^{-λ²ξ²} − 1)/(λ√π); expm1 keeps small ξ accurate.
    return (xi * gsl_sf_erf(lambda * xi) + std::expm1(-lambda * lambda * xi * xi) / (lambda * sqrt_pi)) /
           erf_lambda;
  }
};

/// Zone boundaries for a trial B = 2 E' b < 0 (see docs/verification.md, "Zone boundaries").
struct Zones {
  double xi1;  ///< end of compressive yield
  double xi2;  ///< start of tensile yield
  double c0;   ///< σ_E(ξ) = c0 − B ln(ξ/ξ2) − S φ(ξ)
};

Zones solve_zones(const Shape& shape, double S, double Y, double B) {
  Zones z{};
  // (i) tensile loading ends where the elastic stress rate falls below the yield-stress rate: (S − Y) ξ φ' = −B.
  z.xi2 = find_root([&](double xi) { return (S - Y) * xi * shape.dphi(xi) + B; }, 0.0, 1.0, "xi2");
  const double phi2 = shape.phi(z.xi2);
  z.c0 = Y * (1.0 - phi2) + S * phi2;
  // (ii) the elastic stress reaches −σ_Y at ξ1. g = σ_E + σ_Y ≤ c0 + Y − B ln(ξ/ξ2), negative below ξ_lo.
  auto g = [&](double xi) { return z.c0 - B * std::log(xi / z.xi2) - S * shape.phi(xi) + Y * (1.0 - shape.phi(xi)); };
  const double xi_lo = 0.5 * z.xi2 * std::exp((z.c0 + Y) / B);
  // An underflowing bound means a compressive zone thinner than 1e-300 of the shell: numerically absent.
  z.xi1 = xi_lo > 0.0 ? find_root(g, xi_lo, z.xi2, "xi1") : 0.0;
  return z;
}

/// ∫₀¹ σ dξ in closed form: −Y∫₀^ξ1 (1−φ) + ∫_ξ1^ξ2 σ_E + Y∫_ξ2^1 (1−φ).
double net_force(const Shape& shape, double S, double Y, double B, const Zones& z) {
  const double phi_int1 = shape.integral_phi(z.xi1);
  const double phi_int2 = shape.integral_phi(z.xi2);
  const double compressive = -Y * (z.xi1 - phi_int1);
  const double log_integral = z.xi1 - z.xi2 - (z.xi1 > 0.0 ? z.xi1 * std::log(z.xi1 / z.xi2) : 0.0);
  const double elastic = z.c0 * (z.xi2 - z.xi1) - B * log_integral - S * (phi_int2 - phi_int1);
  const double tensile = Y * ((1.0 - z.xi2) - (shape.integral_phi(1.0) - phi_int2));
  return compressive + elastic + tensile;
}

void require(bool ok, const char* key, double value, const char* condition) {
  if (!ok) throw InputError(fmt::format("WeinerBoleyParams.{} = {:.6g}: must be {}", key, value, condition));
}

}  // namespace

WeinerBoley::WeinerBoley(const WeinerBoleyParams& params) : p_(params) {
  require(p_.conductivity > 0.0, "conductivity", p_.conductivity, "> 0");
  require(p_.specific_heat > 0.0, "specific_heat", p_.specific_heat, "> 0");
  require(p_.density > 0.0, "density", p_.density, "> 0");
  require(p_.latent_heat > 0.0, "latent_heat", p_.latent_heat, "> 0");
  require(p_.youngs_modulus > 0.0, "youngs_modulus", p_.youngs_modulus, "> 0");
  require(p_.poisson_ratio >= 0.0 && p_.poisson_ratio < 0.5, "poisson_ratio", p_.poisson_ratio, "in [0, 0.5)");
  require(p_.expansion > 0.0, "expansion", p_.expansion, "> 0");
  require(p_.surface_yield_stress > 0.0, "surface_yield_stress", p_.surface_yield_stress, "> 0");
  require(p_.surface_temperature < p_.melting_temperature, "surface_temperature", p_.surface_temperature,
          "< melting_temperature");
  require(p_.initial_temperature >= p_.melting_temperature, "initial_temperature", p_.initial_temperature,
          ">= melting_temperature");

  // Thermal: Stefan condition for λ. f(λ) → +∞ as λ → 0 and → −∞ for large λ.
  kappa_ = p_.conductivity / (p_.density * p_.specific_heat);
  const double st_solid = p_.specific_heat * (p_.melting_temperature - p_.surface_temperature) / p_.latent_heat;
  const double st_liquid = p_.specific_heat * (p_.initial_temperature - p_.melting_temperature) / p_.latent_heat;
  auto stefan = [&](double l) {
    const double e = std::exp(-l * l);
    return st_solid * e / gsl_sf_erf(l) - st_liquid * e / gsl_sf_erfc(l) - l * sqrt_pi;
  };
  double hi = 1.0;
  while (stefan(hi) > 0.0 && hi < 20.0) hi *= 2.0;
  lambda_ = find_root(stefan, 1e-12, hi, "the front constant lambda");
  erf_lambda_ = gsl_sf_erf(lambda_);
  const Shape shape{lambda_, erf_lambda_};

  // Mechanical regime checks (docs/verification.md, "Conditions").
  biaxial_modulus_ = p_.youngs_modulus / (1.0 - p_.poisson_ratio);
  thermal_stress_scale_ = biaxial_modulus_ * p_.expansion * (p_.melting_temperature - p_.surface_temperature);
  const double S = thermal_stress_scale_;
  const double Y = p_.surface_yield_stress;
  if (lambda_ * std::numbers::sqrt2 > 1.0) {
    throw InputError(fmt::format("WeinerBoleyParams: front constant lambda = {:.6g} > 1/sqrt(2); the three-zone "
                                 "solution is derived for lambda <= 1/sqrt(2) (Stefan number too large)",
                                 lambda_));
  }
  if (S <= Y) {
    throw InputError(fmt::format("WeinerBoleyParams: thermal stress scale E alpha (T_m - T_s)/(1 - nu) = {:.6g} Pa "
                                 "must exceed surface_yield_stress = {:.6g} Pa for the three-zone solution",
                                 S, Y));
  }

  // B ranges over (B_min, 0): at B_min the tensile zone closes (ξ2 = 1); as B → 0 everything is in tension.
  const double b_min = -(S - Y) * shape.dphi(1.0);
  auto force = [&](double B) { return net_force(shape, S, Y, B, solve_zones(shape, S, Y, B)); };
  if (force(b_min * (1.0 - 1e-12)) >= 0.0) {
    throw InputError("WeinerBoleyParams: no tensile-yield zone at the front; outside the three-zone regime");
  }
  const double B = find_root(force, b_min * (1.0 - 1e-12), b_min * 1e-12, "the strain coefficient b");
  strain_log_coefficient_ = B / (2.0 * biaxial_modulus_);
  const Zones z = solve_zones(shape, S, Y, B);
  elastic_offset_ = z.c0;
  zones_.compressive_end = z.xi1;
  zones_.tensile_start = z.xi2;
  // Peak of σ_E where dσ_E/dξ = −(B + S ξ φ')/ξ = 0; it lies in (ξ1, ξ2) because S ξ φ' < (S ± Y) ξ φ' there.
  zones_.peak_tension = find_root([&](double xi) { return S * xi * shape.dphi(xi) + B; }, 0.0, z.xi2, "the peak");
  peak_tension_ = stress_at(zones_.peak_tension);
  // σ_E increases from −σ_Y(ξ1) at ξ1 to the peak, so the zero crossing is unique in (ξ1, ξp).
  const double lo = z.xi1 > 0.0 ? z.xi1 : 0.5 * z.xi2 * std::exp((z.c0 + Y) / B);
  zones_.zero_crossing = find_root([&](double xi) { return stress_at(xi); }, lo, zones_.peak_tension, "xi0");
}

double WeinerBoley::front_position(double t) const { return t > 0.0 ? 2.0 * lambda_ * std::sqrt(kappa_ * t) : 0.0; }

double WeinerBoley::temperature(double x, double t) const {
  if (x < 0.0) throw InputError(fmt::format("Weiner-Boley temperature: x = {:.6g} m is outside the body", x));
  if (t <= 0.0) return p_.initial_temperature;
  const double eta = x / (2.0 * std::sqrt(kappa_ * t));
  if (eta <= lambda_) {
    return p_.surface_temperature + (p_.melting_temperature - p_.surface_temperature) * gsl_sf_erf(eta) / erf_lambda_;
  }
  return p_.initial_temperature -
         (p_.initial_temperature - p_.melting_temperature) * gsl_sf_erfc(eta) / gsl_sf_erfc(lambda_);
}

double WeinerBoley::temperature_at(double xi) const {
  const Shape shape{lambda_, erf_lambda_};
  return p_.surface_temperature + (p_.melting_temperature - p_.surface_temperature) * shape.phi(xi);
}

double WeinerBoley::yield_stress(double temperature) const {
  if (temperature >= p_.melting_temperature) return 0.0;
  return p_.surface_yield_stress * (p_.melting_temperature - temperature) /
         (p_.melting_temperature - p_.surface_temperature);
}

double WeinerBoley::stress_at(double xi) const {
  if (xi >= 1.0) return 0.0;
  const Shape shape{lambda_, erf_lambda_};
  const double phi = shape.phi(xi);
  const double yield = p_.surface_yield_stress * (1.0 - phi);
  if (xi >= zones_.tensile_start) return yield;
  if (xi <= zones_.compressive_end) return -yield;
  const double B = 2.0 * biaxial_modulus_ * strain_log_coefficient_;
  return elastic_offset_ - B * std::log(xi / zones_.tensile_start) - thermal_stress_scale_ * phi;
}

double WeinerBoley::stress(double x, double t) const {
  if (x < 0.0) throw InputError(fmt::format("Weiner-Boley stress: x = {:.6g} m is outside the body", x));
  if (t <= 0.0) return 0.0;
  return stress_at(x / front_position(t));
}

double WeinerBoley::surface_stress(double t) const { return t > 0.0 ? stress_at(0.0) : 0.0; }

double WeinerBoley::in_plane_strain_rate(double t) const {
  if (t <= 0.0) throw InputError(fmt::format("Weiner-Boley strain rate: t = {:.6g} s must be > 0", t));
  return strain_log_coefficient_ / t;
}

WeinerBoleyProfile WeinerBoley::sample_profile(double t, double depth, int points) const {
  if (!(t > 0.0)) throw InputError(fmt::format("Weiner-Boley profile: time {:.6g} s must be > 0", t));
  if (!(depth > 0.0)) throw InputError(fmt::format("Weiner-Boley profile: depth {:.6g} m must be > 0", depth));
  if (points < 2) throw InputError(fmt::format("Weiner-Boley profile: points = {} must be >= 2", points));
  WeinerBoleyProfile profile;
  const auto n = static_cast<std::size_t>(points);
  profile.x.resize(n);
  profile.temperature.resize(n);
  profile.stress.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = depth * static_cast<double>(i) / static_cast<double>(n - 1);
    profile.x[i] = x;
    profile.temperature[i] = temperature(x, t);
    profile.stress[i] = stress(x, t);
  }
  return profile;
}

}  // namespace meniscus
