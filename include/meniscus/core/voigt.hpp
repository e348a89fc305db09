// SPDX-License-Identifier: MIT
// Symmetric second-order tensors in Voigt storage.
//
// Order: xx yy zz yz xz xy (the order of the HDF5 `stress` dataset). Shear entries are TENSOR components
// (ε_xy, not γ_xy = 2ε_xy), so σ:ε = Σ_i w_i σ_i ε_i with w = (1,1,1,2,2,2).
#pragma once
#include <array>
#include <cmath>

namespace meniscus {

using Voigt6 = std::array<double, 6>;

inline constexpr Voigt6 voigt_zero{0, 0, 0, 0, 0, 0};

inline double trace(const Voigt6& a) { return a[0] + a[1] + a[2]; }

/// Deviatoric part s = a − tr(a)/3 I.
inline Voigt6 deviator(const Voigt6& a) {
  const double p = trace(a) / 3.0;
  return {a[0] - p, a[1] - p, a[2] - p, a[3], a[4], a[5]};
}

/// Full contraction a:b with the shear entries counted twice.
inline double ddot(const Voigt6& a, const Voigt6& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + 2.0 * (a[3] * b[3] + a[4] * b[4] + a[5] * b[5]);
}

/// von Mises equivalent of a stress: sqrt(3/2 s:s).
inline double von_mises(const Voigt6& sigma) {
  const Voigt6 s = deviator(sigma);
  return std::sqrt(1.5 * ddot(s, s));
}

/// Determinant of the symmetric tensor (used for the sign of signed equivalent quantities).
inline double determinant(const Voigt6& a) {
  // | xx xy xz |
  // | xy yy yz |
  // | xz yz zz |
  return a[0] * (a[1] * a[2] - a[3] * a[3]) - a[5] * (a[5] * a[2] - a[3] * a[4]) + a[4] * (a[5] * a[3] - a[1] * a[4]);
}

}  // namespace meniscus
