// SPDX-License-Identifier: MIT
// Node-to-surface penalty contact of the strand's outer boundary with a rigid mold, Coulomb friction, and the
// gap-dependent heat flow across the interface (Koric, Hibbeler & Thomas 2009, §4, eq. 28).
//
// Normal (one-sided penalty): f_a = k_a max(0, −g_a) n_a, with the penalty stiffness chosen from the adjacent cell
//   k_a = s_pen Σ_f (λ+2μ)_c A_{a,f} / h_c,   h_c = V_c / A_f  (the cell's depth behind facet f)
// i.e. the spring of the surface cell itself: a penetration of order (p / (λ+2μ)) h_c under a pressure p.
// Tangential (Coulomb, return mapping on an elastic-slip spring of the same stiffness):
//   f_t* = f_t^n − k_a Δt v_rel,t ;  f_t = f_t*  if |f_t*| ≤ μ f_n, else μ f_n f_t*/|f_t*|  (slip: W_fric += μ f_n |Δs|)
// Heat: Q_a = h_g(d_a, T_a, T_m) (T_m − T_a) A_a with d_a = max(g_a, 0) from the last mechanical update; or,
// with a prescribed profile instead of the gap law, Q_a = −q(t) A_a (heat flux out of the strand) or
// Q_a = h(t) (T_m − T_a) A_a (a coefficient). The mechanics are the same in all three.
// Stability: a spring k on a node of mass m needs Δt ≤ 2/√(k/m); the penalty masses m_a = k_a (Δt/(2f))² added
// to the element-scaled masses keep ω Δt ≤ 2f, since (K_e + k)/(m_e + m_c) ≤ max(K_e/m_e, k/m_c).
// Partitions: A_a and k_a are sums over facets that may lie on several ranks; each facet's terms are written at
// its cell's corners and summed in global cell order (core/corner_sum.hpp), so every rank gets a serial run's
// bits, and only the node's owner evaluates its contact, with the whole values. Its force, heat and penalty
// mass are the node's own terms in the nodal sums, so the results do not depend on the rank count (friction
// included: it sees the whole normal force).
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "meniscus/contact/gap_conductance.hpp"
#include "meniscus/contact/mold_surface.hpp"
#include "meniscus/contact/contact_config.hpp"
#include "meniscus/mesh/mesh.hpp"
#include "meniscus/model/model.hpp"

namespace meniscus {

struct ContactSums {
  std::array<double, 3> normal_force{};  ///< Σ contact force on the strand (normal part), N (N/m in 2D)
  std::array<double, 3> friction_force{};
  double friction_work = 0.0;   ///< accumulated frictional dissipation, J
  double penalty_energy = 0.0;  ///< ½ Σ k g² of the penetrating nodes, J
  double max_penetration = 0.0; ///< m
  int nodes_in_contact = 0;
};

class MoldContact {
 public:
  /// `mesh` and `model` are this rank's; model.node_owned marks the nodes whose contact this rank evaluates.
  /// `sum` sums corner values into nodes across ranks (none: model.node_corners, one rank).
  MoldContact(const ContactConfig& config, const Mesh& mesh, const Model& model, CornerSum sum = {});

  /// Penalty normal force and Coulomb friction at time t (u at t, v at t − dt/2) added into f [node*3+d]. Moves
  /// the mold from its last time to t first. Updates the per-node gap used by add_heat.
  void add_forces(const Model& model, double t, double dt, std::vector<double>& f);
  /// Q_a = h_g (T_m(t) − T_a) A_a added into heat [node], W (or the prescribed flux or coefficient). Uses the
  /// gaps of the last add_forces. Returns Σ Q_a.
  double add_heat(const Model& model, double t, std::vector<double>& heat) const;
  /// Per contact node (nodes() order): the heat flux out of the strand q_a, W/m², and the conductance
  /// h_a = q_a / (T_a − T_m), W/(m² K), that add_heat applies at time t (for output).
  void surface_heat(const Model& model, double t, std::vector<double>& flux, std::vector<double>& conductance) const;

  /// Recomputes k_a from the blocks' current tangent moduli (keeps the old value where a cell gives none).
  /// Collective when partitioned (one nodal sum across ranks).
  void update_stiffness(const Model& model);
  /// Adds the penalty masses k_a (Δt/(2f))² to model.mass at the contact nodes (their own terms). Call right after
  /// compute_scaled_masses(), before the nodal sum and conserve_momentum(); it calls update_stiffness.
  void add_penalty_masses(Model& model, double target_dt, double safety_factor);
  /// Contact-only limit min_a 2√(m_a/k_a), s (no safety factor). Without mass scaling combine it with the
  /// element limit as (Δt_e⁻² + Δt_c⁻²)^(−½).
  double stable_step(const Model& model) const;

  /// After a restart at time t: the mold moves to its position at t, the tangential (stick) forces start from zero.
  /// (Approximate; save/load below restore the exact state.)
  void restart_at(double t);

  /// Restart state per contact node, in nodes() order: k_a, gap, pressure, f_t (3 components).
  static constexpr int node_state_width = 6;
  /// Appends node_state_width doubles per contact node (nodes() order) to rows.
  void save_node_state(std::vector<double>& rows) const;
  /// Reads what save_node_state wrote (same nodes() order); rows.size() must be nodes().size() × width.
  void load_node_state(const std::vector<double>& rows);
  /// Appends the whole restart state to out: mold time and step-by-step translation, friction work, then the
  /// node rows. load(in, offset) reads it back from in[offset] and advances offset; after it the next add_forces
  /// and add_heat are bit-identical to the uninterrupted run's. Throws InputError if the contact-node count
  /// differs (another mesh or decomposition). For N → M ranks use the node rows with global node ids instead.
  void save(std::vector<char>& out) const;
  void load(const std::vector<char>& in, std::size_t& offset);
  /// The mold's state for a checkpoint in global numbering: its time and translation (x, y). The node rows
  /// (save_node_state) go with global node ids, so that any rank count restarts exactly.
  std::array<double, 3> mold_state() const { return {mold_.time(), mold_.translation()[0], mold_.translation()[1]}; }
  /// Restores the mold state and this rank's share of the friction work; then load_node_state.
  void restore_mold(const std::array<double, 3>& state, double friction_work);

  // The implicit step (contact/implicit_contact.hpp): the step's start state (gaps, pressures, friction forces)
  // stays as it is while Newton iterates, until commit_implicit().
  /// Moves the mold to time t (the end of the step about to be solved). set_mold_state(mold_state()) undoes it.
  void move_mold(double t) {
    if (t > mold_.time()) mold_.advance(mold_.time(), t - mold_.time());
  }
  void set_mold_state(const std::array<double, 3>& state) { mold_.restore(state[0], {state[1], state[2]}); }
  /// At the displacements u (3 per node; model.u holds the step's start) over a step dt: the contact forces
  /// added into f [node*3+d], and ∂f/∂u of each contact node (nodes() order, 9 each, row-major) into `tangent`.
  void add_implicit_forces(const Model& model, std::span<const double> u, double dt, std::span<double> f,
                           std::span<double> tangent);
  /// The last add_implicit_forces becomes the state: gaps, pressures, friction forces and the sums.
  void commit_implicit();
  /// The heat of add_heat, Q_a = h_g (T_m − T_a) A_a at time t (or the prescribed flux or coefficient), into
  /// heat [node] and −∂Q_a/∂T_a into slope [node], with the committed gaps (staggered) or those of the last
  /// add_implicit_forces (`trial_gaps`, iterated coupling).
  void add_implicit_heat(const Model& model, double t, std::span<double> heat, std::span<double> slope,
                         bool trial_gaps) const;
  bool has_friction() const { return friction_ > 0.0; }

  const std::vector<std::int32_t>& nodes() const { return nodes_; }
  const std::vector<double>& gap() const { return gap_; }            ///< m per contact node (> 0 open)
  const std::vector<double>& pressure() const { return pressure_; }  ///< Pa per contact node
  const std::vector<double>& area() const { return area_; }          ///< ∫N dA per contact node, m² (m in 2D)
  const std::vector<double>& stiffness() const { return stiffness_; }  ///< N/m per contact node
  const ContactSums& sums() const { return sums_; }
  const MoldSurface& mold() const { return mold_; }
  const GapConductance& conductance() const { return conductance_; }
  double mold_temperature(double t) const { return mold_temperature_(t); }

 private:
  MoldSurface mold_;
  GapConductance conductance_;
  Table1D mold_temperature_;
  ContactHeat heat_mode_ = ContactHeat::gap_law;
  Table1D heat_flux_, heat_coefficient_;  ///< the prescribed profiles (heat_mode_ flux / coefficient)
  /// The conductance at node i, W/(m² K) (strand temperature ts, mold tm, time t): the gap law or the prescribed
  /// coefficient (a prescribed flux has none).
  double conductance_at(std::size_t i, double ts, double tm, double t) const;
  double friction_ = 0.1, penalty_scale_ = 1.0;
  double damping_ = 0.0, damping_clearance_ = 1.0e-4;  ///< implicit viscous contact damping τ (s), d_c (m)
  int dim_ = 2;
  CornerSum sum_;
  std::vector<std::int32_t> nodes_;   ///< unique strand-surface nodes that this rank owns
  std::vector<double> area_;          ///< ∫ N_a dA over every rank's facets
  struct Facet {
    int node;  ///< local node of this rank's facet (owned or not)
    int block, cell;
    std::int32_t corner;     ///< the node's corner slot in the model's cell numbering
    double area_over_depth;  ///< A_{a,f} / h_c: m in 3D, dimensionless in 2D (per unit thickness)
  };
  std::vector<Facet> facet_terms_;
  std::vector<double> corner_scratch_;  ///< one value per cell corner, for the nodal sums
  std::vector<double> nodal_scratch_;   ///< one value per local node
  /// nodal ← Σ corner_scratch_ per node (across ranks through sum_).
  void sum_corners(const Model& model, std::vector<double>& nodal);
  std::vector<double> stiffness_;     ///< k_a, N/m
  std::vector<double> gap_, pressure_;
  std::vector<double> friction_force_;  ///< f_t per node, 3 components
  ContactSums sums_;
  // The implicit iterate (add_implicit_forces), committed by commit_implicit.
  std::vector<double> gap_trial_, pressure_trial_, friction_trial_;
  ContactSums sums_trial_;
};

/// One MoldContact per [[contact]] of the deck.
std::vector<MoldContact> make_mold_contacts(const std::vector<ContactConfig>& contacts, const Mesh& mesh,
                                            const Model& model, const CornerSum& sum = {});

}  // namespace meniscus
