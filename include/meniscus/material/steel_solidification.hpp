// SPDX-License-Identifier: MIT
// Liquidus and solidus of a plain-carbon steel from its composition, after Won & Thomas (2001), "Simple model of
// microsegregation during solidification of steels", Metall. Mater. Trans. A 32A:1755–1767.
//
// Liquidus (their eq. for the first solid, linear in the composition, wt%, °C):
//   T_liq = T_pure − Σ_i m_i C_0,i,        T_pure = 1536 °C,  m = 78 (C), 7.6 (Si), 4.9 (Mn), 34.4 (P), 38 (S)
// Solidus: the interface temperature T(f_s) = T_pure − Σ m_i C_L,i(f_s) at f_s = 1, with the liquid enrichment of
// the Clyne–Kurz model extended for back-diffusion, coarsening and columnar dendrites:
//   C_L = C_0 [1 + f_s (β k − 1)]^((1 − k)/(β k − 1)),
//   β = 2α⁺ (1 − exp(−1/α⁺)) − exp(−1/(2α⁺)),   α⁺ = 2 (α + α_c),  α = 4 D_s t_f / λ²,  α_c = 0.1
//   t_f = (T_liq − T_sol)/C_R (local solidification time),  D_s = D_0 exp(−Q/RT) at T_sol
//   λ (µm) = (169.1 − 720.9 C) C_R^−0.4935 (C ≤ 0.15),  143.9 C_R^−0.3616 C^(0.5501 − 1.996 C) (C > 0.15)
// with the partition coefficient k and D_s of δ-ferrite while the solid is δ, of austenite once the interface
// falls below the local Ar4 temperature of the δ at the interface, T_Ar4 = 1392 − Σ n_i k_δ,i C_L,i
// (n = −1122 (C), 60 (Si), −12 (Mn), 140 (P), 160 (S)). Below it the δ share of the solid falls as
// ((T − T_Ar4,0)/(T_Ar4 − T_Ar4,0))² towards the Ar4 of the first δ to form, T_Ar4,0 = 1392 − Σ n_i k_δ,i C_0,i,
// and C_L is the share-weighted mean of the δ and austenite enrichments. Primary austenite (C_L,C ≥ 0.53 % in
// austenite, or T_liq below the first δ's Ar4) uses the austenite terms throughout. β = 1 is the lever rule, β → 0 Scheil's equation. T_sol is the fixed point
// T = T(f_s = 1; t_f(T), D_s(T)), found by bisection.
//
// The paper's 0.27 %C steel (0.27 C, 1.52 Mn, 0.34 Si, 0.015 P, 0.012 S as guessed for it) gives T_liq = 1503.9 °C
// against the paper's 1500.7 °C; docs/materials.md gives the solidus it gives, and the `paper_0.27C` preset keeps
// the paper's own values.
#pragma once

namespace meniscus {

/// Plain-carbon steel composition, wt%.
struct SteelComposition {
  double carbon = 0.27;
  double manganese = 1.52;
  double silicon = 0.34;
  double phosphorus = 0.015;
  double sulfur = 0.012;
};

inline constexpr double won_thomas_default_cooling_rate = 10.0;  ///< °C/s, C_R of the solidus (mold-surface order)

/// T_liq, °C.
double won_thomas_liquidus(const SteelComposition& c);

/// T_sol, °C, at a cooling rate C_R (°C/s, > 0) through the mushy zone.
double won_thomas_solidus(const SteelComposition& c, double cooling_rate = won_thomas_default_cooling_rate);

/// The interface temperature T(f_s), °C, for a given local solidification time t_f (s), secondary arm spacing
/// λ (m) and the temperature at which the solid diffusivities are evaluated (°C): the model's inner function.
/// `beta_override` > 0 replaces β for every element (1 = lever rule), for tests.
double won_thomas_interface_temperature(const SteelComposition& c, double solid_fraction, double solidification_time,
                                        double arm_spacing, double diffusion_temperature, double beta_override = 0.0);

/// Secondary dendrite arm spacing λ, m, at cooling rate C_R (°C/s).
double won_thomas_arm_spacing(double carbon, double cooling_rate);

}  // namespace meniscus
