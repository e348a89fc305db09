// SPDX-License-Identifier: MIT
// Steel property functions and tables (docs/materials.md; equations in the header).
#include "meniscus/material/steel_properties.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "meniscus/core/error.hpp"

namespace meniscus {
namespace {

constexpr double table_start = 0.0;     // °C
constexpr double table_end = 2000.0;    // °C (pour temperatures are ≈ 1550 °C; tables hold their end values)
constexpr double table_spacing = 1.0;   // °C, target

// EN 1993-1-2 specific heat antiderivatives, J/kg (T in °C)
double en_g1(double t) { return 425.0 * t + 0.773 / 2.0 * t * t - 1.69e-3 / 3.0 * t * t * t + 2.22e-6 / 4.0 * t * t * t * t; }
double en_g2(double t) { return 666.0 * t - 13002.0 * std::log(738.0 - t); }
double en_g3(double t) { return 545.0 * t + 17820.0 * std::log(t - 731.0); }

double gamma_enthalpy(double t) {
  return eurocode_enthalpy(900.0) + 623.0 * (t - 900.0) + 0.015 * (t * t - 900.0 * 900.0);
}
double delta_enthalpy(double t) {
  return gamma_enthalpy(1394.0) + steel_delta_gamma_heat + 397.0 * (t - 1394.0) + 0.125 * (t * t - 1394.0 * 1394.0);
}

double modulus_cubic_gpa(double t) { return 968.0 - 2.33 * t + 1.9e-3 * t * t - 5.18e-7 * t * t * t; }

std::string who(const MaterialConfig& m) {
  std::string s = m.where.file.empty() ? std::string() : m.where.str() + ": ";
  return s + "material '" + m.name + "'";
}

}  // namespace

double steel_conductivity(double t, double carbon, const PhaseFractions& f) {
  const double a1 = 0.425 - 4.385e-4 * t;
  const double a2 = 0.209 + 1.09e-3 * t;
  const double carbon_factor = carbon > 0.0 ? 1.0 - a1 * std::pow(carbon, a2) : 1.0;
  const double k_alpha = (80.91 - 9.9269e-2 * t + 4.613e-5 * t * t) * carbon_factor;
  const double k_gamma = 21.6 + 8.35e-3 * t;
  const double k_delta = (20.14 + 9.313e-3 * t) * carbon_factor;
  const double k_liquid = 39.0;
  return f.alpha * k_alpha + f.gamma * k_gamma + f.delta * k_delta + f.liquid * k_liquid;
}

double eurocode_enthalpy(double t) {
  if (t <= 600.0) return en_g1(t) - en_g1(20.0);
  const double h600 = en_g1(600.0) - en_g1(20.0);
  if (t <= 735.0) return h600 + en_g2(t) - en_g2(600.0);
  const double h735 = h600 + en_g2(735.0) - en_g2(600.0);
  return h735 + en_g3(t) - en_g3(735.0);
}

double steel_enthalpy(double t, double liquidus, const PhaseFractions& f) {
  if (t <= 900.0) return eurocode_enthalpy(t);
  const double h_liquid = delta_enthalpy(liquidus) + steel_latent_heat + 824.0 * (t - liquidus);
  return (f.gamma + f.alpha) * gamma_enthalpy(t) + f.delta * delta_enthalpy(t) + f.liquid * h_liquid;
}

double steel_density(double t, double c, const PhaseFractions& f) {
  const double carbon_alpha_gamma = 100.0 / ((100.0 - c) * std::pow(1.0 + 0.008 * c, 3));
  const double carbon_delta = 100.0 / ((100.0 - c) * std::pow(1.0 + 0.013 * c, 3));
  const double rho_alpha = (7881.0 - 0.324 * t - 3e-5 * t * t) * carbon_alpha_gamma;
  const double rho_delta = (8011.0 - 0.47 * t) * carbon_delta;
  const double rho_gamma = (8106.0 - 0.51 * t) * carbon_alpha_gamma;
  const double rho_liquid = 7100.0 - 73.0 * c - (0.8 - 0.09 * c) * (t - 1550.0);
  return f.alpha * rho_alpha + f.delta * rho_delta + f.gamma * rho_gamma + f.liquid * rho_liquid;
}

double steel_youngs_modulus(double t, double solidus) {
  t = std::min(t, solidus);  // frozen above the solidus (§5.3)
  double e_gpa;
  if (t >= 800.0) {
    e_gpa = modulus_cubic_gpa(t);
  } else if (t > 20.0) {
    const double w = (t - 20.0) / (800.0 - 20.0);
    e_gpa = 210.0 + w * (modulus_cubic_gpa(800.0) - 210.0);
  } else {
    e_gpa = 210.0;
  }
  return std::max(e_gpa * 1e9, steel_minimum_modulus);
}

double steel_thermal_strain(double t, double reference, const PhaseModel& m) {
  const double ts = std::min(t, m.solidus);
  const double tr = std::min(reference, m.solidus);
  const double rho_t = steel_density(ts, m.carbon, steel_phase_fractions(m, ts));
  const double rho_ref = steel_density(tr, m.carbon, steel_phase_fractions(m, tr));
  return std::cbrt(rho_ref / rho_t) - 1.0;
}

void resolve_steel_tables(MaterialConfig& m) {
  const double ts = m.thermal.solidus;
  const double tl = m.thermal.liquidus;
  if (!(ts > 0.0) || !(tl > ts))
    throw InputError(who(m) + ": steel needs solidus < liquidus (°C), got solidus = " + std::to_string(ts) +
                     ", liquidus = " + std::to_string(tl) + " (set them or use a grade)");
  if (!(m.steel.carbon >= 0.0) || m.steel.carbon > 2.0)
    throw InputError(who(m) + ": steel.carbon must be in [0, 2] wt%, got " + std::to_string(m.steel.carbon));
  const PhaseModel model{m.steel.carbon, tl, ts, 10.0};
  const double reference = m.steel.reference_temperature < -1e29 ? ts : m.steel.reference_temperature;
  const Table1D user_liquid = m.thermal.liquid_fraction;  // a copy: the table below may be filled from the model
  auto fractions = [&](double t) {
    if (user_liquid.empty()) return steel_phase_fractions(model, t);
    return split_solid(t, 1.0 - user_liquid(t), model);
  };

  // A uniform grid with T_sol and T_liq on nodes: spacing (T_liq − T_sol)/round((T_liq − T_sol)/1 °C).
  const double mushy_cells = std::max(1.0, std::round((tl - ts) / table_spacing));
  const double dx = (tl - ts) / mushy_cells;
  const double x0 = ts - std::floor((ts - table_start) / dx) * dx;
  const double cells = std::ceil((table_end - x0) / dx);
  const double x1 = x0 + cells * dx;
  const auto n = static_cast<std::size_t>(cells) + 1;
  auto sample = [&](auto&& f) { return Table1D::sample(f, x0, x1, n); };

  const double carbon = m.steel.carbon;
  if (m.thermal.density <= 0.0) m.thermal.density = steel_density_default;
  if (m.thermal.latent_heat <= 0.0) m.thermal.latent_heat = steel_latent_heat;
  if (m.thermal.liquid_fraction.empty()) m.thermal.liquid_fraction = sample([&](double t) { return fractions(t).liquid; });
  if (m.thermal.conductivity.empty())
    m.thermal.conductivity = sample([&](double t) { return steel_conductivity(t, carbon, fractions(t)); });
  if (m.thermal.enthalpy.empty())
    m.thermal.enthalpy = sample([&](double t) { return steel_enthalpy(t, tl, fractions(t)); });
  if (m.elastic.youngs_modulus.empty())
    m.elastic.youngs_modulus = sample([&](double t) { return steel_youngs_modulus(t, ts); });
  if (m.elastic.poisson_ratio.empty()) m.elastic.poisson_ratio = Table1D(steel_poisson_ratio);
  if (m.elastic.thermal_strain.empty())
    m.elastic.thermal_strain = sample([&](double t) { return steel_thermal_strain(t, reference, model); });
  if (m.steel.ferrite_fraction.empty())
    m.steel.ferrite_fraction = sample([&](double t) { return ferrite_share_of_solid(t, model); });
}

}  // namespace meniscus
