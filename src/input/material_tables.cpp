// SPDX-License-Identifier: MIT
// Enthalpy, liquid fraction and thermal strain tables from scalar deck data (equations in material_tables.hpp).
#include "meniscus/input/material_tables.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace meniscus {

Table1D enthalpy_from_specific_heat(const Table1D& cp, double latent_heat, double solidus, double liquidus,
                                    double t_lo, double t_hi, int subdivisions) {
  if (!(t_lo < solidus && solidus < liquidus && liquidus < t_hi && t_lo < 0.0 && 0.0 < t_hi))
    throw std::invalid_argument("enthalpy_from_specific_heat: need t_lo < solidus < liquidus < t_hi, t_lo < 0 < t_hi");
  // Break points: where cp or f_l changes slope, the ends, and 0 °C (the origin of H).
  std::vector<double> breaks{t_lo, 0.0, solidus, liquidus, t_hi};
  for (double x : cp.x())
    if (x > t_lo && x < t_hi) breaks.push_back(x);
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());

  // Nodes: break points, plus interior points where cp varies (∫cp is quadratic there).
  std::vector<double> T{breaks.front()};
  for (std::size_t i = 1; i < breaks.size(); ++i) {
    const double a = breaks[i - 1], b = breaks[i];
    const bool cp_varies = cp(a) != cp(b);
    const bool mushy = a >= solidus && b <= liquidus;  // keep the mushy interval one linear segment
    const int n = cp_varies && !mushy ? std::max(subdivisions, 1) : 1;
    for (int k = 1; k < n; ++k) T.push_back(a + (b - a) * static_cast<double>(k) / static_cast<double>(n));
    T.push_back(b);
  }

  // Sensible part by the trapezoid rule (exact: cp is linear on every segment), then the latent part.
  std::vector<double> H(T.size(), 0.0);
  for (std::size_t i = 1; i < T.size(); ++i) H[i] = H[i - 1] + 0.5 * (cp(T[i - 1]) + cp(T[i])) * (T[i] - T[i - 1]);
  const Table1D fl = linear_liquid_fraction(solidus, liquidus);
  for (std::size_t i = 0; i < T.size(); ++i) H[i] += latent_heat * fl(T[i]);
  const double h0 = H[static_cast<std::size_t>(std::find(T.begin(), T.end(), 0.0) - T.begin())];
  for (double& h : H) h -= h0;
  return Table1D(std::move(T), std::move(H));
}

Table1D linear_liquid_fraction(double solidus, double liquidus) {
  return Table1D({solidus, liquidus}, {0.0, 1.0});
}

Table1D thermal_strain_from_expansion(double expansion, double reference_temperature, double solidus,
                                      double t_lo) {
  if (!(t_lo < solidus)) throw std::invalid_argument("thermal_strain_from_expansion: need t_lo < solidus");
  return Table1D({t_lo, solidus},
                 {expansion * (t_lo - reference_temperature), expansion * (solidus - reference_temperature)});
}

}  // namespace meniscus
