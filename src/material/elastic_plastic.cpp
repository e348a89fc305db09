// SPDX-License-Identifier: MIT
// J2 elastic–perfectly-plastic radial return (equations in the header).
#include "meniscus/material/elastic_plastic.hpp"

#include <algorithm>
#include <string>

#include "meniscus/core/error.hpp"
#include "meniscus/material/elastic_trial.hpp"

namespace meniscus {

ElasticPlastic::Params ElasticPlastic::make_params(const MaterialConfig& m) {
  const std::string who = (m.where.file.empty() ? std::string() : m.where.str() + ": ") + "material '" + m.name + "'";
  if (m.elastic.youngs_modulus.empty()) throw InputError(who + ": elastic_plastic needs youngs_modulus");
  if (m.yield_stress.empty()) throw InputError(who + ": elastic_plastic needs yield_stress");
  if (!(m.elastic.youngs_modulus.min_value() > 0.0)) throw InputError(who + ": youngs_modulus must be > 0");
  if (m.yield_stress.min_value() < 0.0) throw InputError(who + ": yield_stress must be ≥ 0");
  Params p;
  p.youngs_modulus = m.elastic.youngs_modulus;
  p.poisson_ratio = m.elastic.poisson_ratio.empty() ? Table1D(0.3) : m.elastic.poisson_ratio;
  if (!(p.poisson_ratio.min_value() > -1.0) || !(p.poisson_ratio.max_value() < 0.5))
    throw InputError(who + ": poisson_ratio must lie in (−1, 0.5)");
  p.thermal_strain = m.elastic.thermal_strain.empty() ? Table1D(0.0) : m.elastic.thermal_strain;
  p.yield_stress = m.yield_stress;
  return p;
}

PointResponse ElasticPlastic::update(const Params& p, const State& old, const PointInput& in, State& next) {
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
  const double ratio = yield / trial.equivalent;
  const double flow = 1.5 * dlambda / trial.equivalent;  // Δε_p = flow · s*
  for (int i = 0; i < 6; ++i) next.plastic_strain[i] = old.plastic_strain[i] + flow * trial.deviator[i];
  next.equivalent_plastic_strain = old.equivalent_plastic_strain + dlambda;
  next.law = ActiveLaw::plastic;
  r.stress = scaled_stress(trial, ratio);
  r.dissipation = yield * dlambda;  // σ:Δε_p = ratio s*:flow s* = σ_Y Δλ
  return r;
}

void ElasticPlastic::make_stress_free(const Params& p, const Voigt6& strain, double temperature, State& s) {
  const double eth = p.thermal_strain(temperature);
  s.plastic_strain = strain;
  for (int i = 0; i < 3; ++i) s.plastic_strain[i] -= eth;
}

}  // namespace meniscus
