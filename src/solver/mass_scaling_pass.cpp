// SPDX-License-Identifier: MIT
// The mass-scaling pass of the explicit step (mechanics/mass_scaling.hpp has the scaling law): the cells' scaled
// masses and the contacts' penalty masses, summed in the nodal order, then momentum kept node by node and tie by
// tie, and the added-mass ratio for the audit.
#include <algorithm>

#include "meniscus/mechanics/mass_scaling.hpp"
#include "meniscus/solver/simulation.hpp"

namespace meniscus {

void Simulation::rescale_masses() {
  Model& m = model_;
  const TimeControl& tc = deck_.time;
  // A growing schedule: scale for the step the schedule reaches by the next pass, so that the step follows the
  // schedule without a forced pass every step (the masses are heavier than needed by that small growth).
  const double now = target_dt();
  const double target = tc.auto_step ? now : std::max(now, tc.target_dt(time_ + tc.mass_scaling_interval * now));
  // The nodes' own terms (penalty masses) first, then the cells; summed before momentum is conserved.
  m.mass_previous.swap(m.mass);
  std::fill(m.mass.begin(), m.mass.end(), 0.0);
  for (MoldContact& c : contacts_) c.add_penalty_masses(m, target, tc.safety_factor);
  compute_scaled_masses(m, exchange_.sink(m.mass.data(), 1), target, tc.safety_factor, tc.bulk_viscosity);
  exchange_.sum(m.mass.data(), 1, 1);
  refresh_inverses(m);
  // Tie momenta before the change: the tie's velocity (0 where this rank has none of its nodes) times its mass.
  const std::size_t nt = m.ties.size();
  tie_momentum_.assign(nt, 0.0);
  tie_mass_before_.assign(masses_.tie_mass.begin(), masses_.tie_mass.end());
  for (std::size_t k = 0; k < nt; ++k)
    if (!m.ties[k].nodes.empty())
      tie_momentum_[k] = node3(m.v, m.ties[k].nodes[0])[m.ties[k].component] * masses_.tie_mass[k];
  if (tc.mold_reference_motion) {
    mold_reference_velocity(contacts_, m, time_, m.reference_velocity);
    update_mean_velocity(m, time_);
  }
  conserve_momentum(m);
  // One reduction: each tie's new mass (exact) and the physical and scaled totals.
  global_sums_.reduce_masses(m, dist_.owned_nodes, masses_);
  energy_.added_mass_ratio = masses_.physical > 0.0 ? (masses_.scaled - masses_.physical) / masses_.physical : 0.0;
  steps_since_scaling_ = 0;
  for (std::size_t k = 0; k < nt; ++k) {
    const double new_mass = masses_.tie_mass[k];
    // Tie momentum kept where the tie gains mass; where it loses mass the tie keeps its velocity.
    const double vt = new_mass > 0.0 ? tie_momentum_[k] / std::max(new_mass, tie_mass_before_[k]) : 0.0;
    for (int node : m.ties[k].nodes) node3(m.v, node)[m.ties[k].component] = vt;
  }
}

}  // namespace meniscus
