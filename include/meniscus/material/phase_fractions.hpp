// SPDX-License-Identifier: MIT
// Phase fractions (liquid, δ, γ, α) of a plain-carbon steel: the calibrated pseudo-binary model "PB".
//
// Our pseudo-binary model PB (docs/materials.md, a substitute for the CON2D phase model of Li & Thomas 2004, which
// we could not read): the metastable Fe–C lines (δ-liquidus 1538 °C → (0.53 %C, 1495 °C); peritectic
// 1495 °C with δ 0.09, γ 0.17 %C; A4 from 1394 °C at 0 %C; A3 = 912 − 240.26 %C; A1 = 727 °C; α holds 0.0218 %C)
// shifted so that the binary liquidus falls on the given T_liq; the solid fraction is linear between T_sol and
// T_liq, so both temperatures are hit exactly by construction.
//   f_s = clip((T_liq − T)/(T_liq − T_sol)),  T′ = T − (T_liq − T_liq,binary(%C))
//   φ_δ(T′): lever rule between the shifted A4 lines, 1 above 1495 °C, blended linearly over [1485, 1495] in T′
//   φ_α(T):  lever rule between A3 and A1 (unshifted), ramped to 1 over 10 °C below A1 (pearlite counted as α)
//   f_δ = f_s φ_δ,  f_γ = f_s (1 − φ_δ)(1 − φ_α),  f_α = f_s (1 − φ_δ) φ_α,  f_l = 1 − f_s.
#pragma once

namespace meniscus {

struct PhaseFractions {
  double liquid = 0.0;  ///< −
  double delta = 0.0;   ///< δ-ferrite, −
  double gamma = 0.0;   ///< austenite, −
  double alpha = 0.0;   ///< α-ferrite + pearlite, −
};

/// Inputs of the PB model.
struct PhaseModel {
  double carbon = 0.27;       ///< wt%
  double liquidus = 1500.7;   ///< °C
  double solidus = 1411.79;   ///< °C
  double blend_width = 10.0;  ///< °C, width w of the blended δ step at the shifted peritectic
};

/// Liquidus of the binary diagram (δ-liquidus for %C < 0.53; the γ-liquidus is never needed, §4.1 step 3).
double binary_liquidus(double carbon);

/// δ share of the solid φ_δ(T) and α share of the austenite φ_α(T).
double delta_share_of_solid(double temperature, const PhaseModel& m);
double alpha_share_of_austenite(double temperature, double carbon);

/// Splits a given solid fraction into δ, γ, α (used with a user's tabulated liquid fraction).
PhaseFractions split_solid(double temperature, double solid_fraction, const PhaseModel& m);

/// (δ + α) share of the solid: what decides between Zhu's δ law and Kozlowski III (§2, "which law applies").
double ferrite_share_of_solid(double temperature, const PhaseModel& m);

PhaseFractions steel_phase_fractions(const PhaseModel& m, double temperature);

/// Model PB for %C with given T_liq and T_sol (°C).
inline PhaseFractions steel_phase_fractions(double temperature, double carbon, double liquidus, double solidus) {
  return steel_phase_fractions(PhaseModel{carbon, liquidus, solidus, 10.0}, temperature);
}

}  // namespace meniscus
