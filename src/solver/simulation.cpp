// SPDX-License-Identifier: MIT
#include "meniscus/solver/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "meniscus/core/error.hpp"
#include "meniscus/mechanics/constraints.hpp"
#include "meniscus/mechanics/external_loads.hpp"
#include "meniscus/mechanics/nodal_update.hpp"
#include "meniscus/solver/boundary_cells.hpp"
#include "meniscus/solver/build_model.hpp"
#include "meniscus/solver/diagnostics.hpp"
#include "meniscus/solver/implicit_stepper.hpp"
#include "meniscus/thermal/heat_conduction.hpp"

namespace meniscus {

Simulation::Simulation(const Deck& deck, const Mesh& mesh, const Communicator& comm)
    : deck_(deck), mesh_(mesh), comm_(comm), global_sums_(comm) {
  if (deck.time.method == TimeMethod::implicit_static && comm.size() > 1)
    throw InputError(deck.time.method_where.str() + ": the implicit method runs on one rank (its sparse direct "
                     "solvers are serial), not on " + std::to_string(comm.size()) +
                     "; run it without mpirun, or use time.method = \"explicit\" to run in parallel");
  setup({});
}

Simulation::~Simulation() = default;

void Simulation::setup(std::span<const int> weights) {
  dist_ = Distribution{};
  local_mesh_ = order_boundary_cells_first(distribute_mesh(mesh_, comm_, dist_, weights), dist_);
  model_ = build_model(deck_, local_mesh_);
  Model& m = model_;
  m.node_owned = dist_.node_owned;
  split_boundary_cells(m, dist_.shared_nodes);
  resolve_tie_constraints(deck_, mesh_, m);
  // Every nodal sum adds a node's cell corners in global cell order, merged across the ranks that share it, so
  // that each node gets a serial run's bits on any rank count (core/corner_sum.hpp).
  const std::vector<std::int32_t> corner_nodes = model_corner_nodes(m);
  m.node_corners = make_corner_gather(corner_nodes, m.num_nodes, m.nodes_per_cell(), dist_.cell_global);
  exchange_ = NodalExchange(m, NodalSum(comm_, m.node_corners, corner_nodes, dist_.cell_global, dist_.node_global,
                                        dist_.node_owned, dist_.shared_nodes, dist_.shared_ranks),
                            comm_.size() > 1);
  // Capacities, masses and boundary areas again, now whole at the shared nodes.
  lump_cell_masses(m, exchange_.as_corner_sum());
  lump_boundary_terms(m, exchange_.as_corner_sum());
  reduce_tie_masses();
}

void Simulation::initialize() {
  Model& m = model_;
  const TimeControl& tc = deck_.time;
  // Set-up passes go through the corners at every node, on any rank count: the initial forces are computed
  // several times and summed once, after the loads, in the step's order.
  exchange_.gather_every_node(true);
  make_all_stress_free(m);
  update_cells(0.0);  // a zero-length update: the tangent moduli at t = 0, zero force
  commit_material_states(m);
  // Penalty stiffness from the cells' moduli; areas and stiffnesses summed over the ranks sharing a node.
  contacts_ = make_mold_contacts(deck_.contacts, local_mesh_, m, exchange_.as_corner_sum());
  // A model whose cells all start liquid (skipped) has no limit at t = 0, yet the first step solidifies the
  // chilled cells. Evaluate every cell once as if active: that limit caps natural steps until cells become
  // active, and lets a fixed step be refused before the first increment.
  std::vector<bool> skip;
  for (Block& b : m.blocks) skip.push_back(b.skip_liquid), b.skip_liquid = false;
  update_cells(0.0);  // not committed: the states stay those of the first pass
  initial_local_ = sums_.stable;
  initial_limit_ = comm_.min(sums_.stable.dt);
  for (std::size_t k = 0; k < m.blocks.size(); ++k) m.blocks[k].skip_liquid = skip[k];
  update_cells(0.0);  // restores the skipped cells' zero tangents
  commit_material_states(m);
  if (tc.auto_step) auto_dt_ = tc.safety_factor * initial_limit_, auto_reason_ = AutoStepReason::natural_limit;
  if (tc.mass_scaling()) {
    rescale_masses();
    update_cells(0.0);  // the limit with the scaled densities
    commit_material_states(m);
  }
  // The corners hold the forces of the last update: the loads and contact first, then the cells.
  std::fill(m.f.begin(), m.f.end(), 0.0);
  add_pressure_loads(m, 0.0);
  for (MoldContact& c : contacts_) c.add_forces(m, 0.0, 0.0, m.f);
  exchange_.sum(m.f.data(), m.dim, 3);
  exchange_.gather_every_node(false);
  reduce_tie_masses();
  global_sums_.reduce_step(m, sums_, 0.0, owned_enthalpy(), 0.0, totals_);
  reduce_limits();
  accelerate(tc.mass_scaling() ? target_dt() : std::max(tc.fixed_dt, 0.0));
  if (tc.mold_reference_motion) {
    // The strand enters the mold moving with it (a mold that struck the resting, mass-scaled strand at t = 0
    // would dissipate as much work as it gave kinetic energy).
    mold_reference_velocity(contacts_, m, 0.0, m.reference_velocity);
    for (std::size_t k = 0; k < m.v.size(); ++k) m.v[k] = m.dof_constrained[k] ? 0.0 : m.reference_velocity[k];
  }
  enthalpy0_ = totals_.stored_enthalpy;
  const double added_mass = energy_.added_mass_ratio;
  energy_ = EnergyAudit{};
  energy_.added_mass_ratio = added_mass;
  time_ = 0.0;
  dt_prev_ = 0.0;
  steps_ = 0;
  window_u0_ = m.u;
  window_ez0_ = m.out_of_plane.strain;
  window_t0_ = 0.0;
  if (tc.method == TimeMethod::implicit_static) implicit_ = std::make_unique<ImplicitStepper>(tc, m, contacts_);
}

void Simulation::update_cells(double dt) {
  Model& m = model_;
  std::fill(m.f.begin(), m.f.end(), 0.0);
  sums_ = MechanicsSums{};
  compute_internal_forces(m, exchange_.sink(m.f.data(), 3), dt, deck_.time.bulk_viscosity, sums_);
}

void Simulation::step(double t_land) {
  if (implicit_) return implicit_step(t_land);
  const StepChoice choice = choose_step_to(deck_.time, deck_.time.mass_scaling() ? target_dt() : 0.0, dt_prev_,
                                           limits(), t_land - time_);
  if (choice.refusal != StepRefusal::none) throw NumericalError(refusal_message(choice));
  if (choice.rescale_masses) {
    // Stiffness rose since the last scaling (cooling). a^n must use the new masses too, or a newly stiff cell
    // (a freshly solidified one) kicks its light nodes apart.
    rescale_masses();
    accelerate(target_dt());
  }
  const double dt = choice.dt;
  dt_nominal_ = choice.nominal, control_ = choice.control;
  apply_kinematic_bcs(model_, time_, dt);
  const double kinetic = kick_and_drift(model_, dt_prev_, dt);
  advance_temperatures(dt);
  compute_forces(time_ + dt, dt);
  reduce_step(kinetic, dt);
  accelerate(dt_nominal_);
  commit_material_states(model_);
  time_ = choice.control == StepControl::landing ? t_land : time_ + dt;
  dt_prev_ = dt, ++steps_;
  audit_energy();
  reduce_limits();
  periodic_passes();
}

void Simulation::periodic_passes() {
  if (energy_.window_full) {
    close_audit_window();
    if (deck_.time.auto_step) choose_auto_step();
  }
  if (deck_.time.mass_scaling() && ++steps_since_scaling_ >= deck_.time.mass_scaling_interval) {
    rescale_masses();
    accelerate(dt_nominal_);  // nodal masses changed: accelerations follow from the same forces
  }
}

StepLimits Simulation::limits() const { return {mech_limit_.dt, initial_limit_, thermal_limit_.dt}; }

void Simulation::advance_temperatures(double dt) {
  Model& m = model_;
  const double dt_th = deck_.time.safety_factor * thermal_limit_.dt;
  const int nsub = deck_.time.thermal_subcycling ? std::max(1, static_cast<int>(std::ceil(dt / dt_th * (1.0 - 1e-12)))) : 1;
  const double h = dt / nsub;
  boundary_heat_step_ = 0.0;
  for (int k = 0; k < nsub; ++k) {
    const double t0 = time_ + k * h;
    // Surface and gap heat (eq. 28) are the nodes' own terms, then the conduction of the cells.
    compute_surface_heat(m, t0);
    for (const MoldContact& c : contacts_) c.add_heat(m, t0, m.heat);
    exchange_.overlapped(m.heat.data(), 1, 1,
                         [&](CellSubset cells, const NodalSink& heat) { add_conduction(m, heat, cells); });
    boundary_heat_step_ += advance_enthalpy(m, h, k + 1 == nsub ? time_ + dt : t0 + h);
  }
  thermal_substeps_ += nsub;
}

void Simulation::compute_forces(double t, double dt) {
  Model& m = model_;
  std::fill(m.f.begin(), m.f.end(), 0.0);
  sums_ = MechanicsSums{};
  // Loads and contact are the nodes' own terms; then the material update of the cells and their forces.
  add_pressure_loads(m, t);
  for (MoldContact& c : contacts_) c.add_forces(m, t, dt, m.f);
  exchange_.overlapped(m.f.data(), m.dim, 3, [&](CellSubset cells, const NodalSink& forces) {
    compute_internal_forces(m, forces, dt, deck_.time.bulk_viscosity, sums_, cells);
  });
}

void Simulation::reduce_step(double kinetic, double dt) {
  global_sums_.reduce_step(model_, sums_, kinetic, owned_enthalpy(), boundary_heat_step_, totals_);
  if (totals_.any_failed) {
    const std::string text =
        sums_.failed ? describe_point_failure(model_, sums_, steps_ + 1, time_ + dt) : std::string("no cell");
    throw NumericalError(comm_.broadcast_from_lowest(sums_.failed, text));
  }
}

void Simulation::accelerate(double dt) {
  compute_accelerations(model_,
                        {totals_.tie_force, masses_.tie_mass, totals_.out_of_plane_force, totals_.out_of_plane_stiffness},
                        dt, deck_.time.safety_factor);
}

double Simulation::owned_enthalpy() const {
  double e = 0.0;
  for (int i : dist_.owned_nodes) e += model_.capacity[i] * model_.H[i];
  return e;
}

void Simulation::reduce_tie_masses() {
  MassTotals t;
  global_sums_.reduce_masses(model_, dist_.owned_nodes, t);
  masses_.tie_mass = std::move(t.tie_mass);
}

void Simulation::reduce_limits() {
  mech_local_ = sums_.stable;
  // Penalty springs: without mass scaling their limit combines with the cells' (Δt⁻² add); with mass scaling
  // the penalty masses already keep them stable at the target.
  if (!deck_.time.mass_scaling())
    for (const MoldContact& c : contacts_) {
      const double dc = c.stable_step(model_);
      if (std::isfinite(dc)) mech_local_.dt = 1.0 / std::sqrt(1.0 / (mech_local_.dt * mech_local_.dt) + 1.0 / (dc * dc));
    }
  thermal_local_ = thermal_stable_step(model_);
  double lim[2] = {mech_local_.dt, thermal_local_.dt};
  comm_.min(lim);
  mech_limit_ = mech_local_;
  mech_limit_.dt = lim[0];
  thermal_limit_ = thermal_local_;
  thermal_limit_.dt = lim[1];
}

void Simulation::audit_energy() {
  const OutOfPlane& z = model_.out_of_plane;
  const double z_kinetic = z.active ? 0.5 * z.mass * z.rate * z.rate : 0.0;
  switch (record_step(energy_, totals_, z_kinetic, enthalpy0_, steps_, time_, deck_.time.audit_window,
                      ke_checkpoint_)) {
    case EnergyAlarm::none: return;
    case EnergyAlarm::non_finite: {
      std::ostringstream s;
      s << "non-finite energy at step " << steps_ << ", t = " << time_ << " s (kinetic " << energy_.kinetic
        << " J, strain " << totals_.strain_energy << " J) first seen at " << locate_non_finite(model_) << "; the step "
        << dt_prev_ << " s is unstable";
      throw NumericalError(s.str());
    }
    case EnergyAlarm::runaway: {
      const double bound = energy_.strain + energy_.plastic_work + energy_.hourglass;
      std::ostringstream s;
      s << "kinetic energy runaway at step " << steps_ << ", t = " << time_ << " s: " << energy_.kinetic << " J, "
        << energy_.kinetic / ke_checkpoint_ << " times its value 256 steps earlier and above the strain energy "
        << bound << " J; fastest-moving " << locate_fastest_node(model_) << "; the step " << dt_prev_
        << " s is unstable";
      throw NumericalError(s.str());
    }
  }
}

void Simulation::close_audit_window() {
  const Model& m = model_;
  const double duration = time_ - window_t0_;
  window_ke_[0] = mean_motion_kinetic(m.mass, m.u, window_u0_, dist_.owned_nodes, duration, m.reference_velocity);
  comm_.sum(window_ke_, window_ke_digits_);
  double ke = window_ke_[0].value();
  if (m.out_of_plane.active && duration > 0.0) {
    const double rate = (m.out_of_plane.strain - window_ez0_) / duration;
    ke += 0.5 * m.out_of_plane.mass * rate * rate;
  }
  const bool shell = comm_.max(any_solid_cell(m) ? 1.0 : 0.0) > 0.0;
  close_window(energy_, ke, shell, time_, steps_);
  window_u0_ = m.u;  // same size: no allocation
  window_ez0_ = m.out_of_plane.strain;
  window_t0_ = time_;
}

void Simulation::choose_auto_step() {
  const AutoStep next = next_auto_step(deck_.time, {auto_dt_, energy_.steering_ratio, energy_.added_mass_ratio,
                                                    deck_.time.safety_factor * initial_limit_, energy_.shell});
  auto_dt_ = next.dt;
  auto_reason_ = next.reason;
  rescale_masses();  // the masses for the new step; the interval counts from here
  accelerate(dt_nominal_);
}

std::string Simulation::refusal_message(const StepChoice& c) const {
  const double f = deck_.time.safety_factor;
  std::ostringstream s;
  s << "fixed_dt = " << deck_.time.fixed_dt << " s exceeds the ";
  if (c.refusal == StepRefusal::above_mechanical_limit) {
    const double limit = c.from_initial_limit ? initial_limit_ : mech_limit_.dt;
    s << "mechanical stability limit (eqs. 23-24) " << c.refused_limit << " s (= " << f << " x " << limit << " s) set by "
      << (c.from_initial_limit ? describe_limit(comm_, model_, initial_local_, initial_limit_) +
                                     " (evaluated as if active: every cell is still liquid)"
                               : describe_limit(comm_, model_, mech_local_, mech_limit_.dt))
      << " at t = " << time_ << " s; lower time.fixed_dt or use time.target_dt with mass scaling";
  } else {
    s << "thermal stability limit (eq. 18) " << c.refused_limit << " s (= " << f << " x " << thermal_limit_.dt
      << " s) set by " << describe_limit(comm_, model_, thermal_local_, thermal_limit_.dt) << " at t = " << time_
      << " s; lower time.fixed_dt or set time.thermal_subcycling = true";
  }
  return s.str();
}

}  // namespace meniscus
