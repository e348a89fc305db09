// SPDX-License-Identifier: MIT
#include "meniscus/mechanics/external_loads.hpp"

namespace meniscus {

void add_pressure_loads(Model& m, double t) {
  for (const PressureLoad& p : m.pressures) {
    const double p_all = p.value(t);
    for (std::size_t i = 0; i < p.nodes.size(); ++i) {
      double* f = node3(m.f, p.nodes[i]);
      // With local time each node is at its own depth (a table holds its first value before t_in).
      const double pv = p.local_time.active ? p.value(t - p.local_time.entry_time(node3(m.x, p.nodes[i])[2])) : p_all;
      const double* an = &p.area_normal[i * 3];
      for (int d = 0; d < m.dim; ++d) f[d] -= pv * an[d];
    }
  }
}

}  // namespace meniscus
