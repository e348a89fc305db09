// SPDX-License-Identifier: MIT
// J2 elastic–perfectly-plastic material with temperature-dependent E, ν, yield stress and thermal strain.
//
//   σ* from the total form (elastic_trial.hpp); f = σ̄* − σ_Y(T).
//   f ≤ 0: elastic.  f > 0: radial return (Simo & Hughes 1998, Box 3.1, with zero hardening)
//     Δλ = (σ̄* − σ_Y)/(3μ),  s = (σ_Y/σ̄*) s*,  ε_p += Δλ (3/2) s*/σ̄*,  ε̄_p += Δλ.
// Used for the paper's Weiner–Boley verification (σ_Y falls linearly from 20 MPa at 1000 °C to 0.03 MPa at
// the solidus, §5.1 of the paper) and as the generic deck material `model = "elastic_plastic"`.
#pragma once
#include <algorithm>

#include "meniscus/core/table.hpp"
#include "meniscus/material/material_config.hpp"
#include "meniscus/material/elastic_trial.hpp"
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
  /// Inline (below): it runs once per point per step, and as a call in another translation unit it kept the
  /// element loop from overlapping neighbouring cells and returned its 80-byte response through memory.
  static PointResponse update(const Params& p, const State& old, const PointInput& in, State& next);
  static void make_stress_free(const Params& p, const Voigt6& strain, double temperature, State& s);
  /// Consistent tangent of the update that took `old` to `next` under `in` with response `r` (tangent.hpp):
  /// elastic, or 2μθ(I_dev − n⊗n) + K 1⊗1 with θ = σ_Y/σ̄* after a return. Implicit path only.
  static void tangent(const Params& p, const State& old, const PointInput& in, const State& next,
                      const PointResponse& r, Tangent6& d);
  static double equivalent_plastic_strain(const State& s) { return s.equivalent_plastic_strain; }
  static int active_law(const State& s) { return static_cast<int>(s.law); }
};

inline PointResponse ElasticPlastic::update(const Params& p, const State& old, const PointInput& in, State& next) {
  const double t = in.temperature;
  const ElasticModuli g = elastic_moduli(p.youngs_modulus(t), p.poisson_ratio(t));
  PointResponse r;
  r.bulk_modulus = g.bulk;
  r.shear_modulus = g.shear;
  next = old;
  // (i) elastic predictor in total form
  const TrialStress trial = trial_stress(g, in.strain, p.thermal_strain(t), old.plastic_strain);
  const double yield = std::max(p.yield_stress(t), 0.0);
  if (!(trial.equivalent > yield)) {  // also catches NaN input, below
    next.law = ActiveLaw::elastic;
    r.stress = scaled_stress(trial, 1.0);
    r.converged = trial.equivalent == trial.equivalent && trial.mean == trial.mean;
    if (!r.converged) r.stress = voigt_zero;
    return r;
  }
  // (ii) radial return to the yield surface
  const double dlambda = (trial.equivalent - yield) / (3.0 * g.shear);
  const double inv_equivalent = 1.0 / trial.equivalent;  // independent of the division above: they overlap
  const double ratio = yield * inv_equivalent;
  const double flow = 1.5 * dlambda * inv_equivalent;  // Δε_p = flow · s*
  for (int i = 0; i < 6; ++i) next.plastic_strain[i] = old.plastic_strain[i] + flow * trial.deviator[i];
  next.equivalent_plastic_strain = old.equivalent_plastic_strain + dlambda;
  next.law = ActiveLaw::plastic;
  r.stress = scaled_stress(trial, ratio);
  r.dissipation = yield * dlambda;  // σ:Δε_p = ratio s*:flow s* = σ_Y Δλ
  return r;
}

static_assert(MaterialLaw<ElasticPlastic>);

}  // namespace meniscus
