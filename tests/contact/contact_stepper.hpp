// SPDX-License-Identifier: MIT
// The solver's explicit increment (Simulation::step, paper Figure 2) re-assembled from the public kernels with the
// mold contact inserted where the solver will call it. Used by the contact tests until the contact is wired into
// Simulation; the comments marked "CONTACT" are the integration points.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "meniscus/contact/mold_contact.hpp"
#include "meniscus/mechanics/internal_force.hpp"
#include "meniscus/mechanics/mass_scaling.hpp"
#include "meniscus/solver/model.hpp"
#include "meniscus/thermal/heat_conduction.hpp"

namespace meniscus::test {

struct ContactStepper {
  Deck deck;
  Model m;
  std::vector<MoldContact> contacts;
  MechanicsSums sums;
  double t = 0.0, dt_prev = 0.0, dt = 0.0;
  long steps = 0;
  double contact_heat = 0.0;   ///< ∫ Σ Q_contact dt, J
  double external_work = 0.0;  ///< ∫ f_pressure · v dt, J
  double enthalpy0 = 0.0;
  double plastic_work = 0.0;   ///< Σ inelastic dissipation, J (the KE ratio's denominator, as in Simulation)
  std::vector<double> f_pressure;

  ContactStepper(const Deck& d, const Mesh& mesh) : deck(d), m(build_model(d, mesh)) {
    make_all_stress_free(m);
    std::fill(m.f.begin(), m.f.end(), 0.0);
    compute_internal_forces(m, 0.0, deck.time.bulk_viscosity, sums);
    commit_material_states(m);
    contacts = make_mold_contacts(deck, mesh, m);  // CONTACT: after the first update (tangent moduli known)
    const TimeControl& tc = deck.time;
    if (tc.target_dt > 0.0) {
      rescale();
      dt = tc.target_dt;
    } else {
      dt = tc.fixed_dt > 0.0 ? tc.fixed_dt : combined_limit();
    }
    f_pressure.assign(m.f.size(), 0.0);
    std::fill(m.f.begin(), m.f.end(), 0.0);
    sums = MechanicsSums{};
    compute_internal_forces(m, 0.0, tc.bulk_viscosity, sums);
    commit_material_states(m);
    add_pressure(0.0);
    for (auto& c : contacts) c.add_forces(m, 0.0, 0.0, m.f);  // CONTACT: with the external loads
    accelerations();
    enthalpy0 = stored_enthalpy(m);
  }

  /// Element limit combined with every contact's (used without mass scaling), with the safety factor.
  double combined_limit() const {
    double inv2 = 1.0 / (sums.stable.dt * sums.stable.dt);
    for (const auto& c : contacts) {
      const double dc = c.stable_step(m);
      inv2 += 1.0 / (dc * dc);
    }
    return deck.time.safety_factor / std::sqrt(inv2);
  }

  void rescale() {
    const TimeControl& tc = deck.time;
    compute_scaled_masses(m, tc.target_dt, tc.safety_factor, tc.bulk_viscosity);
    // CONTACT: right after compute_scaled_masses (before the halo sum), the penalty springs get their own mass.
    for (auto& c : contacts) c.add_penalty_masses(m, tc.target_dt, tc.safety_factor);
    conserve_momentum(m);
  }

  void add_pressure(double time) {
    std::fill(f_pressure.begin(), f_pressure.end(), 0.0);
    for (const PressureLoad& p : m.pressures) {
      const double pv = p.value(time);
      for (std::size_t i = 0; i < p.nodes.size(); ++i)
        for (int d = 0; d < m.dim; ++d)
          f_pressure[static_cast<std::size_t>(p.nodes[i]) * 3 + d] -= pv * p.area_normal[i * 3 + d];
    }
    for (std::size_t i = 0; i < m.f.size(); ++i) m.f[i] += f_pressure[i];
  }

  void accelerations() {
    for (std::size_t i = 0; i < m.a.size(); ++i) m.a[i] = m.dof_constrained[i] ? 0.0 : m.f[i] / m.mass[i / 3];
  }

  void step() {
    const TimeControl& tc = deck.time;
    const double h = 0.5 * (dt_prev + dt);
    for (std::size_t i = 0; i < m.v.size(); ++i) m.v[i] += h * m.a[i];
    for (const KinematicBc& k : m.kinematic_bcs) {
      if (k.kind == MechanicalBcKind::fixed)
        for (int d : k.dofs) m.v[d] = 0.0;
      else if (k.kind == MechanicalBcKind::velocity)
        for (int d : k.dofs) m.v[d] = k.value(t + 0.5 * dt);
    }
    for (std::size_t i = 0; i < m.u.size(); ++i) {
      external_work += 0.5 * f_pressure[i] * dt * m.v[i];  // f at n and n+1 (trapezoid over the step)
      m.u[i] += dt * m.v[i];
    }
    // Thermal, sub-stepped (CONTACT: add_heat after compute_heat_flow, before advance_enthalpy).
    const double dt_th = tc.safety_factor * thermal_stable_step(m).dt;
    const int nsub = std::max(1, static_cast<int>(std::ceil(dt / dt_th * (1.0 - 1e-12))));
    const double hs = dt / nsub;
    for (int k = 0; k < nsub; ++k) {
      compute_heat_flow(m, t + k * hs);
      for (const auto& c : contacts) contact_heat += hs * c.add_heat(m, t + k * hs, m.heat);
      advance_enthalpy(m, hs, t + (k + 1) * hs);
    }
    std::fill(m.f.begin(), m.f.end(), 0.0);
    sums = MechanicsSums{};
    compute_internal_forces(m, dt, tc.bulk_viscosity, sums);
    plastic_work += sums.dissipation;
    add_pressure(t + dt);
    for (std::size_t i = 0; i < m.u.size(); ++i) external_work += 0.5 * f_pressure[i] * dt * m.v[i];
    for (auto& c : contacts) c.add_forces(m, t + dt, dt, m.f);  // CONTACT: after add_external_loads
    accelerations();
    commit_material_states(m);
    t += dt;
    dt_prev = dt;
    ++steps;
    if (tc.target_dt > 0.0 && steps % tc.mass_scaling_interval == 0) {
      rescale();
      accelerations();
    }
  }

  /// KE / (SE + plastic work): the paper's quasi-static check, as Simulation::audit_energy computes it.
  double energy_ratio() const {
    const double d = sums.strain_energy + plastic_work;
    return d > 0.0 ? kinetic_energy() / d : 0.0;
  }

  double kinetic_energy() const {
    double ke = 0.0;
    for (int i = 0; i < m.num_nodes; ++i)
      for (int d = 0; d < 3; ++d) ke += 0.5 * m.mass[i] * m.v[static_cast<std::size_t>(i) * 3 + d] * m.v[static_cast<std::size_t>(i) * 3 + d];
    return ke;
  }
};

}  // namespace meniscus::test
