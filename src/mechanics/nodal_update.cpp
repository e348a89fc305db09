// SPDX-License-Identifier: MIT
#include "meniscus/mechanics/nodal_update.hpp"

#include "meniscus/mechanics/constraints.hpp"

namespace meniscus {

double kick_and_drift(Model& m, double dt_prev, double dt) {
  const double h = 0.5 * (dt_prev + dt);
  double* v = m.v.data();
  double* u = m.u.data();
  const double* a = m.a.data();
  const double* mass = m.mass.data();
  const std::uint8_t* owned = m.node_owned.data();
  // With time.reference_motion = "mold" the kinetic energy of the unsteady motion: v less its mean over the last
  // mass-scaling interval, or less the mold-carried velocity until there is one.
  const double* vr = !m.mean_velocity.empty()        ? m.mean_velocity.data()
                     : !m.reference_velocity.empty() ? m.reference_velocity.data()
                                                     : nullptr;
  double ke = 0.0;
  // The three components of a node are consecutive: one flat pass over the 3N entries, node by node.
  for (int i = 0; i < m.num_nodes; ++i, v += 3, u += 3, a += 3) {
    double v2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      v[d] += h * a[d];
      u[d] += dt * v[d];
      const double w = vr ? v[d] - vr[static_cast<std::size_t>(i) * 3 + d] : v[d];
      v2 += w * w;
    }
    ke += owned[i] ? 0.5 * mass[i] * v2 : 0.0;
  }
  OutOfPlane& z = m.out_of_plane;
  if (z.active) {
    z.rate += h * z.acceleration;
    z.strain += dt * z.rate;
  }
  return ke;
}

void compute_accelerations(Model& m, const ConstraintSums& sums, double dt, double safety) {
  const double* f = m.f.data();
  const double* inv_m = m.inverse_mass.data();
  const std::uint8_t* fixed = m.dof_constrained.data();
  double* a = m.a.data();
  for (int i = 0; i < m.num_nodes; ++i, f += 3, fixed += 3, a += 3)
    for (int d = 0; d < 3; ++d) a[d] = fixed[d] ? 0.0 : f[d] * inv_m[i];
  project_onto_symmetry_planes(m, m.a);
  for (std::size_t k = 0; k < m.ties.size(); ++k) {
    const Tie& t = m.ties[k];
    const double at = t.constrained || sums.tie_mass[k] <= 0.0 ? 0.0 : sums.tie_force[k] / sums.tie_mass[k];
    for (int node : t.nodes) node3(m.a, node)[t.component] = at;
  }
  OutOfPlane& z = m.out_of_plane;
  if (z.active) {
    z.force = sums.out_of_plane_force;
    z.stiffness = sums.out_of_plane_stiffness;
    // Generalized mass so that ω_z Δt = f/2: quasi-static relaxation of the net out-of-plane force.
    z.mass = z.stiffness * (2.0 * dt / safety) * (2.0 * dt / safety);
    z.acceleration = z.mass > 0.0 ? z.force / z.mass : 0.0;
  }
}

}  // namespace meniscus
