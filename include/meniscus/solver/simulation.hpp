// SPDX-License-Identifier: MIT
// The explicit coupled increment (paper Figure 2) and the run around it.
//
// One step, as a short list of named kernels:
//   choose_step → apply_kinematic_bcs → kick_and_drift (v^{n+½} = v^{n−½} + ½(Δt^{n−½}+Δt^{n+½}) a^n,
//   u^{n+1} = u^n + Δt v^{n+½}, in one pass) → advance_temperatures (forward Euler, sub-stepped) →
//   add_external_loads → compute_internal_forces (material update at u^{n+1}, T^{n+1}; boundary cells, then the
//   interior ones while the exchange of shared nodes' terms is in flight; nodal sums in global cell order) → compute_accelerations (a = f/m, ties,
//   out-of-plane DOF) → audit_energy → commit.
// Temperatures and displacements advance in the same increment without iteration; the gap and the thermal
// strain couple them through the state of the previous increment.
#pragma once
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "meniscus/contact/mold_contact.hpp"
#include "meniscus/input/deck.hpp"
#include "meniscus/mechanics/internal_force.hpp"
#include "meniscus/mesh/mesh.hpp"
#include "meniscus/parallel/communicator.hpp"
#include "meniscus/parallel/distribution.hpp"
#include "meniscus/parallel/nodal_sum.hpp"
#include "meniscus/parallel/row_blocks.hpp"
#include "meniscus/solver/model.hpp"

namespace meniscus {

/// Running energy and heat audit (J; per unit thickness in 2D).
struct EnergyAudit {
  double kinetic = 0.0;           ///< ½ Σ m v² with the scaled masses, at n+½
  double strain = 0.0;            ///< elastic strain energy
  double hourglass = 0.0;         ///< hourglass energy
  double plastic_work = 0.0;      ///< accumulated inelastic dissipation
  double boundary_heat = 0.0;     ///< heat that entered through the boundary since t = 0
  double stored_enthalpy_change = 0.0;  ///< Σ C (H − H₀)
  /// max KE/(SE + plastic work), counted from 1 % of the run's end time after strain energy first appears, and
  /// only on steps whose SE + W_p is within 1 % of its largest value so far: the ratio means nothing while the
  /// first solidified cells hold next to no strain energy.
  double max_ke_se_ratio = 0.0;
  double max_stored = 0.0;        ///< largest SE + W_p seen
  double first_stored_time = -1.0;  ///< when SE + W_p first became positive, s
  double max_added_mass_ratio = 0.0;
  double added_mass_ratio = 0.0;  ///< current
};

struct RunSummary {
  std::string run_id;
  std::vector<std::string> warnings;  ///< set-up warnings (RunOptions::warnings)
  long steps = 0;
  double end_time = 0.0, wall_s = 0.0, ns_per_element_step = 0.0, peak_rss_mb = 0.0;
  int elements = 0, nodes = 0, dofs = 0, ranks = 1;
  long thermal_substeps = 0;
  bool interrupted = false;
  std::string status = "completed";  ///< completed | interrupted | failed: <reason>
  EnergyAudit energy;
  std::string to_json() const;
};

struct RunOptions {
  std::filesystem::path output_dir;       ///< empty: write nothing (tests)
  std::filesystem::path restart_dir;      ///< non-empty: continue from DIR/checkpoint.bin
  bool progress = true;                   ///< progress lines on stdout
  double stop_time = -1.0;                ///< < 0: deck end time; else stop (and checkpoint) here
  std::vector<std::string> warnings{};    ///< set-up warnings to record in summary.json
};

class Simulation {
 public:
  Simulation(const Deck& deck, const Mesh& mesh, const Communicator& comm);
  Simulation(const Simulation&) = delete;  // the contacts hold nodal_sum_'s address
  Simulation& operator=(const Simulation&) = delete;

  /// Sets the t = 0 state: stress-free material, tangents, masses, accelerations.
  void initialize();
  /// One explicit increment, shortened if needed to land exactly on `t_land`. Throws NumericalError.
  void step(double t_land = 1e300);
  /// The whole run: outputs, probes, progress, checkpoints, summary.json. Returns the summary.
  RunSummary run(const RunOptions& options);
  /// After initialize(): what the run checks before its first step (preflight.cpp): every probe point lies in
  /// the mesh (InputError), a fixed step is within the stability limits (NumericalError). Collective.
  void check_before_first_step() const;

  const Model& model() const { return model_; }
  const Distribution& distribution() const { return dist_; }
  const std::vector<MoldContact>& contacts() const { return contacts_; }
  Model& model() { return model_; }
  double time() const { return time_; }
  long steps() const { return steps_; }
  double last_dt() const { return dt_prev_; }
  /// The mass-scaling target step now (time.target_dt, a constant or a schedule in simulated time).
  double target_dt() const { return deck_.time.target_dt(time_); }
  const EnergyAudit& energy() const { return energy_; }
  const MechanicsSums& last_mechanics() const { return sums_; }
  const StableStep& mechanical_limit() const { return mech_limit_; }   ///< without safety factor
  const StableStep& thermal_limit() const { return thermal_limit_; }  ///< without safety factor

  /// Cell fields for output, in global cell order.
  std::vector<double> cell_stress() const;           ///< E×6
  std::vector<double> cell_liquid_fraction() const;  ///< E
  std::vector<double> cell_temperature() const;      ///< E, mean of the nodes

  /// Builds the plans that move owned node rows and cell rows to this rank's output blocks (row_blocks.hpp).
  /// Collective; once per run, before output_node_field / output_cell_field.
  void plan_output();
  /// This rank's block (output_node_block / output_cell_block) of a nodal (owned rows) or cell field, in global
  /// numbering: its slab of results.h5. Collective.
  std::vector<double> output_node_field(const std::vector<double>& local, int components) const;
  std::vector<double> output_cell_field(const std::vector<double>& local, int components) const;
  RowBlock output_node_block() const { return node_rows_.block(); }
  RowBlock output_cell_block() const { return cell_rows_.block(); }
  /// Gathers a nodal (owned rows) or cell field to rank 0 in global numbering (probes need whole fields); other
  /// ranks get an empty vector.
  std::vector<double> gather_node_field(const std::vector<double>& local, int components) const;
  std::vector<double> gather_cell_field(const std::vector<double>& local, int components) const;

  /// Checkpoints carry the run id and the model's identity (checkpoint_identity.hpp); read_checkpoint refuses one
  /// of another mesh or model (InputError naming what differs) and takes its run id.
  void write_checkpoint(const std::filesystem::path& file) const;
  void read_checkpoint(const std::filesystem::path& file);
  const std::string& run_id() const { return run_id_; }
  void set_run_id(std::string id) { run_id_ = std::move(id); }

  /// Repartitions from the current state, each cell weighted by parallel.solid_cell_weight when some node is
  /// below the liquidus (else 1), and moves the state there through a checkpoint at `scratch` (removed
  /// after). Collective. The run goes on with the same bits (rebalance.cpp).
  void rebalance(const std::filesystem::path& scratch);
  /// Largest rank's summed cell weight over the mean (1 = balanced). Collective.
  double load_imbalance() const;

 private:
  /// Partition (METIS, global cell `weights` on rank 0, none: uniform), local mesh, model and nodal sums.
  void setup(std::span<const int> weights);
  /// Partition weight of each local cell from the current temperatures (rebalance.cpp).
  std::vector<int> cell_weights() const;
  double choose_step(double dt_max);
  /// Throws NumericalError when time.fixed_dt exceeds the current mechanical or thermal limit (preflight.cpp).
  void check_fixed_step() const;
  void apply_kinematic_bcs(double dt);
  double kick_and_drift(double dt);
  void advance_temperatures(double dt);
  void add_external_loads(double t);
  /// Around the interior cells of a kernel pass: the nodal sum across ranks (nothing when the kernels scatter).
  void begin_nodal_sum(double* nodal, int comps, int stride);
  void finish_nodal_sum(double* nodal, int comps, int stride);
  void sum_nodal(double* nodal, int comps, int stride);  ///< begin + finish
  void compute_accelerations(double dt);
  void audit_energy();
  void resolve_tie_constraints();
  void rescale_masses();
  double owned_enthalpy() const;
  void reduce_step_sums(double ke_local, double enthalpy_local, double boundary_local);
  void sum_tie_masses();  ///< tie_mass_ from the current masses (exact, one reduction)
  void reduce_limits();
  /// The SUM reduction across ranks: reduction_[0, exact_count) in place, exactly, and the diagnostics (this
  /// rank's partial sums in, totals out) in the same message. Nothing to do on one rank.
  void reduce_sums(std::size_t exact_count, std::span<double> diagnostics);
  std::string describe_limit(const StableStep& local, double global_dt) const;
  std::string describe_cell(int block, int cell) const;
  std::string describe_node(int node) const;
  std::string locate_non_finite() const;
  std::string locate_fastest_node() const;

  struct TieConstraint {
    bool constrained = false;
    MechanicalBcKind kind = MechanicalBcKind::fixed;
    Table1D value;
  };

  Deck deck_;
  const Mesh& mesh_;  ///< the global mesh (every rank reads it whole)
  Communicator comm_;
  Distribution dist_;
  RowRedistribution node_rows_, cell_rows_;  ///< owned nodes / cells → output blocks (plan_output)
  Mesh local_mesh_;   ///< this rank's cells and their nodes
  Model model_;       ///< built on local_mesh_
  NodalSum nodal_sum_;  ///< corner → node sums in global cell order, across ranks
  /// What finish_nodal_sum gathers: the interface in steps; every node during initialize, whose kernels write
  /// every corner (their forces are summed once, after the loads).
  NodalSum::Scope gather_scope_ = NodalSum::Scope::interface;
  std::vector<MoldContact> contacts_;  ///< one per [[contact]]
  double time_ = 0.0, dt_prev_ = 0.0, dt_nominal_ = 0.0;  ///< dt_nominal_: the step before landing cuts
  long steps_ = 0, steps_since_scaling_ = 0, thermal_substeps_ = 0;
  double enthalpy0_ = 0.0;
  double ke_checkpoint_ = 0.0;  ///< kinetic energy at the last multiple of 256 steps (runaway check)
  EnergyAudit energy_;
  MechanicsSums sums_;
  StableStep mech_limit_, thermal_limit_;  ///< global minimum dt; block/cell are this rank's candidate
  StableStep mech_local_, thermal_local_;  ///< this rank's own limits
  std::vector<TieConstraint> tie_constraints_;  ///< per Model::ties entry
  std::vector<double> tie_force_, tie_mass_;    ///< global sums per tie
  std::vector<ExactSum> reduction_;             ///< scratch of the step's SUM reduction
  std::vector<std::int64_t> reduction_digits_;  ///< its message
  std::vector<double> tie_velocity_;            ///< scratch of the mass-scaling pass
  double kinetic_total_ = 0.0, stored_enthalpy_total_ = 0.0, boundary_heat_total_ = 0.0, boundary_heat_step_ = 0.0;
  double added_mass_ratio_ = 0.0;
  double initial_limit_ = 1e300;  ///< mechanical limit at t = 0 with every cell active (skip_liquid ignored)
  StableStep initial_local_;      ///< this rank's candidate for it
  bool any_failed_ = false;
  std::string dt_control_ = "target";
  std::string run_id_;  ///< identity of this run and of its checkpoints (run_folder.hpp)
};

}  // namespace meniscus
