// SPDX-License-Identifier: MIT
#include "meniscus/solver/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "meniscus/core/error.hpp"
#include "meniscus/contact/mold_contact.hpp"
#include "meniscus/mechanics/mass_scaling.hpp"
#include "meniscus/parallel/distribution.hpp"
#include "meniscus/solver/boundary_cells.hpp"
#include "meniscus/thermal/heat_conduction.hpp"

namespace meniscus {

Simulation::Simulation(const Deck& deck, const Mesh& mesh, const Communicator& comm)
    : deck_(deck), mesh_(mesh), comm_(comm) {
  setup({});
}

void Simulation::setup(std::span<const int> weights) {
  dist_ = Distribution{};
  local_mesh_ = order_boundary_cells_first(distribute_mesh(mesh_, comm_, dist_, weights), dist_);
  model_ = build_model(deck_, local_mesh_);
  Model& m = model_;
  m.node_owned = dist_.node_owned;
  split_boundary_cells(m, dist_.shared_nodes);
  // Every nodal sum adds a node's cell corners in global cell order, merged across the ranks that share it, so
  // that each node gets a serial run's bits on any rank count (core/corner_sum.hpp).
  const std::vector<std::int32_t> corner_nodes = model_corner_nodes(m);
  m.node_corners = make_corner_gather(corner_nodes, m.num_nodes, m.nodes_per_cell(), dist_.cell_global);
  nodal_sum_ = NodalSum(comm_, m.node_corners, corner_nodes, dist_.cell_global, dist_.node_global,
                        dist_.node_owned, dist_.shared_nodes, dist_.shared_ranks);
  // The step's kernels add straight into the nodes except on the interface (none on one rank).
  set_gathered_nodes(m, comm_.size() > 1 ? nodal_sum_.interface_flags() : std::vector<std::uint8_t>{});
  // Capacities, masses and boundary areas again, now whole at the shared nodes.
  lump_cell_masses(m, nodal_sum_.as_corner_sum());
  lump_boundary_terms(m, nodal_sum_.as_corner_sum());
  resolve_tie_constraints();
  sum_tie_masses();
}

void Simulation::resolve_tie_constraints() {
  // Whether a tie contains a kinematically constrained node is decided on the global mesh, so that every rank
  // agrees even when the constrained node lives elsewhere. The tie then follows that boundary condition.
  tie_constraints_.clear();
  for (const MechanicalBc& tie : deck_.mechanical_bcs) {
    if (tie.kind != MechanicalBcKind::tie) continue;
    const NodeSet* tn = mesh_.find_node_set(tie.group);
    for (int d = 0; d < 3; ++d) {
      if (!tie.components[d]) continue;
      TieConstraint tc;
      for (const MechanicalBc& bc : deck_.mechanical_bcs) {
        if (bc.kind == MechanicalBcKind::tie || bc.kind == MechanicalBcKind::pressure || !bc.components[d]) continue;
        const NodeSet* bn = mesh_.find_node_set(bc.group);
        bool overlap = false;
        for (int node : tn->nodes) overlap = overlap || std::binary_search(bn->nodes.begin(), bn->nodes.end(), node);
        if (overlap) {
          tc.constrained = true;
          tc.kind = bc.kind;
          tc.value = bc.value;
          break;
        }
      }
      tie_constraints_.push_back(tc);
    }
  }
}

std::string Simulation::describe_cell(int block, int cell) const {
  if (block < 0) return "no cell";
  const Block& b = model_.blocks[block];
  std::ostringstream s;
  s << "cell " << (b.source_ids.empty() ? cell : b.source_ids[cell]) << " of block '" << b.name << "'";
  return s.str();
}

void Simulation::initialize() {
  Model& m = model_;
  // Set-up sums go through the corners at every node, on any rank count (the initial forces are computed
  // several times and summed once, after the loads).
  std::vector<std::uint8_t> gathered_in_steps = m.gathered_nodes;
  set_gathered_nodes(m, std::vector<std::uint8_t>(m.num_nodes, 1));
  gather_scope_ = NodalSum::Scope::all;
  make_all_stress_free(m);
  // A zero-length update gives the tangent moduli at t = 0 (and zero force for the stress-free state).
  std::fill(m.f.begin(), m.f.end(), 0.0);
  sums_ = MechanicsSums{};
  compute_internal_forces(m, 0.0, deck_.time.bulk_viscosity, sums_);
  commit_material_states(m);
  // Penalty stiffness from the cells' moduli; areas and stiffnesses summed over the ranks sharing a node.
  contacts_ = make_mold_contacts(deck_, local_mesh_, m, nodal_sum_.as_corner_sum());
  const TimeControl& tc = deck_.time;
  // The limit of a model whose cells all start liquid (skipped) is infinite at t = 0, yet the first step
  // solidifies the chilled cells. Evaluate every cell once as if active: that limit caps natural steps until
  // cells become active, and lets a fixed step be refused before the first increment.
  {
    std::vector<bool> skip;
    for (Block& b : m.blocks) skip.push_back(b.skip_liquid), b.skip_liquid = false;
    MechanicsSums all;
    std::fill(m.f.begin(), m.f.end(), 0.0);
    compute_internal_forces(m, 0.0, tc.bulk_viscosity, all);
    double lim = all.stable.dt;
    comm_.min({&lim, 1});
    initial_limit_ = lim;
    initial_local_ = all.stable;
    for (std::size_t k = 0; k < m.blocks.size(); ++k) m.blocks[k].skip_liquid = skip[k];
    std::fill(m.f.begin(), m.f.end(), 0.0);
    sums_ = MechanicsSums{};
    compute_internal_forces(m, 0.0, tc.bulk_viscosity, sums_);  // restores the skipped cells' zero tangents
    commit_material_states(m);
  }
  if (tc.mass_scaling()) {
    rescale_masses();
    // Recompute the limit with the scaled densities.
    std::fill(m.f.begin(), m.f.end(), 0.0);
    sums_ = MechanicsSums{};
    compute_internal_forces(m, 0.0, tc.bulk_viscosity, sums_);
    commit_material_states(m);
  }
  // The corners hold the forces of the last update: add the loads and contact, then sum.
  std::fill(m.f.begin(), m.f.end(), 0.0);
  add_external_loads(0.0);
  for (MoldContact& c : contacts_) c.add_forces(m, 0.0, 0.0, m.f);
  sum_nodal(m.f.data(), m.dim, 3);
  set_gathered_nodes(m, std::move(gathered_in_steps));
  gather_scope_ = NodalSum::Scope::interface;
  sum_tie_masses();
  reduce_step_sums(0.0, owned_enthalpy(), 0.0);
  reduce_limits();
  compute_accelerations(tc.mass_scaling() ? target_dt() : std::max(tc.fixed_dt, 0.0));
  if (tc.mold_reference_motion) {
    // The strand enters the mold moving with it (a mold that struck the resting, mass-scaled strand at t = 0
    // would dissipate as much work as it gave kinetic energy).
    mold_reference_velocity(contacts_, m, 0.0, m.reference_velocity);
    for (std::size_t k = 0; k < m.v.size(); ++k) m.v[k] = m.dof_constrained[k] ? 0.0 : m.reference_velocity[k];
  }
  enthalpy0_ = stored_enthalpy_total_;
  energy_ = EnergyAudit{};
  energy_.added_mass_ratio = added_mass_ratio_;
  time_ = 0.0;
  dt_prev_ = 0.0;
  steps_ = 0;
}

double Simulation::choose_step(double dt_max) {
  const TimeControl& tc = deck_.time;
  const double f = tc.safety_factor;
  // Until some cell is active the running limit is infinite; the all-cells limit at t = 0 stands in for it.
  const double limit = mech_limit_.dt < 1e299 ? mech_limit_.dt : initial_limit_;
  double dt_mech = f * limit;
  double dt;
  if (tc.fixed_dt > 0.0) {
    if (tc.fixed_dt > dt_mech) {
      std::ostringstream s;
      s << "fixed_dt = " << tc.fixed_dt << " s exceeds the mechanical stability limit (eqs. 23-24) "
        << dt_mech << " s (= " << f << " x " << limit << " s) set by "
        << (mech_limit_.dt < 1e299 ? describe_limit(mech_local_, mech_limit_.dt)
                                  : describe_limit(initial_local_, initial_limit_) + " (evaluated as if active: every cell is still liquid)")
        << " at t = " << time_
        << " s; lower time.fixed_dt or use time.target_dt with mass scaling";
      throw NumericalError(s.str());
    }
    dt = tc.fixed_dt;
    dt_control_ = "fixed";
  } else if (tc.mass_scaling()) {
    const double target = target_dt();
    if (target > dt_mech) {
      // Stiffness rose since the last scaling (cooling): rescale now rather than let the step shrink.
      rescale_masses();
      // The limit scales with √ρ, which the new densities just restored for every cell; a^n must use the
      // new masses too, or a newly stiff cell (a freshly solidified one) kicks its light nodes apart.
      dt_mech = target;
      compute_accelerations(target);
    }
    dt = std::min(target, dt_mech);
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
        << describe_limit(thermal_local_, thermal_limit_.dt) << " at t = " << time_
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

namespace {
/// w ← w − Σ (w·q) q at the nodes on skew mirror planes (lumped masses are isotropic, so projecting the
/// acceleration is the constrained solution of M a = f with a·n = 0; the q are orthogonal to the node's fixed
/// axes, so those components stay zero).
void project_onto_symmetry_planes(const Model& m, std::vector<double>& w) {
  for (const SkewConstraint& c : m.skew_constraints) {
    double* x = &w[static_cast<std::size_t>(c.node) * 3];
    for (int k = 0; k < c.count; ++k) {
      const auto& q = c.q[k];
      const double wq = x[0] * q[0] + x[1] * q[1] + x[2] * q[2];
      for (int d = 0; d < 3; ++d) x[d] -= wq * q[d];
    }
  }
}
}  // namespace

double Simulation::kick_and_drift(double dt) {
  // v^{n+½} = v^{n−½} + ½(Δt^{n−½}+Δt^{n+½}) a^n and u^{n+1} = u^n + Δt v^{n+½} in one pass, with the kinetic
  // energy at n+½ of the owned nodes. Kinematic BCs were applied before: their DOFs have a = 0, so the kick
  // leaves the prescribed velocity as it is.
  Model& m = model_;
  const double h = 0.5 * (dt_prev_ + dt);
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
  for (int i = 0; i < m.num_nodes; ++i) {
    double v2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const std::size_t k = static_cast<std::size_t>(i) * 3 + d;
      v[k] += h * a[k];
      u[k] += dt * v[k];
      const double w = vr ? v[k] - vr[k] : v[k];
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
  project_onto_symmetry_planes(m, m.v);
  // A tie that contains a constrained node follows that node's boundary condition.
  for (std::size_t k = 0; k < m.ties.size(); ++k) {
    const TieConstraint& tc = tie_constraints_[k];
    if (!tc.constrained) continue;
    const Tie& t = m.ties[k];
    for (int node : t.nodes) {
      double& vv = m.v[static_cast<std::size_t>(node) * 3 + t.component];
      switch (tc.kind) {
        case MechanicalBcKind::velocity: vv = tc.value(time_ + 0.5 * dt); break;
        case MechanicalBcKind::displacement:
          vv = (tc.value(time_ + dt) - m.u[static_cast<std::size_t>(node) * 3 + t.component]) / dt;
          break;
        default: vv = 0.0; break;
      }
    }
  }
}


void Simulation::advance_temperatures(double dt) {
  Model& m = model_;
  const double dt_th = deck_.time.safety_factor * thermal_limit_.dt;
  const int nsub = deck_.time.thermal_subcycling ? std::max(1, static_cast<int>(std::ceil(dt / dt_th * (1.0 - 1e-12)))) : 1;
  const double h = dt / nsub;
  for (int k = 0; k < nsub; ++k) {
    const double t0 = time_ + k * h;
    // Surface and gap heat (eq. 28), the nodes' own terms, then the cells touching shared nodes, whose corner
    // flows are exchanged while the interior cells conduct.
    compute_surface_heat(m, t0);
    for (const MoldContact& c : contacts_) c.add_heat(m, t0, m.heat);
    add_conduction(m, CellSubset::boundary);
    begin_nodal_sum(m.heat.data(), 1, 1);
    add_conduction(m, CellSubset::interior);
    finish_nodal_sum(m.heat.data(), 1, 1);
    boundary_heat_step_ += advance_enthalpy(m, h, k + 1 == nsub ? time_ + dt : t0 + h);
  }
  thermal_substeps_ += nsub;
}

void Simulation::begin_nodal_sum(double* nodal, int comps, int stride) {
  if (!model_.gathered_nodes.empty()) nodal_sum_.begin(model_.corner.data(), nodal, comps, stride);
}

void Simulation::finish_nodal_sum(double* nodal, int comps, int stride) {
  if (!model_.gathered_nodes.empty()) nodal_sum_.finish(model_.corner.data(), nodal, comps, stride, gather_scope_);
}

void Simulation::sum_nodal(double* nodal, int comps, int stride) {
  begin_nodal_sum(nodal, comps, stride);
  finish_nodal_sum(nodal, comps, stride);
}

void Simulation::add_external_loads(double t) {
  Model& m = model_;
  for (const PressureLoad& p : m.pressures) {
    const double p_all = p.value(t);
    for (std::size_t i = 0; i < p.nodes.size(); ++i) {
      const std::size_t k = static_cast<std::size_t>(p.nodes[i]) * 3;
      // With local time each node is at its own depth (a table holds its first value before t_in).
      const double pv = p.local_time.active ? p.value(t - p.local_time.entry_time(m.x[k + 2])) : p_all;
      for (int d = 0; d < m.dim; ++d) m.f[k + d] -= pv * p.area_normal[i * 3 + d];
    }
  }
}

void Simulation::compute_accelerations(double dt) {
  Model& m = model_;
  const std::size_t n3 = m.a.size();
  const double* f = m.f.data();
  const double* inv_m = m.inverse_mass.data();
  const std::uint8_t* fixed = m.dof_constrained.data();
  double* a = m.a.data();
  for (std::size_t i = 0; i < n3 / 3; ++i)
    for (int d = 0; d < 3; ++d) a[i * 3 + d] = fixed[i * 3 + d] ? 0.0 : f[i * 3 + d] * inv_m[i];
  project_onto_symmetry_planes(m, m.a);
  for (std::size_t k = 0; k < m.ties.size(); ++k) {
    const Tie& t = m.ties[k];
    const double at = tie_constraints_[k].constrained || tie_mass_[k] <= 0.0 ? 0.0 : tie_force_[k] / tie_mass_[k];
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

double Simulation::owned_enthalpy() const {
  const Model& m = model_;
  double e = 0.0;
  for (int i : dist_.owned_nodes) e += m.capacity[i] * m.H[i];
  return e;
}

void Simulation::reduce_step_sums(double ke_local, double enthalpy_local, double boundary_local) {
  // The one SUM reduction of a step: the out-of-plane force and stiffness and the tie forces, which feed back
  // into the solution, summed exactly (exact_sum.hpp) so that they have the same bits on any rank count; then
  // the energies, heat balance and failure flag, which enter as this rank's partial sums (on one rank they
  // stay plain doubles). The tie masses change only with the masses (sum_tie_masses, rescale_masses).
  const Model& m = model_;
  const std::size_t nt = m.ties.size();
  const bool gps = m.out_of_plane.active;
  const double diagnostics[7] = {sums_.strain_energy, sums_.hourglass_energy, sums_.dissipation,
                                 sums_.failed ? 1.0 : 0.0, ke_local, enthalpy_local, boundary_local};
  const std::size_t first_tie = gps ? 2 : 0, first_diagnostic = first_tie + nt;
  std::vector<ExactSum>& b = reduction_;
  b.assign(first_diagnostic, ExactSum{});
  if (gps) b[0] = sums_.gps_force_terms, b[1] = sums_.gps_stiffness_terms;
  for (std::size_t k = 0; k < nt; ++k) {
    const Tie& t = m.ties[k];
    for (int node : t.nodes)
      if (m.node_owned[node]) b[first_tie + k].add(m.f[static_cast<std::size_t>(node) * 3 + t.component]);
  }
  double d[7];
  std::copy(diagnostics, diagnostics + 7, d);
  reduce_sums(first_diagnostic, d);
  sums_.strain_energy = d[0], sums_.hourglass_energy = d[1], sums_.dissipation = d[2];
  any_failed_ = d[3] > 0.0;
  kinetic_total_ = d[4];
  stored_enthalpy_total_ = d[5];
  boundary_heat_total_ = d[6];
  if (gps) sums_.gps_force = b[0].value(), sums_.gps_stiffness = b[1].value();
  tie_force_.resize(nt);
  for (std::size_t k = 0; k < nt; ++k) tie_force_[k] = b[first_tie + k].value();
}

void Simulation::sum_tie_masses() {
  const Model& m = model_;
  const std::size_t nt = m.ties.size();
  std::vector<ExactSum>& b = reduction_;
  b.assign(nt, ExactSum{});
  for (std::size_t k = 0; k < nt; ++k)
    for (int node : m.ties[k].nodes)
      if (m.node_owned[node]) b[k].add(m.mass[node]);
  reduce_sums(nt, {});
  tie_mass_.resize(nt);
  for (std::size_t k = 0; k < nt; ++k) tie_mass_[k] = b[k].value();
}

void Simulation::reduce_sums(std::size_t exact_count, std::span<double> diagnostics) {
  // One rank: the exact sums are complete and the diagnostics are the totals.
  if (comm_.size() == 1) return;
  std::vector<ExactSum>& b = reduction_;
  b.resize(exact_count + diagnostics.size());
  for (std::size_t k = 0; k < diagnostics.size(); ++k) {
    b[exact_count + k] = ExactSum{};
    b[exact_count + k].add(diagnostics[k]);
  }
  comm_.sum(b, reduction_digits_);
  for (std::size_t k = 0; k < diagnostics.size(); ++k) diagnostics[k] = b[exact_count + k].value();
}

void Simulation::reduce_limits() {
  // The one MIN reduction of a step: the mechanical and thermal limits.
  mech_local_ = sums_.stable;
  // Penalty springs: without mass scaling their limit combines with the cells' (Δt⁻² add); with mass scaling
  // the penalty masses already keep them stable at the target.
  if (!deck_.time.mass_scaling())
    for (const MoldContact& c : contacts_) {
      const double dc = c.stable_step(model_);
      if (dc < 1e299) mech_local_.dt = 1.0 / std::sqrt(1.0 / (mech_local_.dt * mech_local_.dt) + 1.0 / (dc * dc));
    }
  thermal_local_ = thermal_stable_step(model_);
  double lim[2] = {mech_local_.dt, thermal_local_.dt};
  comm_.min(lim);
  mech_limit_ = mech_local_;
  mech_limit_.dt = lim[0];
  thermal_limit_ = thermal_local_;
  thermal_limit_.dt = lim[1];
}

void Simulation::rescale_masses() {
  Model& m = model_;
  const TimeControl& tc = deck_.time;
  // A growing schedule: scale for the step the schedule reaches by the next pass, so that the step follows the
  // schedule without a forced pass every step (the masses are heavier than needed by that small growth).
  const double now = target_dt();
  const double target = std::max(now, tc.target_dt(time_ + tc.mass_scaling_interval * now));
  // The nodes' own terms (penalty masses) first, then the cells; summed before momentum is conserved.
  m.mass_previous.swap(m.mass);
  std::fill(m.mass.begin(), m.mass.end(), 0.0);
  for (MoldContact& c : contacts_) c.add_penalty_masses(m, target, tc.safety_factor);
  compute_scaled_masses(m, target, tc.safety_factor, tc.bulk_viscosity);
  sum_nodal(m.mass.data(), 1, 1);
  refresh_inverses(m);
  // Tie velocities before the change (one per tie; 0 where this rank has none of its nodes).
  const std::size_t nt = m.ties.size();
  std::vector<double>& tie_v = tie_velocity_;  // scratch kept between passes
  tie_v.assign(nt, 0.0);
  for (std::size_t k = 0; k < nt; ++k)
    if (!m.ties[k].nodes.empty()) tie_v[k] = m.v[static_cast<std::size_t>(m.ties[k].nodes[0]) * 3 + m.ties[k].component];
  if (tc.mold_reference_motion) {
    mold_reference_velocity(contacts_, m, time_, m.reference_velocity);
    update_mean_velocity(m, time_);
  }
  conserve_momentum(m);
  // One reduction: each tie's new mass (exact, as in reduce_step_sums; the old one is tie_mass_), and the
  // physical and scaled totals.
  std::vector<ExactSum>& e = reduction_;
  e.assign(nt, ExactSum{});
  for (std::size_t k = 0; k < nt; ++k)
    for (int node : m.ties[k].nodes)
      if (m.node_owned[node]) e[k].add(m.mass[node]);
  double totals[2] = {0.0, 0.0};  // physical and scaled mass: diagnostics
  for (int i : dist_.owned_nodes) totals[0] += m.mass_physical[i], totals[1] += m.mass[i];
  reduce_sums(nt, totals);
  added_mass_ratio_ = totals[0] > 0.0 ? (totals[1] - totals[0]) / totals[0] : 0.0;
  energy_.added_mass_ratio = added_mass_ratio_;
  steps_since_scaling_ = 0;
  for (std::size_t k = 0; k < nt; ++k) {
    const double old_mass = tie_mass_[k], new_mass = e[k].value();
    tie_mass_[k] = new_mass;
    const double vt = new_mass > 0.0 ? tie_v[k] * old_mass / new_mass : 0.0;  // tie momentum kept
    for (int node : m.ties[k].nodes) m.v[static_cast<std::size_t>(node) * 3 + m.ties[k].component] = vt;
  }
}

std::string Simulation::describe_limit(const StableStep& local, double global_dt) const {
  // Collective: the lowest rank that holds the controlling cell names it for everyone.
  const bool mine = local.block >= 0 && local.dt == global_dt;
  const std::string text = mine ? describe_cell(local.block, local.cell) : std::string("no cell");
  return comm_.broadcast_from_lowest(mine, text);  // cells keep their gmsh tags on every rank
}

void Simulation::audit_energy() {
  const Model& m = model_;
  double ke = kinetic_total_;
  if (m.out_of_plane.active) ke += 0.5 * m.out_of_plane.mass * m.out_of_plane.rate * m.out_of_plane.rate;
  energy_.kinetic = ke;
  energy_.strain = sums_.strain_energy;
  energy_.hourglass = sums_.hourglass_energy;
  energy_.plastic_work += sums_.dissipation;
  energy_.boundary_heat += boundary_heat_total_;
  energy_.stored_enthalpy_change = stored_enthalpy_total_ - enthalpy0_;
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
  const double stored = energy_.strain + energy_.plastic_work;
  energy_.max_stored = std::max(energy_.max_stored, stored);
  if (stored > 0.0 && energy_.first_stored_time < 0.0) energy_.first_stored_time = time_;
  if (stored > 0.0 && stored >= 0.01 * energy_.max_stored &&
      time_ >= energy_.first_stored_time + 0.01 * deck_.time.end_time)
    energy_.max_ke_se_ratio = std::max(energy_.max_ke_se_ratio, ke / stored);
  energy_.max_added_mass_ratio = std::max(energy_.max_added_mass_ratio, energy_.added_mass_ratio);
}

void Simulation::step(double t_land) {
  Model& m = model_;
  const TimeControl& tc = deck_.time;
  const double dt = choose_step(t_land - time_);
  const bool landing = dt_control_ == "output time";
  apply_kinematic_bcs(dt);
  const double ke_local = kick_and_drift(dt);
  boundary_heat_step_ = 0.0;
  advance_temperatures(dt);
  std::fill(m.f.begin(), m.f.end(), 0.0);
  sums_ = MechanicsSums{};
  // Loads and contact first, then the boundary cells; the shared nodes' terms travel while the interior
  // cells are updated (as in advance_temperatures).
  add_external_loads(time_ + dt);
  for (MoldContact& c : contacts_) c.add_forces(m, time_ + dt, dt, m.f);
  compute_internal_forces(m, dt, tc.bulk_viscosity, sums_, CellSubset::boundary);
  begin_nodal_sum(m.f.data(), m.dim, 3);
  compute_internal_forces(m, dt, tc.bulk_viscosity, sums_, CellSubset::interior);
  finish_nodal_sum(m.f.data(), m.dim, 3);
  reduce_step_sums(ke_local, owned_enthalpy(), boundary_heat_step_);
  if (any_failed_) {
    std::string text = "no cell";
    if (sums_.failed) {
      const Block& b = m.blocks[sums_.failed_block];
      const PointInput& in = sums_.failed_input;
      std::ostringstream s;
      s << "local Newton did not converge at step " << steps_ + 1 << ", t = " << time_ + dt << " s, "
        << describe_cell(sums_.failed_block, sums_.failed_cell) << ", point " << sums_.failed_point
        << " (material of block '" << b.name << "'): T = " << in.temperature << " C, dt = " << in.dt
        << " s, strain = [" << in.strain[0] << ", " << in.strain[1] << ", " << in.strain[2] << ", " << in.strain[3]
        << ", " << in.strain[4] << ", " << in.strain[5] << "]";
      text = s.str();
    }
    throw NumericalError(comm_.broadcast_from_lowest(sums_.failed, text));
  }
  compute_accelerations(dt_nominal_);
  commit_material_states(m);
  time_ = landing ? t_land : time_ + dt;
  dt_prev_ = dt;
  ++steps_;
  audit_energy();
  reduce_limits();
  if (tc.mass_scaling() && ++steps_since_scaling_ >= tc.mass_scaling_interval) {
    rescale_masses();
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

void Simulation::plan_output() {
  // Owned nodes carry their global id; a ghost copy (−1) is written by its owner.
  std::vector<std::int64_t> ids(dist_.node_global.size(), -1);
  for (int i : dist_.owned_nodes) ids[i] = dist_.node_global[i];
  node_rows_ = RowRedistribution(comm_, ids, mesh_.num_nodes());
  cell_rows_ = RowRedistribution(comm_, dist_.cell_global, mesh_.num_cells());
}

std::vector<double> Simulation::output_node_field(const std::vector<double>& local, int comps) const {
  return node_rows_.move<double>(local, comps);
}

std::vector<double> Simulation::output_cell_field(const std::vector<double>& local, int comps) const {
  return cell_rows_.move<double>(local, comps);
}

std::vector<double> Simulation::gather_node_field(const std::vector<double>& local, int comps) const {
  std::vector<double> rows;
  std::vector<std::int64_t> ids;
  rows.reserve(dist_.owned_nodes.size() * comps);
  for (int i : dist_.owned_nodes) {
    for (int c = 0; c < comps; ++c) rows.push_back(local[static_cast<std::size_t>(i) * comps + c]);
    ids.push_back(dist_.node_global[i]);
  }
  const std::vector<char> g = gather_rows(comm_, {reinterpret_cast<const char*>(rows.data()), rows.size() * sizeof(double)},
                                          comps * sizeof(double), ids, mesh_.num_nodes());
  std::vector<double> out(g.size() / sizeof(double));
  std::memcpy(out.data(), g.data(), g.size());
  return out;
}

std::vector<double> Simulation::gather_cell_field(const std::vector<double>& local, int comps) const {
  const std::vector<char> g = gather_rows(comm_, {reinterpret_cast<const char*>(local.data()), local.size() * sizeof(double)},
                                          comps * sizeof(double), dist_.cell_global, mesh_.num_cells());
  std::vector<double> out(g.size() / sizeof(double));
  std::memcpy(out.data(), g.data(), g.size());
  return out;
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
