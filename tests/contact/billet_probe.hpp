// SPDX-License-Identifier: MIT
// Billet diagnostics from the model arrays: shell thickness along a line of nodes, the perimeter profile, the
// resultant of the ferrostatic load. Shared by the short billet test and the billet run tool.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "meniscus/contact/mold_contact.hpp"
#include "meniscus/model/model.hpp"

namespace meniscus::test {

/// Nodes whose reference coordinate `axis` is 0 (a symmetry plane), sorted by the other coordinate, descending.
inline std::vector<int> symmetry_line(const Model& m, int axis) {
  std::vector<int> nodes;
  for (int i = 0; i < m.num_nodes; ++i)
    if (std::abs(m.x[static_cast<std::size_t>(i) * 3 + axis]) < 1e-12) nodes.push_back(i);
  const int other = 1 - axis;
  std::sort(nodes.begin(), nodes.end(), [&](int p, int q) { return m.x[p * 3 + other] > m.x[q * 3 + other]; });
  return nodes;
}

/// Depth below the surface (first node of `line`) where T first reaches `isotherm`, linear between nodes, m.
inline double isotherm_depth(const Model& m, const std::vector<int>& line, double isotherm) {
  auto pos = [&](int n) { return std::hypot(m.x[n * 3], m.x[n * 3 + 1]); };
  const double s0 = pos(line.front());
  if (m.T[line.front()] >= isotherm) return 0.0;
  for (std::size_t k = 1; k < line.size(); ++k) {
    const double ta = m.T[line[k - 1]], tb = m.T[line[k]];
    if (tb >= isotherm) {
      const double w = (isotherm - ta) / (tb - ta);
      return s0 - (pos(line[k - 1]) + w * (pos(line[k]) - pos(line[k - 1])));
    }
  }
  return s0 - pos(line.back());
}

/// Resultant of the pressure loads at time t (N/m in 2D): Σ −p ∫N n dA.
inline std::array<double, 3> pressure_resultant(const Model& m, double t) {
  std::array<double, 3> r{};
  for (const PressureLoad& p : m.pressures) {
    const double pv = p.value(t);
    for (std::size_t i = 0; i < p.nodes.size(); ++i)
      for (int d = 0; d < 3; ++d) r[d] -= pv * p.area_normal[i * 3 + d];
  }
  return r;
}

}  // namespace meniscus::test
