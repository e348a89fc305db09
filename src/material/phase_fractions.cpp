// SPDX-License-Identifier: MIT
// Model PB of docs/materials.md (see the header for the equations).
#include "meniscus/material/phase_fractions.hpp"

#include <algorithm>

namespace meniscus {
namespace {

constexpr double pure_iron_melting = 1538.0;  // °C
constexpr double peritectic = 1495.0;         // °C
constexpr double peritectic_liquid_c = 0.53;  // %C
constexpr double peritectic_delta_c = 0.09;   // %C
constexpr double peritectic_gamma_c = 0.17;   // %C
constexpr double a4_pure_iron = 1394.0;       // °C
constexpr double a3_pure_iron = 912.0;        // °C
constexpr double a1 = 727.0;                  // °C
constexpr double eutectoid_c = 0.77;          // %C
constexpr double alpha_c = 0.0218;            // %C
constexpr double pearlite_ramp = 10.0;        // °C below A1 to reach φ_α = 1

double clip01(double x) { return std::clamp(x, 0.0, 1.0); }

/// Lever rule of δ against γ between the A4 lines, in the shifted temperature T′ < 1495.
double delta_lever(double t_shifted, double carbon) {
  const double c_delta = (t_shifted - a4_pure_iron) * peritectic_delta_c / (peritectic - a4_pure_iron);
  const double c_gamma = (t_shifted - a4_pure_iron) * peritectic_gamma_c / (peritectic - a4_pure_iron);
  if (carbon <= c_delta) return 1.0;
  if (carbon >= c_gamma) return 0.0;
  return (c_gamma - carbon) / (c_gamma - c_delta);
}

/// Lever rule of α against γ between A3 and A1 (T ≥ A1).
double alpha_lever(double t, double carbon) {
  const double c_gamma = (a3_pure_iron - t) * eutectoid_c / (a3_pure_iron - a1);  // A3 line, %C of γ at T
  if (carbon >= c_gamma) return 0.0;
  if (carbon <= alpha_c || c_gamma <= alpha_c) return 1.0;
  return clip01((c_gamma - carbon) / (c_gamma - alpha_c));
}

}  // namespace

double binary_liquidus(double carbon) {
  // straight δ-liquidus through (0, 1538) and (0.53, 1495): slope −81.13 °C/%C
  return pure_iron_melting - (pure_iron_melting - peritectic) / peritectic_liquid_c * carbon;
}

double delta_share_of_solid(double temperature, const PhaseModel& m) {
  if (m.carbon >= peritectic_liquid_c) return 0.0;  // primary austenite
  const double shift = m.liquidus - binary_liquidus(m.carbon);
  const double t = temperature - shift;
  if (t >= peritectic) return 1.0;
  const double lever = delta_lever(t, m.carbon);
  if (t <= peritectic - m.blend_width) return lever;
  const double w = (t - (peritectic - m.blend_width)) / m.blend_width;  // 0 → 1 across the blend
  return lever + (1.0 - lever) * w;
}

double alpha_share_of_austenite(double temperature, double carbon) {
  if (temperature >= a1) return alpha_lever(temperature, carbon);
  const double at_a1 = alpha_lever(a1, carbon);
  const double w = std::min((a1 - temperature) / pearlite_ramp, 1.0);
  return at_a1 + (1.0 - at_a1) * w;
}

double ferrite_share_of_solid(double temperature, const PhaseModel& m) {
  const double phi_d = delta_share_of_solid(temperature, m);
  return phi_d + (1.0 - phi_d) * alpha_share_of_austenite(temperature, m.carbon);
}

PhaseFractions split_solid(double temperature, double solid_fraction, const PhaseModel& m) {
  const double fs = clip01(solid_fraction);
  const double phi_d = delta_share_of_solid(temperature, m);
  const double phi_a = alpha_share_of_austenite(temperature, m.carbon);
  PhaseFractions f;
  f.liquid = 1.0 - fs;
  f.delta = fs * phi_d;
  f.gamma = fs * (1.0 - phi_d) * (1.0 - phi_a);
  f.alpha = fs * (1.0 - phi_d) * phi_a;
  return f;
}

PhaseFractions steel_phase_fractions(const PhaseModel& m, double temperature) {
  const double fs = clip01((m.liquidus - temperature) / (m.liquidus - m.solidus));
  return split_solid(temperature, fs, m);
}

}  // namespace meniscus
