// SPDX-License-Identifier: MIT
#include "meniscus/solver/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "meniscus/core/error.hpp"
#include "meniscus/mechanics/mass_scaling.hpp"
#include "meniscus/thermal/heat_conduction.hpp"

namespace meniscus {

Simulation::Simulation(const Deck& deck, const Mesh& mesh, const Communicator& comm)
    : deck_(deck), mesh_(mesh), comm_(comm), model_(build_model(deck, mesh)) {}

std::string Simulation::describe_cell(int block, int cell) const {
  if (block < 0) return "no cell";
  const Block& b = model_.blocks[block];
  std::ostringstream s;
  s << "cell " << (b.source_ids.empty() ? cell : b.source_ids[cell]) << " of block '" << b.name << "'";
  return s.str();
}

void Simulation::initialize() {
  Model& m = model_;
  make_all_stress_free(m);
  // A zero-length update gives the tangent moduli at t = 0 (and zero force for the stress-free state).
  std::fill(m.f.begin(), m.f.end(), 0.0);
  sums_ = MechanicsSums{};
  compute_internal_forces(m, 0.0, deck_.time.bulk_viscosity, sums_);
  commit_material_states(m);
  const TimeControl& tc = deck_.time;
  if (tc.target_dt > 0.0) {
    const MassScalingReport r = scale_masses(m, tc.target_dt, tc.safety_factor, tc.bulk_viscosity);
    energy_.added_mass_ratio = r.added_mass_ratio();
    // Recompute the limit with the scaled densities.
    std::fill(m.f.begin(), m.f.end(), 0.0);
    sums_ = MechanicsSums{};
    compute_internal_forces(m, 0.0, tc.bulk_viscosity, sums_);
    commit_material_states(m);
  }
  mech_limit_ = sums_.stable;
  thermal_limit_ = thermal_stable_step(m);
  add_external_loads(0.0);
  compute_accelerations(tc.target_dt > 0 ? tc.target_dt : std::max(tc.fixed_dt, 0.0));
  enthalpy0_ = stored_enthalpy(m);
  time_ = 0.0;
  dt_prev_ = 0.0;
  steps_ = 0;
}

double Simulation::choose_step(double dt_max) {
  const TimeControl& tc = deck_.time;
  const double f = tc.safety_factor;
  double dt_mech = f * mech_limit_.dt;
  double dt;
  if (tc.fixed_dt > 0.0) {
    if (tc.fixed_dt > dt_mech) {
      std::ostringstream s;
      s << "fixed_dt = " << tc.fixed_dt << " s exceeds the mechanical stability limit (eqs. 23-24) "
        << f * mech_limit_.dt << " s (= " << f << " x " << mech_limit_.dt << " s) set by "
        << describe_cell(mech_limit_.block, mech_limit_.cell) << " at t = " << time_
        << " s; lower time.fixed_dt or use time.target_dt with mass scaling";
      throw NumericalError(s.str());
    }
    dt = tc.fixed_dt;
    dt_control_ = "fixed";
  } else if (tc.target_dt > 0.0) {
    if (tc.target_dt > dt_mech) {
      // Stiffness rose since the last scaling (cooling): rescale now rather than let the step shrink.
      const MassScalingReport r = scale_masses(model_, tc.target_dt, f, tc.bulk_viscosity);
      energy_.added_mass_ratio = r.added_mass_ratio();
      steps_since_scaling_ = 0;
      // The limit scales with √ρ, which the new densities just restored for every cell; a^n must use the
      // new masses too, or a newly stiff cell (a freshly solidified one) kicks its light nodes apart.
      dt_mech = tc.target_dt;
      compute_accelerations(tc.target_dt);
    }
    dt = std::min(tc.target_dt, dt_mech);
    dt_control_ = "target";
  } else {
    dt = dt_mech;
    if (dt_prev_ > 0.0) dt = std::min(dt, 1.1 * dt_prev_);  // limit growth (LULESH deltatimemultub)
    dt_control_ = "mechanical limit";
  }
  const double dt_th = f * thermal_limit_.dt;
  if (!tc.thermal_subcycling && dt > dt_th) {
    if (tc.fixed_dt > 0.0) {
      std::ostringstream s;
      s << "fixed_dt = " << tc.fixed_dt << " s exceeds the thermal stability limit (eq. 18) " << dt_th
        << " s (= " << f << " x " << thermal_limit_.dt << " s) set by "
        << describe_cell(thermal_limit_.block, thermal_limit_.cell) << " at t = " << time_
        << " s; lower time.fixed_dt or set time.thermal_subcycling = true";
      throw NumericalError(s.str());
    }
    dt = dt_th;
    dt_control_ = "thermal limit";
  }
  dt_nominal_ = dt;
  if (dt > dt_max) {
    dt = dt_max;
    dt_control_ = "output time";
  }
  return dt;
}

void Simulation::kick_velocities(double dt) {
  Model& m = model_;
  const double h = 0.5 * (dt_prev_ + dt);
  const std::size_t n3 = m.v.size();
  for (std::size_t i = 0; i < n3; ++i) m.v[i] += h * m.a[i];
  if (m.out_of_plane.active) m.out_of_plane.rate += h * m.out_of_plane.acceleration;
}

void Simulation::apply_kinematic_bcs(double dt) {
  Model& m = model_;
  for (const KinematicBc& k : m.kinematic_bcs) {
    switch (k.kind) {
      case MechanicalBcKind::fixed:
        for (int d : k.dofs) m.v[d] = 0.0;
        break;
      case MechanicalBcKind::velocity: {
        const double vv = k.value(time_ + 0.5 * dt);
        for (int d : k.dofs) m.v[d] = vv;
        break;
      }
      case MechanicalBcKind::displacement: {
        const double un = k.value(time_ + dt);
        for (int d : k.dofs) m.v[d] = (un - m.u[d]) / dt;
        break;
      }
      default:
        break;
    }
  }
  // A tie that contains a constrained node follows it: the whole set takes that node's velocity.
  for (const Tie& t : m.ties) {
    for (int node : t.nodes)
      if (m.dof_constrained[static_cast<std::size_t>(node) * 3 + t.component]) {
        const double vv = m.v[static_cast<std::size_t>(node) * 3 + t.component];
        for (int other : t.nodes) m.v[static_cast<std::size_t>(other) * 3 + t.component] = vv;
        break;
      }
  }
}

void Simulation::advance_displacements(double dt) {
  Model& m = model_;
  const std::size_t n3 = m.u.size();
  for (std::size_t i = 0; i < n3; ++i) m.u[i] += dt * m.v[i];
  if (m.out_of_plane.active) m.out_of_plane.strain += dt * m.out_of_plane.rate;
}

void Simulation::advance_temperatures(double dt) {
  Model& m = model_;
  const double dt_th = deck_.time.safety_factor * thermal_limit_.dt;
  const int nsub = deck_.time.thermal_subcycling ? std::max(1, static_cast<int>(std::ceil(dt / dt_th * (1.0 - 1e-12)))) : 1;
  const double h = dt / nsub;
  for (int k = 0; k < nsub; ++k) {
    const double t0 = time_ + k * h;
    compute_heat_flow(m, t0);
    energy_.boundary_heat += advance_enthalpy(m, h, k + 1 == nsub ? time_ + dt : t0 + h);
  }
  thermal_substeps_ += nsub;
}

void Simulation::add_external_loads(double t) {
  Model& m = model_;
  for (const PressureLoad& p : m.pressures) {
    const double pv = p.value(t);
    for (std::size_t i = 0; i < p.nodes.size(); ++i)
      for (int d = 0; d < m.dim; ++d) m.f[static_cast<std::size_t>(p.nodes[i]) * 3 + d] -= pv * p.area_normal[i * 3 + d];
  }
}

void Simulation::compute_accelerations(double dt) {
  Model& m = model_;
  const std::size_t n3 = m.a.size();
  for (std::size_t i = 0; i < n3; ++i) m.a[i] = m.dof_constrained[i] ? 0.0 : m.f[i] / m.mass[i / 3];
  for (const Tie& t : m.ties) {
    double F = 0.0, M = 0.0;
    bool constrained = false;
    for (int node : t.nodes) {
      const std::size_t d = static_cast<std::size_t>(node) * 3 + t.component;
      F += m.f[d];
      M += m.mass[node];
      constrained = constrained || m.dof_constrained[d];
    }
    const double at = constrained ? 0.0 : F / M;
    for (int node : t.nodes) m.a[static_cast<std::size_t>(node) * 3 + t.component] = at;
  }
  OutOfPlane& z = m.out_of_plane;
  if (z.active) {
    z.force = sums_.gps_force;
    z.stiffness = sums_.gps_stiffness;
    // Generalized mass so that ω_z Δt = f/2: quasi-static relaxation of the net out-of-plane force.
    const double f = deck_.time.safety_factor;
    z.mass = z.stiffness * (2.0 * dt / f) * (2.0 * dt / f);
    z.acceleration = z.mass > 0.0 ? z.force / z.mass : 0.0;
  }
}

void Simulation::audit_energy() {
  const Model& m = model_;
  double ke = 0.0;
  for (int i = 0; i < m.num_nodes; ++i) {
    const double* vi = &m.v[static_cast<std::size_t>(i) * 3];
    ke += 0.5 * m.mass[i] * (vi[0] * vi[0] + vi[1] * vi[1] + vi[2] * vi[2]);
  }
  if (m.out_of_plane.active) ke += 0.5 * m.out_of_plane.mass * m.out_of_plane.rate * m.out_of_plane.rate;
  energy_.kinetic = ke;
  energy_.strain = sums_.strain_energy;
  energy_.hourglass = sums_.hourglass_energy;
  energy_.plastic_work += sums_.dissipation;
  if (!std::isfinite(ke) || !std::isfinite(sums_.strain_energy)) {
    std::ostringstream s;
    s << "non-finite energy at step " << steps_ << ", t = " << time_ << " s (kinetic " << ke << " J, strain "
      << sums_.strain_energy << " J) first seen at " << locate_non_finite() << "; the step " << dt_prev_
      << " s is unstable";
    throw NumericalError(s.str());
  }
  // Runaway: an unstable mode grows by orders of magnitude within a few hundred steps, long before it
  // overflows. Compare with the kinetic energy 256 steps ago.
  if ((steps_ & 255) == 0) {
    const double bound = energy_.strain + energy_.plastic_work + energy_.hourglass;
    if (ke > 1e6 * ke_checkpoint_ && ke > bound && ke_checkpoint_ > 0.0) {
      std::ostringstream s;
      s << "kinetic energy runaway at step " << steps_ << ", t = " << time_ << " s: " << ke << " J, "
        << ke / ke_checkpoint_ << " times its value 256 steps earlier and above the strain energy " << bound
        << " J; fastest-moving " << locate_fastest_node() << "; the step " << dt_prev_ << " s is unstable";
      throw NumericalError(s.str());
    }
    ke_checkpoint_ = ke;
  }
  const double denom = energy_.strain + energy_.plastic_work;
  if (time_ >= 0.01 * deck_.time.end_time && denom > 0.0)
    energy_.max_ke_se_ratio = std::max(energy_.max_ke_se_ratio, ke / denom);
  energy_.max_added_mass_ratio = std::max(energy_.max_added_mass_ratio, energy_.added_mass_ratio);
}

void Simulation::step(double t_land) {
  Model& m = model_;
  const TimeControl& tc = deck_.time;
  const double dt = choose_step(t_land - time_);
  const bool landing = dt_control_ == "output time";
  kick_velocities(dt);
  apply_kinematic_bcs(dt);
  advance_displacements(dt);
  advance_temperatures(dt);
  std::fill(m.f.begin(), m.f.end(), 0.0);
  sums_ = MechanicsSums{};
  compute_internal_forces(m, dt, tc.bulk_viscosity, sums_);
  if (sums_.failed) {
    const Block& b = m.blocks[sums_.failed_block];
    const PointInput& in = sums_.failed_input;
    std::ostringstream s;
    s << "local Newton did not converge at step " << steps_ + 1 << ", t = " << time_ + dt << " s, "
      << describe_cell(sums_.failed_block, sums_.failed_cell) << ", point " << sums_.failed_point
      << " (material of block '" << b.name << "'): T = " << in.temperature << " C, dt = " << in.dt
      << " s, strain = [" << in.strain[0] << ", " << in.strain[1] << ", " << in.strain[2] << ", " << in.strain[3]
      << ", " << in.strain[4] << ", " << in.strain[5] << "]";
    throw NumericalError(s.str());
  }
  add_external_loads(time_ + dt);
  compute_accelerations(dt_nominal_);
  commit_material_states(m);
  time_ = landing ? t_land : time_ + dt;
  dt_prev_ = dt;
  ++steps_;
  audit_energy();
  mech_limit_ = sums_.stable;
  thermal_limit_ = thermal_stable_step(m);
  energy_.stored_enthalpy_change = stored_enthalpy(m) - enthalpy0_;
  if (tc.target_dt > 0.0 && ++steps_since_scaling_ >= tc.mass_scaling_interval) {
    const MassScalingReport r = scale_masses(m, tc.target_dt, tc.safety_factor, tc.bulk_viscosity);
    energy_.added_mass_ratio = r.added_mass_ratio();
    steps_since_scaling_ = 0;
    // Nodal masses changed: accelerations follow from the same forces.
    compute_accelerations(dt_nominal_);
  }
}

std::string Simulation::describe_node(int node) const {
  std::ostringstream s;
  s << "node " << node << " at (" << model_.x[node * 3] << ", " << model_.x[node * 3 + 1] << ", "
    << model_.x[node * 3 + 2] << ") m";
  for (std::size_t b = 0; b < model_.blocks.size(); ++b) {
    const Block& blk = model_.blocks[b];
    const int n = blk.geometry.nodes;
    for (int c = 0; c < blk.num_cells(); ++c)
      for (int a = 0; a < n; ++a)
        if (blk.cells_to_nodes[static_cast<std::size_t>(c) * n + a] == node)
          return s.str() + ", in " + describe_cell(static_cast<int>(b), c);
  }
  return s.str();
}

std::string Simulation::locate_non_finite() const {
  const Model& m = model_;
  for (int i = 0; i < m.num_nodes; ++i) {
    const bool bad = !std::isfinite(m.T[i]) || !std::isfinite(m.u[i * 3]) || !std::isfinite(m.u[i * 3 + 1]) ||
                     !std::isfinite(m.u[i * 3 + 2]) || !std::isfinite(m.v[i * 3]) || !std::isfinite(m.v[i * 3 + 1]) ||
                     !std::isfinite(m.v[i * 3 + 2]);
    if (bad) return describe_node(i);
  }
  return "no node (the out-of-plane strain DOF)";
}

std::string Simulation::locate_fastest_node() const {
  const Model& m = model_;
  int best = 0;
  double vmax = -1.0;
  for (int i = 0; i < m.num_nodes; ++i) {
    const double* v = &m.v[static_cast<std::size_t>(i) * 3];
    const double s = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if (s > vmax) vmax = s, best = i;
  }
  return describe_node(best);
}

std::vector<double> Simulation::cell_stress() const {
  std::vector<double> s(static_cast<std::size_t>(model_.num_cells) * 6, 0.0);
  for (const Block& b : model_.blocks)
    std::copy(b.stress.begin(), b.stress.end(), s.begin() + static_cast<std::ptrdiff_t>(b.first_cell) * 6);
  return s;
}

std::vector<double> Simulation::cell_temperature() const {
  std::vector<double> t(model_.num_cells, 0.0);
  for (const Block& b : model_.blocks) {
    const int n = b.geometry.nodes;
    for (int c = 0; c < b.geometry.cells; ++c) {
      double s = 0.0;
      for (int a = 0; a < n; ++a) s += model_.T[b.cells_to_nodes[static_cast<std::size_t>(c) * n + a]];
      t[b.first_cell + c] = s / n;
    }
  }
  return t;
}

std::vector<double> Simulation::cell_liquid_fraction() const {
  std::vector<double> t = cell_temperature();
  for (const Block& b : model_.blocks) {
    const ThermalMaterial& mat = model_.thermal_materials[b.thermal_material];
    for (int c = 0; c < b.geometry.cells; ++c) t[b.first_cell + c] = mat.liquid_fraction(t[b.first_cell + c]);
  }
  return t;
}

}  // namespace meniscus
