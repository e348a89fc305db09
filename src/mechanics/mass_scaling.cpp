// SPDX-License-Identifier: MIT
#include "meniscus/mechanics/mass_scaling.hpp"

#include <algorithm>
#include <cmath>

#include "meniscus/model/stable_step.hpp"

namespace meniscus {

void compute_scaled_masses(Model& m, const NodalSink& masses, double target_dt, double f, double b1) {
  const double factor = target_dt / (2.0 * f * bulk_viscosity_reduction(b1));
  for (Block& b : m.blocks) {
    const ElementGeometry& g = b.geometry;
    const int n = g.nodes;
    double w[8];
    for (int c = 0; c < g.cells; ++c) {
      const double omega2_rho = irons_bound(g, c, b.lame_lambda[c], b.lame_mu[c], b.hourglass_stiffness);
      const double rho = target_dt > 0.0 ? std::max(b.density, omega2_rho * factor * factor) : b.density;
      b.scaled_density[c] = rho;
      const double* weight = g.lumped_weights_of(c);
      for (int a = 0; a < n; ++a) w[a] = rho * weight[a];
      masses.deposit<1>(b.first_cell + c, n, b.nodes_of(c), w, 1);
    }
  }
}

void conserve_momentum(Model& m) {
  if (!m.reference_velocity.empty()) {
    // Added mass arrives moving with the reference motion: the momentum of v − v_ref is conserved.
    for (int i = 0; i < m.num_nodes; ++i) {
      const double ratio = kept_speed_ratio(m.mass_previous[i], m.mass[i]);
      for (int d = 0; d < 3; ++d) {
        const std::size_t k = static_cast<std::size_t>(i) * 3 + d;
        m.v[k] = m.reference_velocity[k] + (m.v[k] - m.reference_velocity[k]) * ratio;
      }
    }
    return;
  }
  for (int i = 0; i < m.num_nodes; ++i) {
    const double ratio = kept_speed_ratio(m.mass_previous[i], m.mass[i]);
    double* v = node3(m.v, i);
    for (int d = 0; d < 3; ++d) v[d] *= ratio;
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
