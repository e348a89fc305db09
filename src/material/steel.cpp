// SPDX-License-Identifier: MIT
// The steel material point (equations and switching rule in the header).
#include "meniscus/material/steel.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "meniscus/core/error.hpp"

#include "meniscus/material/elastic_trial.hpp"
#include "meniscus/material/kozlowski.hpp"
#include "meniscus/material/steel_properties.hpp"
#include "meniscus/material/zhu_delta_ferrite.hpp"

namespace meniscus {

Steel::Params Steel::make_params(const MaterialConfig& config) {
  MaterialConfig m = config;  // tables the user did not give come from the specification
  resolve_steel_tables(m);
  const std::string who = (m.where.file.empty() ? std::string() : m.where.str() + ": ") + "material '" + m.name + "'";
  if (!(m.steel.liquid_yield_stress >= 0.0)) throw InputError(who + ": liquid_yield_stress must be ≥ 0");
  if (!(m.steel.ferrite_switch >= 0.0 && m.steel.ferrite_switch <= 1.0))
    throw InputError(who + ": ferrite_switch must lie in [0, 1]");
  if (!(m.elastic.youngs_modulus.min_value() > 0.0)) throw InputError(who + ": youngs_modulus must be > 0");
  if (!(m.elastic.poisson_ratio.min_value() > -1.0) || !(m.elastic.poisson_ratio.max_value() < 0.5))
    throw InputError(who + ": poisson_ratio must lie in (−1, 0.5)");
  Params p;
  p.carbon = m.steel.carbon;
  p.solidus = m.thermal.solidus;
  p.liquid_yield_stress = m.steel.liquid_yield_stress;
  p.ferrite_switch = m.steel.ferrite_switch;
  p.kozlowski_log_fc = std::log(kozlowski_fc(p.carbon));
  p.zhu_fdc = zhu_fdc(p.carbon);
  p.youngs_modulus = m.elastic.youngs_modulus;
  p.poisson_ratio = m.elastic.poisson_ratio;
  p.thermal_strain = m.elastic.thermal_strain;
  p.ferrite_fraction = m.steel.ferrite_fraction;
  p.columns = UniformColumns<3>::fuse({&p.youngs_modulus, &p.thermal_strain, &p.ferrite_fraction});
  p.thermal_strain_at_solidus = p.thermal_strain(p.solidus);
  p.constant_poisson = p.poisson_ratio.is_constant();
  if (p.constant_poisson) {
    const double nu = p.poisson_ratio.y().front();
    p.bulk_per_e = 1.0 / (3.0 * (1.0 - 2.0 * nu));
    p.shear_per_e = 1.0 / (2.0 * (1.0 + nu));
  }
  return p;
}

ActiveLaw Steel::select_law(const Params& p, double t) {
  return t >= p.solidus ? ActiveLaw::liquid : select_law(p, t, p.ferrite_fraction(t));
}

PointResponse Steel::update(const Params& p, const State& old, const PointInput& in, State& next) {
  PointResponse r;
  next = old;
  const double t = in.temperature;
  double finite_check = t + in.dt;
  for (double e : in.strain) finite_check += e;
  if (!std::isfinite(finite_check)) {  // never turn bad input into NaN stress: report it
    r.converged = false;
    return r;
  }
  // (1) elastic constants at T_{n+1}; (2) thermal strain frozen above the solidus; (4) the law. The fused
  // table reads all three at once (the generated tables); user tables on other grids go through Table1D.
  double e_t, eth, ferrite;
  if (!p.columns.empty()) {
    const auto v = p.columns(t);
    e_t = v[0];
    eth = t < p.solidus ? v[1] : p.thermal_strain_at_solidus;
    ferrite = v[2];
  } else {
    e_t = p.youngs_modulus(t);
    eth = t < p.solidus ? p.thermal_strain(t) : p.thermal_strain_at_solidus;
    ferrite = t < p.solidus ? p.ferrite_fraction(t) : 0.0;
  }
  const ElasticModuli g = p.constant_poisson ? ElasticModuli{e_t * p.bulk_per_e, e_t * p.shear_per_e}
                                             : elastic_moduli(e_t, p.poisson_ratio(t));
  r.bulk_modulus = g.bulk;
  r.shear_modulus = g.shear;
  // (3) trial stress
  const TrialStress trial = trial_stress(g, in.strain, eth, old.inelastic_strain);
  const double three_mu = 3.0 * g.shear;
  const ActiveLaw law = select_law(p, t, ferrite);
  next.law = law;
  if (law == ActiveLaw::liquid) {
    // near-zero-strength J2 with radial return; the hardening variable forgets the solid history
    next.equivalent_strain = 0.0;
    const double yield = p.liquid_yield_stress;
    if (!(trial.equivalent > yield)) {
      r.stress = scaled_stress(trial, 1.0);
      return r;
    }
    const double dlambda = (trial.equivalent - yield) / three_mu;
    const double flow = 1.5 * dlambda / trial.equivalent;
    for (int i = 0; i < 6; ++i) next.inelastic_strain[i] = old.inelastic_strain[i] + flow * trial.deviator[i];
    r.stress = scaled_stress(trial, yield / trial.equivalent);
    r.dissipation = yield * dlambda;
    return r;
  }
  if (law == ActiveLaw::elastic || trial.equivalent == 0.0 || !(in.dt > 0.0)) {
    // no flow direction (σ̄* = 0) or no time: nothing flows
    r.stress = scaled_stress(trial, 1.0);
    return r;
  }

  // (5) signed trial stress and the scalar backward-Euler solve, in MPa
  const double signed_trial = trial.determinant_sign * trial.equivalent;  // Pa
  CreepIncrement inc;
  if (law == ActiveLaw::kozlowski) {
    // the back stress h(ε̃_n) = sign(ε̃_n) f1 |ε̃_n|^f2 from the reference in the history (no exp/log per step)
    const KozlowskiCoefficients c = kozlowski_coefficients_log_fc(t, p.kozlowski_log_fc);
    const double eps = old.equivalent_strain;
    double h_old = 0.0;
    if (eps != 0.0) {
      KozlowskiStrainPower ref{old.reference_inv_strain, old.reference_log_strain, old.reference_power,
                               double(old.reference_f2)};
      const float f2_stored = static_cast<float>(c.f2);
      double power;
      if (kozlowski_strain_power(c, Pow1p(c.f2), std::abs(eps), double(f2_stored), ref, power)) {
        next.reference_f2 = f2_stored;
        next.reference_inv_strain = ref.inv_abs_strain;
        next.reference_log_strain = ref.log_abs_strain;
        next.reference_power = ref.power;
      }
      h_old = std::copysign(c.f1 * power, eps);
    }
    inc = kozlowski_increment(c, 1e-6 * signed_trial, eps, h_old, 1e-6 * three_mu, in.dt);
  } else {
    inc = zhu_increment(zhu_coefficients(t, p.zhu_fdc), 1e-6 * signed_trial, old.equivalent_strain, 1e-6 * three_mu,
                        in.dt);
  }
  r.iterations = inc.iterations;
  r.converged = inc.converged;

  // (6) update: radial return along s*, pressure unchanged
  const double d = inc.increment;
  const double d_over_trial = d / signed_trial;
  const double ratio = 1.0 - three_mu * d_over_trial;  // σ̃/σ̃*; may be negative after a strong reversal
  const double flow = 1.5 * d_over_trial;             // Δε_ie = flow · s*
  Voigt6 dep;
  for (int i = 0; i < 6; ++i) {
    dep[i] = flow * trial.deviator[i];
    next.inelastic_strain[i] = old.inelastic_strain[i] + dep[i];
  }
  next.equivalent_strain = old.equivalent_strain + d;
  r.stress = scaled_stress(trial, ratio);
  r.dissipation = ddot(r.stress, dep);
  return r;
}

void Steel::make_stress_free(const Params& p, const Voigt6& strain, double temperature, State& s) {
  const double eth = temperature < p.solidus ? p.thermal_strain(temperature) : p.thermal_strain_at_solidus;
  s.inelastic_strain = strain;
  for (int i = 0; i < 3; ++i) s.inelastic_strain[i] -= eth;
  // The solver also resets skipped (fully liquid) cells this way: they forget the solid history, as the liquid
  // law does, and report the law that holds there (the `active_law` output field).
  if (temperature >= p.solidus) s.equivalent_strain = 0.0;
  s.law = select_law(p, temperature);
}

}  // namespace meniscus
