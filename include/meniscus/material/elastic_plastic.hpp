// SPDX-License-Identifier: MIT
// J2 elastic–perfectly-plastic material with temperature-dependent E, ν, yield stress and thermal strain.
//
//   σ* from the total form (elastic_trial.hpp); f = σ̄* − σ_Y(T).
//   f ≤ 0: elastic.  f > 0: radial return (Simo & Hughes 1998, Box 3.1, with zero hardening)
//     Δλ = (σ̄* − σ_Y)/(3μ),  s = (σ_Y/σ̄*) s*,  ε_p += Δλ (3/2) s*/σ̄*,  ε̄_p += Δλ.
// Used for the paper's Weiner–Boley verification (σ_Y falls linearly from 20 MPa at 1000 °C to 0.03 MPa at
// the solidus, §5.1 of the paper) and as the generic deck material `model = "elastic_plastic"`.
#pragma once
#include "meniscus/core/table.hpp"
#include "meniscus/input/deck.hpp"
#include "meniscus/material/material_point.hpp"

namespace meniscus {

struct ElasticPlastic {
  struct Params {
    Table1D youngs_modulus;  ///< Pa vs °C
    Table1D poisson_ratio;   ///< − vs °C
    Table1D thermal_strain;  ///< − vs °C
    Table1D yield_stress;    ///< Pa vs °C
  };
  struct State {
    Voigt6 plastic_strain;             ///< −, tensor shear components; includes −ε_th of the stress-free state
    double equivalent_plastic_strain;  ///< −, accumulated Δλ
    ActiveLaw law;                     ///< elastic or plastic in the last update
  };

  /// Takes E, ν, ε_th from m.elastic and σ_Y from m.yield_stress. E and σ_Y are required (InputError naming the
  /// material otherwise); ν defaults to 0.3 and ε_th to 0.
  static Params make_params(const MaterialConfig& m);
  static PointResponse update(const Params& p, const State& old, const PointInput& in, State& next);
  static void make_stress_free(const Params& p, const Voigt6& strain, double temperature, State& s);
  static double equivalent_plastic_strain(const State& s) { return s.equivalent_plastic_strain; }
  static int active_law(const State& s) { return static_cast<int>(s.law); }
};

}  // namespace meniscus
