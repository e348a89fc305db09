// SPDX-License-Identifier: MIT
#include "meniscus/mechanics/external_loads.hpp"

namespace meniscus {

void add_pressure_loads(Model& m, double t) {
  for (const PressureLoad& p : m.pressures) {
    const double pv = p.value(t);
    for (std::size_t i = 0; i < p.nodes.size(); ++i) {
      double* f = node3(m.f, p.nodes[i]);
      const double* an = &p.area_normal[i * 3];
      for (int d = 0; d < m.dim; ++d) f[d] -= pv * an[d];
    }
  }
}

}  // namespace meniscus
