// SPDX-License-Identifier: MIT
// Von Mises and principal stresses (equations in the header).
#include "meniscus/mechanics/stress_measures.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace meniscus {

double von_mises_stress(const double* s) {
  const double a = s[0] - s[1], b = s[1] - s[2], c = s[2] - s[0];
  return std::sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
}

std::array<double, 3> principal_stresses(const double* s) {
  const double xx = s[0], yy = s[1], zz = s[2], yz = s[3], xz = s[4], xy = s[5];
  const double off = yz * yz + xz * xz + xy * xy;
  std::array<double, 3> e;
  const double q = (xx + yy + zz) / 3.0;
  const double p2 = (xx - q) * (xx - q) + (yy - q) * (yy - q) + (zz - q) * (zz - q) + 2.0 * off;
  if (off == 0.0 || p2 == 0.0) {
    e = {xx, yy, zz};
  } else {
    const double p = std::sqrt(p2 / 6.0);
    const double bxx = (xx - q) / p, byy = (yy - q) / p, bzz = (zz - q) / p;
    const double byz = yz / p, bxz = xz / p, bxy = xy / p;
    const double det = bxx * (byy * bzz - byz * byz) - bxy * (bxy * bzz - byz * bxz) + bxz * (bxy * byz - byy * bxz);
    const double phi = std::acos(std::clamp(0.5 * det, -1.0, 1.0)) / 3.0;
    e[0] = q + 2.0 * p * std::cos(phi);
    e[2] = q + 2.0 * p * std::cos(phi + 2.0 * std::numbers::pi / 3.0);
    e[1] = 3.0 * q - e[0] - e[2];
  }
  std::sort(e.begin(), e.end(), [](double a, double b) { return a > b; });
  return e;
}

void stress_measures(std::span<const double> voigt, std::vector<double>& von_mises,
                     std::array<std::vector<double>, 3>& principal) {
  const std::size_t n = voigt.size() / 6;
  von_mises.resize(n);
  for (auto& p : principal) p.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    const double* s = &voigt[c * 6];
    von_mises[c] = von_mises_stress(s);
    const std::array<double, 3> e = principal_stresses(s);
    for (int k = 0; k < 3; ++k) principal[k][c] = e[k];
  }
}

}  // namespace meniscus
