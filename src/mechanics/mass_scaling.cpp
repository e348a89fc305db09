// SPDX-License-Identifier: MIT
#include "meniscus/mechanics/mass_scaling.hpp"

#include <algorithm>
#include <cmath>

namespace meniscus {

void compute_scaled_masses(Model& m, double target_dt, double f, double b1) {
  const double damping = std::sqrt(1.0 + b1 * b1) - b1;
  const double factor = target_dt / (2.0 * f * damping);
  const std::uint8_t* gathered = m.gathered_nodes.empty() ? nullptr : m.gathered_nodes.data();
  for (Block& b : m.blocks) {
    const ElementGeometry& g = b.geometry;
    const int n = g.nodes;
    const std::uint8_t* gathered_cell = m.gathered_cells.empty() ? nullptr : m.gathered_cells.data() + b.first_cell;
    double w[8];
    for (int c = 0; c < g.cells; ++c) {
      const double lam = b.lame_lambda[c], mu = b.lame_mu[c];
      const double omega2_rho = lam * g.stab_vol[c] + mu * g.stab_dev[c] +
                                b.hourglass_stiffness * (lam + 2.0 * mu) * g.stab_hourglass[c];
      const double rho = target_dt > 0.0 ? std::max(b.density, omega2_rho * factor * factor) : b.density;
      b.scaled_density[c] = rho;
      for (int a = 0; a < n; ++a) w[a] = rho * g.lumped_weight[static_cast<std::size_t>(c) * n + a];
      deposit_cell<1>(n, &b.cells_to_nodes[static_cast<std::size_t>(c) * n], w, 1, m.mass.data(), 1,
                      gathered_cell && gathered_cell[c], gathered,
                      m.corner.data() + (static_cast<std::size_t>(b.first_cell) + c) * n);
    }
  }
}

void conserve_momentum(Model& m) {
  if (!m.reference_velocity.empty()) {
    // Added mass arrives moving with the reference motion: the momentum of v − v_ref is conserved.
    for (int i = 0; i < m.num_nodes; ++i) {
      const double ratio = m.mass_previous[i] / m.mass[i];
      for (int d = 0; d < 3; ++d) {
        const std::size_t k = static_cast<std::size_t>(i) * 3 + d;
        m.v[k] = m.reference_velocity[k] + (m.v[k] - m.reference_velocity[k]) * ratio;
      }
    }
    return;
  }
  for (int i = 0; i < m.num_nodes; ++i) {
    const double ratio = m.mass_previous[i] / m.mass[i];
    for (int d = 0; d < 3; ++d) m.v[static_cast<std::size_t>(i) * 3 + d] *= ratio;
  }
}

void update_mean_velocity(Model& m, double t) {
  if (m.t_at_last_pass >= 0.0 && t > m.t_at_last_pass) {
    m.mean_velocity.resize(m.u.size());
    const double r = 1.0 / (t - m.t_at_last_pass);
    for (std::size_t k = 0; k < m.u.size(); ++k) m.mean_velocity[k] = (m.u[k] - m.u_at_last_pass[k]) * r;
  }
  m.u_at_last_pass = m.u;
  m.t_at_last_pass = t;
}

}  // namespace meniscus
