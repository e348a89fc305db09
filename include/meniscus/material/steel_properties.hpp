// SPDX-License-Identifier: MIT
// Temperature- and composition-dependent properties of plain-carbon steel, and the generated property tables.
//
// Every property is data: these functions are the defaults of docs/materials.md ("Steel properties"), sampled
// into Table1D by resolve_steel_tables, and a deck replaces any of them with its own table.
//   §5.1 conductivity, Harste 1989 [R]: k = f_α k_α + f_γ k_γ + f_δ k_δ + f_l k_l
//   §5.2 enthalpy [S]: EN 1993-1-2 c(T) integrated up to 900 °C, then phase-weighted H_γ, H_δ, H_l with
//        L_f = 271 kJ/kg [R] and L_γδ = 15 kJ/kg [S]; J/kg relative to 20 °C
//   §5.3 Young's modulus [R, LOW]: E = 968 − 2.33T + 1.9e-3T² − 5.18e-7T³ GPa for 800 °C ≤ T ≤ T_sol, linear to
//        210 GPa at 20 °C below, frozen above T_sol; ν = 0.3
//   §5.4 density, Harste / Jablonka et al. 1991 [R]: ρ = Σ f_i ρ_i; TLE = (ρ(T_ref)/ρ(min(T, T_sol)))^(1/3) − 1
// Temperatures in °C, %C in wt%.
#pragma once
#include <string>
#include <string_view>

#include "meniscus/material/material_config.hpp"
#include "meniscus/material/phase_fractions.hpp"

namespace meniscus {

inline constexpr double steel_latent_heat = 271e3;          ///< J/kg, L_f (CON1D default) [R]
inline constexpr double steel_delta_gamma_heat = 15e3;      ///< J/kg, L_γδ (pure iron) [S]
inline constexpr double steel_density_default = 7400.0;     ///< kg/m³, constant density of CON2D/Koric [R]
inline constexpr double steel_poisson_ratio = 0.3;          ///< − [R], the paper's Table I
inline constexpr double steel_minimum_modulus = 5e9;        ///< Pa; floor on the cubic E(T), which reaches 0 near 1500 °C [S]

double steel_conductivity(double temperature, double carbon, const PhaseFractions& f);  ///< W/(m K)
double eurocode_enthalpy(double temperature);  ///< J/kg rel. 20 °C, EN 1993-1-2 c(T) integrated (T ≤ 900 °C)
double steel_enthalpy(double temperature, double liquidus, const PhaseFractions& f);     ///< J/kg rel. 20 °C
double steel_density(double temperature, double carbon, const PhaseFractions& f);        ///< kg/m³
double steel_youngs_modulus(double temperature, double solidus);                         ///< Pa

/// Thermal linear expansion TLE(T) relative to `reference` (°C), both clamped to ≤ T_sol (§5.4).
double steel_thermal_strain(double temperature, double reference, const PhaseModel& m);

/// Known grades (steel_grades.cpp): each sets the model to steel and a composition (C, Mn, Si, P, S);
/// "paper_0.27C" also sets the paper's T_liq 1500.7 °C, T_sol 1411.79 °C, ρ 7400 kg/m³ and L_f 271 kJ/kg. The
/// other grades leave solidus and liquidus to the composition. Returns false (and changes nothing) for an
/// unknown name.
bool apply_steel_grade(std::string_view grade, MaterialConfig& m);
/// The names apply_steel_grade knows, comma-separated (for messages and docs).
std::string steel_grade_names();

/// Fills every EMPTY table of m.thermal, m.elastic and m.steel.ferrite_fraction from the defaults (and a
/// zero density or latent heat with the defaults above); tables the user gave are kept. The tables are uniform
/// with a spacing of about 1 °C, anchored so that T_sol and T_liq are grid points, from 0 to 2000 °C. A user
/// liquid_fraction table drives the phase split used for the other generated tables.
/// Throws InputError (naming the material) when solidus/liquidus are missing or inconsistent.
void resolve_steel_tables(MaterialConfig& m);

}  // namespace meniscus
