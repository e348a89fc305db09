// SPDX-License-Identifier: MIT
#include "meniscus/mechanics/mass_scaling.hpp"

#include <algorithm>
#include <cmath>

namespace meniscus {

void compute_scaled_masses(Model& m, double target_dt, double f, double b1) {
  const double damping = std::sqrt(1.0 + b1 * b1) - b1;
  const double factor = target_dt / (2.0 * f * damping);
  m.mass_previous.swap(m.mass);
  std::fill(m.mass.begin(), m.mass.end(), 0.0);
  for (Block& b : m.blocks) {
    const ElementGeometry& g = b.geometry;
    const int n = g.nodes;
    for (int c = 0; c < g.cells; ++c) {
      const double lam = b.lame_lambda[c], mu = b.lame_mu[c];
      const double omega2_rho = lam * g.stab_vol[c] + mu * g.stab_dev[c] +
                                b.hourglass_stiffness * (lam + 2.0 * mu) * g.stab_hourglass[c];
      const double rho = target_dt > 0.0 ? std::max(b.density, omega2_rho * factor * factor) : b.density;
      b.scaled_density[c] = rho;
      for (int a = 0; a < n; ++a)
        m.corner[(static_cast<std::size_t>(b.first_cell) + c) * n + a] = rho * g.lumped_weight[static_cast<std::size_t>(c) * n + a];
    }
  }
}

void conserve_momentum(Model& m) {
  for (int i = 0; i < m.num_nodes; ++i) {
    const double ratio = m.mass_previous[i] / m.mass[i];
    for (int d = 0; d < 3; ++d) m.v[static_cast<std::size_t>(i) * 3 + d] *= ratio;
  }
}

}  // namespace meniscus
