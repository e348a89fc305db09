// SPDX-License-Identifier: MIT
// Isotropic elasticity in total form and the elastic predictor shared by the inelastic models.
//
//   μ = E/(2(1+ν)),  K = E/(3(1−2ν))
//   ε_el* = ε_{n+1} − ε_th(T_{n+1}) I − ε_ie,n,   σ* = K tr(ε_el*) I + 2μ dev(ε_el*)        (steel-properties.md §3.1)
// Stress comes from the stored inelastic strain, not from an increment, so a change of E(T) alone never creates
// a spurious stress (CON2D writes σ = D(T)(ε − ε_th − ε_ie)).
#pragma once
#include <cmath>

#include "meniscus/core/voigt.hpp"

namespace meniscus {

struct ElasticModuli {
  double bulk = 0.0;   ///< K, Pa
  double shear = 0.0;  ///< μ, Pa
};

inline ElasticModuli elastic_moduli(double youngs_modulus, double poisson_ratio) {
  const double a = 1.0 - 2.0 * poisson_ratio;
  const double b = 1.0 + poisson_ratio;
  const double e_over_ab = youngs_modulus / (a * b);  // one division for both moduli
  return {e_over_ab * b * (1.0 / 3.0), e_over_ab * a * 0.5};
}

/// The trial state: deviator s*, mean stress tr(σ*)/3 and von Mises σ̄* = sqrt(3/2 s*:s*).
struct TrialStress {
  Voigt6 deviator{};        ///< Pa
  double mean = 0.0;        ///< Pa
  double equivalent = 0.0;  ///< Pa
};

inline TrialStress trial_stress(const ElasticModuli& g, const Voigt6& strain, double thermal_strain,
                                const Voigt6& inelastic_strain) {
  Voigt6 e;
  for (int i = 0; i < 6; ++i) e[i] = strain[i] - inelastic_strain[i];
  for (int i = 0; i < 3; ++i) e[i] -= thermal_strain;
  TrialStress t;
  const double tr = e[0] + e[1] + e[2];
  t.mean = g.bulk * tr;
  const double two_mu = 2.0 * g.shear;
  for (int i = 0; i < 6; ++i) t.deviator[i] = two_mu * e[i];
  const double two_mu_mean = two_mu * tr * (1.0 / 3.0);
  for (int i = 0; i < 3; ++i) t.deviator[i] -= two_mu_mean;
  t.equivalent = std::sqrt(1.5 * ddot(t.deviator, t.deviator));
  return t;
}

/// σ = ratio · s* + mean I.
inline Voigt6 scaled_stress(const TrialStress& t, double ratio) {
  Voigt6 s;
  for (int i = 0; i < 6; ++i) s[i] = ratio * t.deviator[i];
  for (int i = 0; i < 3; ++i) s[i] += t.mean;
  return s;
}

}  // namespace meniscus
