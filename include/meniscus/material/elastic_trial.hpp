// SPDX-License-Identifier: MIT
// Isotropic elasticity in total form and the elastic predictor shared by the inelastic models.
//
//   μ = E/(2(1+ν)),  K = E/(3(1−2ν))
//   ε_el* = ε_{n+1} − ε_th(T_{n+1}) I − ε_ie,n,   σ* = K tr(ε_el*) I + 2μ dev(ε_el*)        (Koric & Thomas 2006)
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

/// The trial state: deviator s*, mean stress tr(σ*)/3, von Mises σ̄* = sqrt(3/2 s*:s*) and sign(det s*).
struct TrialStress {
  Voigt6 deviator{};           ///< Pa
  double mean = 0.0;           ///< Pa
  double equivalent = 0.0;     ///< Pa
  double determinant_sign = 1.0;  ///< sign(det s*), +1 for det s* = 0 (the signed equivalent quantities)
};

inline TrialStress trial_stress(const ElasticModuli& g, const Voigt6& strain, double thermal_strain,
                                const Voigt6& inelastic_strain) {
  // s* = 2μ dev(ε − ε_ie): the deviator, its norm and the sign of its determinant do not involve ε_th or the
  // moduli (2μ > 0 scales det by (2μ)³), so they are formed from the strains alone and do not wait for the
  // table lookup of E and ε_th; only the scaling by 2μ and the mean stress do.
  // Written in scalars: an array filled by a vector subtraction and then patched element-wise is read back
  // through a failed store-to-load forwarding (docs/performance.md).
  const double e0 = strain[0] - inelastic_strain[0];
  const double e1 = strain[1] - inelastic_strain[1];
  const double e2 = strain[2] - inelastic_strain[2];
  const double tr = e0 + e1 + e2;
  const double third = tr * (1.0 / 3.0);
  const Voigt6 d = {e0 - third, e1 - third, e2 - third, strain[3] - inelastic_strain[3],
                    strain[4] - inelastic_strain[4], strain[5] - inelastic_strain[5]};
  const double two_mu = 2.0 * g.shear;
  TrialStress t;
  t.mean = g.bulk * (tr - 3.0 * thermal_strain);
  for (int i = 0; i < 6; ++i) t.deviator[i] = two_mu * d[i];
  t.equivalent = two_mu * std::sqrt(1.5 * ddot(d, d));
  t.determinant_sign = determinant(d) >= 0.0 ? 1.0 : -1.0;
  return t;
}

/// σ = ratio · s* + mean I.
inline Voigt6 scaled_stress(const TrialStress& t, double ratio) {
  // element by element in one pass (see trial_stress: no patching of a vector-filled array)
  return {ratio * t.deviator[0] + t.mean, ratio * t.deviator[1] + t.mean, ratio * t.deviator[2] + t.mean,
          ratio * t.deviator[3],          ratio * t.deviator[4],          ratio * t.deviator[5]};
}

}  // namespace meniscus
