// SPDX-License-Identifier: MIT
// Solidifying plain-carbon steel: Kozlowski III (austenite), Zhu's δ law (ferrite), J2 liquid/mushy model.
//
// Phase-switching rule (Li & Thomas 2004, Metall. Mater. Trans. B 35B:1151 [R]; Koric, Hibbeler & Thomas 2009
// §4.1–4.2 [P]; tags as in docs/materials.md):
//   T ≥ T_sol                              → liquid: J2 with σ_Y = 0.01 MPa, ε̃ reset to 0 (no memory on re-solidifying)
//   T < creep cut-off                      → elastic (both laws are fitted above ≈ 950 °C; Zhu's n is singular at 108 °C)
//   (δ + α) share of the solid > 10 %      → Zhu's δ-ferrite law
//   otherwise                              → Kozlowski III
// Integration (§3.1–3.3): total-form elastic predictor at T_{n+1} with ε_th = TLE(min(T, T_sol)) I; signed trial
// stress σ̃* = sign(det s*) σ̄*; the scalar backward-Euler equation solved by bounded Newton for Δε̃; then
//   σ̃ = σ̃* − 3μΔε̃,  σ = (σ̃/σ̃*) s* + (tr σ*/3) I,  ε_ie += Δε̃ (3/2) s*/σ̃*,  ε̃ += Δε̃.
// The signed equivalent quantities make tension and compression symmetric and let load reversal flow backwards.
#pragma once
#include "meniscus/core/table.hpp"
#include "meniscus/material/material_config.hpp"
#include "meniscus/material/material_point.hpp"
#include "meniscus/material/uniform_columns.hpp"

namespace meniscus {

struct Steel {
  struct Params {
    double carbon = 0.27;                  ///< wt%
    double solidus = 1411.79;              ///< °C, the liquid/solid law switch and the thermal-strain freeze
    double liquid_yield_stress = 0.01e6;   ///< Pa
    double ferrite_switch = 0.10;          ///< − share of (δ + α) in the solid above which the δ law acts
    double creep_cutoff = 600.0;           ///< °C; below, the point is elastic [S]
    double kozlowski_log_fc = 0.0;         ///< ln f_C(%C), f_C in MPa^−f3/s
    double zhu_fdc = 0.0;                  ///< MPa, f_δc(%C)
    Table1D youngs_modulus;                ///< Pa vs °C
    Table1D poisson_ratio;                 ///< − vs °C
    Table1D thermal_strain;                ///< − vs °C (read at min(T, T_sol))
    Table1D ferrite_fraction;              ///< (δ + α) share of the solid vs °C
    // Derived once in make_params, so that an update spends no search, division or transcendental on them:
    UniformColumns<3> columns;             ///< {E, thermal strain, ferrite share} when the three share a uniform grid
    double thermal_strain_at_solidus = 0.0;  ///< − , the frozen value above T_sol
    bool constant_poisson = false;         ///< ν is one number: K = E·bulk_per_E, μ = E·shear_per_E
    double bulk_per_e = 0.0;               ///< 1/(3(1−2ν))
    double shear_per_e = 0.0;              ///< 1/(2(1+ν))
  };
  struct State {
    Voigt6 inelastic_strain;    ///< ε_ie, −; includes −ε_th of the stress-free state
    double equivalent_strain;   ///< ε̃, signed equivalent inelastic strain (the hardening variable), −
    ActiveLaw law;              ///< law of the last update
    // Kozlowski's |ε̃|^f2 at a reference ε̃_r (KozlowskiStrainPower in kozlowski.hpp): a pure function of ε̃_r, so
    // it stays valid whatever later sets ε̃; zeros (State{}) mean none. f2_r is a float in law's padding.
    float reference_f2;             ///< f2_r, −
    double reference_inv_strain;    ///< 1/|ε̃_r|
    double reference_log_strain;    ///< ln|ε̃_r|
    double reference_power;         ///< |ε̃_r|^f2_r
  };

  /// From a steel MaterialConfig; empty tables are generated from the defaults (resolve_steel_tables).
  static Params make_params(const MaterialConfig& m);
  static PointResponse update(const Params& p, const State& old, const PointInput& in, State& next);
  static void make_stress_free(const Params& p, const Voigt6& strain, double temperature, State& s);
  /// Consistent tangent of the update that took `old` to `next` under `in` with response `r` (tangent.hpp): the
  /// liquid's radial return, or the creep laws' return with 3μ dΔ/dσ̃* = 3μ/(3μ + S′). Implicit path only.
  static void tangent(const Params& p, const State& old, const PointInput& in, const State& next,
                      const PointResponse& r, Tangent6& d);
  static double equivalent_plastic_strain(const State& s) { return s.equivalent_strain < 0 ? -s.equivalent_strain : s.equivalent_strain; }
  static int active_law(const State& s) { return static_cast<int>(s.law); }

  /// The law the switching rule picks at temperature T (°C), for a step with inelastic flow.
  static ActiveLaw select_law(const Params& p, double temperature);
  /// The same, with the (δ + α) share of the solid at T already looked up.
  static ActiveLaw select_law(const Params& p, double temperature, double ferrite_share) {
    if (temperature >= p.solidus) return ActiveLaw::liquid;
    if (temperature < p.creep_cutoff) return ActiveLaw::elastic;
    return ferrite_share > p.ferrite_switch ? ActiveLaw::delta_ferrite : ActiveLaw::kozlowski;
  }
};

static_assert(MaterialLaw<Steel>);

}  // namespace meniscus
