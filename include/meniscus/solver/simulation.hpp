// SPDX-License-Identifier: MIT
// The explicit coupled increment (Koric, Hibbeler & Thomas 2009, Figure 2) and the run around it.
//
// Temperatures and displacements advance in the same increment without iteration; the gap and the thermal strain
// couple them through the state of the previous increment. One step is a short list of named kernels, in this
// order (docs/theory.md, "The explicit increment"):
//   choose_step                 the step from the limits and the deck (time/step_control.hpp), pure
//   apply_kinematic_bcs         prescribed velocities at n+½ (mechanics/constraints.hpp)
//   kick_and_drift              v^{n+½}, u^{n+1} in one nodal pass (mechanics/nodal_update.hpp)
//   advance_temperatures        forward Euler on the nodal enthalpy, sub-stepped (thermal/heat_conduction.hpp)
//   compute_forces              loads, contact, the material update at u^{n+1}, T^{n+1} and −f_int
//   reduce_step                 the step's one SUM reduction (solver/step_sums.hpp)
//   compute_accelerations       a = f/m, ties, the out-of-plane DOF (mechanics/nodal_update.hpp)
//   commit_material_states, audit_energy, reduce_limits (the one MIN reduction), periodic_passes (the audit window
//   and the automatic step, mass scaling every so often).
// Every nodal sum passes through the NodalExchange, overlapped with the exchange when partitioned, in the one
// order that gives any rank count the serial bits.
#pragma once
#include <array>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "meniscus/contact/mold_contact.hpp"
#include "meniscus/input/deck.hpp"
#include "meniscus/mechanics/internal_force.hpp"
#include "meniscus/mesh/mesh.hpp"
#include "meniscus/model/stable_step.hpp"
#include "meniscus/parallel/communicator.hpp"
#include "meniscus/parallel/distribution.hpp"
#include "meniscus/solver/energy_audit.hpp"
#include "meniscus/solver/nodal_exchange.hpp"
#include "meniscus/solver/output_rows.hpp"
#include "meniscus/solver/step_sums.hpp"
#include "meniscus/time/step_control.hpp"

namespace meniscus {

class ImplicitStepper;

struct RunSummary {
  std::string run_id;
  std::vector<std::string> warnings;  ///< set-up warnings (RunOptions::warnings)
  std::string method = "explicit";  ///< time.method
  long steps = 0;
  double end_time = 0.0, wall_s = 0.0, ns_per_element_step = 0.0, peak_rss_mb = 0.0;
  int elements = 0, nodes = 0, dofs = 0, ranks = 1;
  long thermal_substeps = 0;
  bool interrupted = false;
  std::string status = "completed";  ///< completed | interrupted | stopped | audit failed | failed: <reason>
  AuditVerdict audit = AuditVerdict::within;  ///< the audit's limit the run ended outside, if any
  double ke_se_limit = 0.0, added_mass_limit = 0.0;
  EnergyAudit energy;
  // The implicit method: Newton iterations of the accepted steps, every try, the cut-backs, the linear solves of
  // the failed tries.
  long newton_iterations = 0, heat_iterations = 0, attempts = 0, cutbacks = 0, rejected_iterations = 0;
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
  Simulation(const Simulation&) = delete;  // the contacts and the exchange refer to members
  Simulation& operator=(const Simulation&) = delete;
  ~Simulation();

  /// Sets the t = 0 state: stress-free material, tangents, masses, accelerations (and the implicit stepper).
  void initialize();
  /// One increment of the deck's method, shortened if needed to land exactly on `t_land`: the explicit one
  /// below, or the implicit step (implicit_step.cpp). Throws NumericalError.
  void step(double t_land = unlimited);
  /// The implicit stepper (time.method = "implicit"), else nullptr.
  const ImplicitStepper* implicit() const { return implicit_.get(); }
  /// The whole run: outputs, probes, progress, checkpoints, summary.json. Returns the summary (run.cpp).
  RunSummary run(const RunOptions& options);
  /// After initialize(): what the run checks before its first step (preflight.cpp): every probe point lies in
  /// the mesh (InputError), a fixed step is within the stability limits (NumericalError). Collective.
  void check_before_first_step() const;

  const Model& model() const { return model_; }
  Model& model() { return model_; }
  const Mesh& global_mesh() const { return mesh_; }
  const Communicator& comm() const { return comm_; }
  const Distribution& distribution() const { return dist_; }
  const std::vector<MoldContact>& contacts() const { return contacts_; }
  double time() const { return time_; }
  long steps() const { return steps_; }
  double last_dt() const { return dt_prev_; }
  double nominal_dt() const { return dt_nominal_; }  ///< the last step before any cut to land on an output
  /// The mass-scaling target step now (time.target_dt: a constant, a schedule in simulated time, or the
  /// automatic step).
  double target_dt() const { return deck_.time.auto_step ? auto_dt_ : deck_.time.target_dt(time_); }
  /// What set the automatic step last (target_dt = "auto").
  AutoStepReason auto_step_reason() const { return auto_reason_; }
  const EnergyAudit& energy() const { return energy_; }
  const MechanicsSums& last_mechanics() const { return sums_; }
  const StableStep& mechanical_limit() const { return mech_limit_; }  ///< without safety factor
  const StableStep& thermal_limit() const { return thermal_limit_; }  ///< without safety factor

  /// Plans the moves of fields to this rank's output blocks (output_rows()). Collective; once per partition.
  void plan_output() { output_rows_.plan(comm_, dist_, mesh_); }
  const OutputRows& output_rows() const { return output_rows_; }

  /// Checkpoints carry the run id and the model's identity (checkpoint_identity.hpp); read_checkpoint refuses one
  /// of another mesh or model (InputError naming what differs) and takes its run id (checkpoint.cpp).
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
  /// Partition (METIS, global cell `weights` on rank 0; none: uniform), local mesh, model and nodal sums.
  void setup(std::span<const int> weights);
  /// Partition weight of each local cell from the current temperatures (rebalance.cpp).
  std::vector<int> cell_weights() const;

  /// One implicit step: tried, cut back and tried again until Newton converges, then committed (implicit_step.cpp).
  void implicit_step(double t_land);

  // The kernels of the step, in the order they run (see the top of this file).
  StepLimits limits() const;
  void advance_temperatures(double dt);
  void compute_forces(double t, double dt);
  /// f = −f_int of every cell at the current state through the exchange's sink (set-up passes; the caller
  /// commits the states).
  void update_cells(double dt);
  void reduce_step(double kinetic, double dt);
  void accelerate(double dt);
  void audit_energy();
  void close_audit_window();  ///< KE_w of the window (collective), R_w, the next window from here
  void choose_auto_step();    ///< after an audit window closes (target_dt = "auto")
  /// The passes due every so many steps: the audit window (and the automatic step), the mass scaling.
  void periodic_passes();
  void reduce_limits();
  void rescale_masses();  ///< mass_scaling_pass.cpp
  double owned_enthalpy() const;
  void reduce_tie_masses();
  std::string refusal_message(const StepChoice& choice) const;

  Deck deck_;
  const Mesh& mesh_;  ///< the global mesh (every rank reads it whole)
  Communicator comm_;
  Distribution dist_;
  OutputRows output_rows_;
  Mesh local_mesh_;   ///< this rank's cells and their nodes
  Model model_;       ///< built on local_mesh_
  NodalExchange exchange_;
  GlobalSums global_sums_;
  std::vector<MoldContact> contacts_;  ///< one per [[contact]]
  double time_ = 0.0, dt_prev_ = 0.0, dt_nominal_ = 0.0;  ///< dt_nominal_: the step before landing cuts
  StepControl control_ = StepControl::target;            ///< what set the last step (progress lines)
  long steps_ = 0, steps_since_scaling_ = 0, thermal_substeps_ = 0;
  double enthalpy0_ = 0.0;
  double auto_dt_ = 0.0;  ///< the automatic target step, s
  std::vector<double> window_u0_;  ///< u at the start of the open audit window [node*3 + d]
  double window_t0_ = 0.0;         ///< when the open audit window started, s
  double window_ez0_ = 0.0;        ///< the out-of-plane strain then
  AutoStepReason auto_reason_ = AutoStepReason::growth;
  double ke_checkpoint_ = 0.0;  ///< kinetic energy at the last multiple of 256 steps (runaway check)
  EnergyAudit energy_;
  MechanicsSums sums_;   ///< this rank's sums of the last update
  StepTotals totals_;    ///< over every rank
  MassTotals masses_;    ///< over every rank, at the last mass-scaling pass
  double boundary_heat_step_ = 0.0;
  StableStep mech_limit_, thermal_limit_;  ///< global minimum dt; block/cell are this rank's candidate
  StableStep mech_local_, thermal_local_;  ///< this rank's own limits
  double initial_limit_ = unlimited;  ///< mechanical limit at t = 0 with every cell active (skip_liquid ignored)
  StableStep initial_local_;          ///< this rank's candidate for it
  std::vector<double> tie_momentum_;  ///< scratch of the mass-scaling pass, per tie
  std::vector<double> tie_mass_before_;  ///< scratch of the mass-scaling pass, per tie
  std::array<ExactSum, 1> window_ke_;         ///< the audit window's mean-motion kinetic energy, summed exactly
  std::vector<std::int64_t> window_ke_digits_;  ///< its reduction's scratch
  std::unique_ptr<ImplicitStepper> implicit_;  ///< time.method = "implicit" only
  std::string run_id_;                ///< identity of this run and of its checkpoints (run_folder.hpp)
};

}  // namespace meniscus
