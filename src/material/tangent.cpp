// SPDX-License-Identifier: MIT
// Consistent tangents of the material updates (equations in material/tangent.hpp, derivation in docs/implicit.md).
#include "meniscus/material/tangent.hpp"

#include <cmath>
#include <limits>

#include "meniscus/material/elastic_plastic.hpp"
#include "meniscus/material/elastic_trial.hpp"
#include "meniscus/material/steel.hpp"

namespace meniscus {

Tangent6 elastic_tangent(double bulk, double shear) {
  return radial_return_tangent(bulk, shear, 1.0, 0.0, voigt_zero);
}

Tangent6 radial_return_tangent(double bulk, double shear, double ratio, double beta, const Voigt6& deviator) {
  Tangent6 d{};
  const double two_mu_rho = 2.0 * shear * ratio;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d[i * 6 + j] = bulk + two_mu_rho * ((i == j ? 1.0 : 0.0) - 1.0 / 3.0);
  for (int i = 3; i < 6; ++i) d[i * 6 + i] = 0.5 * two_mu_rho;  // σ_ij = 2μρ ε_ij = μρ γ_ij
  const double norm2 = ddot(deviator, deviator);  // s:s, shear counted twice
  if (beta != 0.0 && norm2 > 0.0) {
    // 2μβ n⊗n with n the tensor components of s/|s|: σ_I gets n_I (n:ε) = n_I Σ_J n_J γ_J
    const double c = 2.0 * shear * beta / norm2;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) d[i * 6 + j] -= c * deviator[i] * deviator[j];
  }
  return d;
}

double kozlowski_flow_slope(const KozlowskiCoefficients& c, double eps_new, double increment, double dt) {
  const double a = std::abs(increment);
  const double abs_e = std::abs(eps_new);
  // h(ε) = sign(ε) f1 |ε|^f2 is odd, so h′ = f1 f2 |ε|^(f2−1) is even: the mirrored and the signed forms agree
  const double hardening =
      abs_e > 0.0 ? c.f1 * c.f2 * std::exp((c.f2 - 1.0) * std::log(abs_e)) : std::numeric_limits<double>::infinity();
  const double rate_stress = std::exp((std::log(a) - c.log_A - std::log(dt)) * c.inv_f3);  // (a/(A Δt))^(1/f3)
  return hardening + c.inv_f3 * rate_stress / a;
}

double zhu_flow_slope(const ZhuCoefficients& c, double eps_new, double increment, double dt) {
  const double a = std::abs(increment);
  // mirrored so that the unknown is a = |Δ| ≥ 0: ε̃ enters as sign(Δ) ε̃_{n+1}
  const double e = increment > 0.0 ? eps_new : -eps_new;
  const double base = 1.0 + 1000.0 * std::abs(e);
  const double strength = zhu_strength(c, e);
  const double d_strength = std::copysign(1000.0 * c.m * strength / base, e);
  const double rate_part = std::exp((std::log(a) - std::log(0.1 * dt)) * c.inv_n);  // (a/(0.1 Δt))^(1/n)
  return d_strength * rate_part + strength * c.inv_n * rate_part / a;
}

std::array<double, 16> plane_block(const Tangent6& d) {
  constexpr int k[4] = {0, 1, 2, 5};
  std::array<double, 16> b{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) b[i * 4 + j] = d[k[i] * 6 + k[j]];
  return b;
}

void ElasticPlastic::tangent(const Params& p, const State& old, const PointInput& in, const State& next,
                             const PointResponse& r, Tangent6& d) {
  if (next.law != ActiveLaw::plastic) {
    d = elastic_tangent(r.bulk_modulus, r.shear_modulus);
    return;
  }
  // the trial deviator of the update (ε_th only shifts the pressure, which this does not need)
  const TrialStress trial = trial_stress({r.bulk_modulus, r.shear_modulus}, in.strain, 0.0, old.plastic_strain);
  const double ratio = std::max(p.yield_stress(in.temperature), 0.0) / trial.equivalent;
  d = radial_return_tangent(r.bulk_modulus, r.shear_modulus, ratio, ratio, trial.deviator);
}

void Steel::tangent(const Params& p, const State& old, const PointInput& in, const State& next,
                    const PointResponse& r, Tangent6& d) {
  const double bulk = r.bulk_modulus, shear = r.shear_modulus;
  const TrialStress trial = trial_stress({bulk, shear}, in.strain, 0.0, old.inelastic_strain);
  if (next.law == ActiveLaw::liquid) {
    if (!(trial.equivalent > p.liquid_yield_stress)) {
      d = elastic_tangent(bulk, shear);
      return;
    }
    const double ratio = p.liquid_yield_stress / trial.equivalent;
    d = radial_return_tangent(bulk, shear, ratio, ratio, trial.deviator);
    return;
  }
  const double increment = next.equivalent_strain - old.equivalent_strain;
  if (next.law == ActiveLaw::elastic || trial.equivalent == 0.0 || !(in.dt > 0.0) || increment == 0.0) {
    d = elastic_tangent(bulk, shear);
    return;
  }
  // the creep laws: ρ = 1 − 3μΔ/σ̃* as in the update, β = 3μ/(3μ + S′) − (1 − ρ), S′ in MPa like the local solve
  const double signed_trial = trial.determinant_sign * trial.equivalent;
  const double three_mu = 3.0 * shear;
  const double ratio = 1.0 - three_mu * (increment / signed_trial);
  const double slope = next.law == ActiveLaw::kozlowski
                           ? kozlowski_flow_slope(kozlowski_coefficients_log_fc(in.temperature, p.kozlowski_log_fc),
                                                  next.equivalent_strain, increment, in.dt)
                           : zhu_flow_slope(zhu_coefficients(in.temperature, p.zhu_fdc), next.equivalent_strain,
                                            increment, in.dt);
  const double three_mu_mpa = 1e-6 * three_mu;
  const double beta = three_mu_mpa / (three_mu_mpa + slope) - (1.0 - ratio);  // 1/∞ = 0: no flow sensitivity
  d = radial_return_tangent(bulk, shear, ratio, beta, trial.deviator);
}

}  // namespace meniscus
