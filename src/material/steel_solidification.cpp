// SPDX-License-Identifier: MIT
// Won & Thomas (2001) liquidus and microsegregation solidus (equations in the header). The element data are
// their Table I: equilibrium partition coefficients δ/liquid and γ/liquid, liquidus slopes m, Ar4 slopes n and
// solid diffusivities D = D_0 exp(−Q/RT) (D_0 in cm²/s, Q converted from cal/mol at 4.184 J/cal).
#include "meniscus/material/steel_solidification.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace meniscus {
namespace {

constexpr double pure_iron_liquidus = 1536.0;  // °C, T_pure of the relation
constexpr double pure_iron_ar4 = 1392.0;       // °C
constexpr double coarsening_alpha = 0.1;       // α_c
constexpr double gas_constant = 8.314;         // J/(mol K)

struct Element {
  double k_delta, k_gamma;  // partition coefficients
  double m, n;              // °C per wt%: liquidus slope, Ar4 slope
  double d0_delta, q_delta, d0_gamma, q_gamma;  // cm²/s, J/mol
};

// C, Si, Mn, P, S
constexpr std::array<Element, 5> elements{{
    {0.19, 0.34, 78.0, -1122.0, 0.0127, 19450 * 4.184, 0.0761, 32160 * 4.184},
    {0.77, 0.52, 7.6, 60.0, 8.0, 59500 * 4.184, 0.3, 60100 * 4.184},
    {0.76, 0.78, 4.9, -12.0, 0.76, 53640 * 4.184, 0.055, 59600 * 4.184},
    {0.23, 0.13, 34.4, 140.0, 2.9, 55000 * 4.184, 0.01, 43700 * 4.184},
    {0.05, 0.035, 38.0, 160.0, 4.56, 51300 * 4.184, 2.4, 53400 * 4.184},
}};

std::array<double, 5> amounts(const SteelComposition& c) {
  return {c.carbon, c.silicon, c.manganese, c.phosphorus, c.sulfur};
}

/// Back-diffusion parameter β of one element in one phase.
double back_diffusion(double d0_cm2, double q, double t_f, double arm_spacing, double temperature) {
  const double d = d0_cm2 * 1e-4 * std::exp(-q / (gas_constant * (temperature + 273.15)));  // m²/s
  const double alpha = 4.0 * d * t_f / (arm_spacing * arm_spacing);
  const double a = 2.0 * (alpha + coarsening_alpha);
  return 2.0 * a * (1.0 - std::exp(-1.0 / a)) - std::exp(-1.0 / (2.0 * a));
}

/// Liquid enrichment C_L / C_0 at f_s.
double enrichment(double k, double beta, double fs) {
  const double bk = beta * k;
  return std::pow(1.0 + fs * (bk - 1.0), (1.0 - k) / (bk - 1.0));
}

}  // namespace

double won_thomas_liquidus(const SteelComposition& c) {
  const auto x = amounts(c);
  double drop = 0.0;
  for (std::size_t i = 0; i < elements.size(); ++i) drop += elements[i].m * x[i];
  return pure_iron_liquidus - drop;
}

double won_thomas_arm_spacing(double carbon, double cooling_rate) {
  const double microns = carbon <= 0.15 ? (169.1 - 720.9 * carbon) * std::pow(cooling_rate, -0.4935)
                                        : 143.9 * std::pow(cooling_rate, -0.3616) * std::pow(carbon, 0.5501 - 1.996 * carbon);
  return microns * 1e-6;
}

double won_thomas_interface_temperature(const SteelComposition& c, double fs, double t_f, double arm_spacing,
                                        double diffusion_temperature, double beta_override) {
  const auto x = amounts(c);
  double t_delta = pure_iron_liquidus, t_gamma = pure_iron_liquidus;  // interface T from each enrichment
  double ar4_local = pure_iron_ar4, ar4_first = pure_iron_ar4;
  std::array<double, 5> cl_delta{}, cl_gamma{};
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const Element& e = elements[i];
    const double b_delta = beta_override > 0.0 ? beta_override
                                               : back_diffusion(e.d0_delta, e.q_delta, t_f, arm_spacing, diffusion_temperature);
    const double b_gamma = beta_override > 0.0 ? beta_override
                                               : back_diffusion(e.d0_gamma, e.q_gamma, t_f, arm_spacing, diffusion_temperature);
    cl_delta[i] = x[i] * enrichment(e.k_delta, b_delta, fs);
    cl_gamma[i] = x[i] * enrichment(e.k_gamma, b_gamma, fs);
    t_delta -= e.m * cl_delta[i];
    t_gamma -= e.m * cl_gamma[i];
    ar4_local -= e.n * e.k_delta * cl_delta[i];
    ar4_first -= e.n * e.k_delta * x[i];
  }
  const bool primary_austenite = cl_gamma[0] >= 0.53 || won_thomas_liquidus(c) < ar4_first;
  if (primary_austenite) return t_gamma;
  if (t_delta > ar4_local) return t_delta;  // δ solidification
  // δ → γ at the interface: the δ share of the solid falls quadratically towards the first δ's Ar4.
  const double r = ar4_local > ar4_first ? std::max(0.0, (t_delta - ar4_first) / (ar4_local - ar4_first)) : 0.0;
  const double share = std::min(1.0, r * r);
  double t = pure_iron_liquidus;
  for (std::size_t i = 0; i < elements.size(); ++i)
    t -= elements[i].m * (share * cl_delta[i] + (1.0 - share) * cl_gamma[i]);
  return t;
}

double won_thomas_solidus(const SteelComposition& c, double cooling_rate) {
  if (!(cooling_rate > 0.0)) throw std::invalid_argument("won_thomas_solidus: the cooling rate must be > 0");
  const double t_liq = won_thomas_liquidus(c);
  const double lambda = won_thomas_arm_spacing(c.carbon, cooling_rate);
  // g(T) = T(f_s = 1; t_f(T), D_s(T)) − T: negative at T_liq (no time to diffuse), positive far below.
  auto g = [&](double t) {
    return won_thomas_interface_temperature(c, 1.0, (t_liq - t) / cooling_rate, lambda, t) - t;
  };
  double hi = t_liq, lo = t_liq - 1000.0;
  if (g(hi) >= 0.0) return t_liq;  // no solute: a pure metal freezes at one temperature
  if (g(lo) <= 0.0) throw std::invalid_argument("won_thomas_solidus: composition outside the model's range");
  for (int k = 0; k < 200 && hi - lo > 1e-9; ++k) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace meniscus
