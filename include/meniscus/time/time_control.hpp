// SPDX-License-Identifier: MIT
// The deck's [time] table: the run's length, the integration method and how its steps are chosen.
#pragma once

#include "meniscus/core/source_ref.hpp"
#include "meniscus/core/table.hpp"

namespace meniscus {

/// explicit: central-difference mechanics and forward-Euler heat in one increment (the paper's method).
/// implicit: backward-Euler heat and quasi-static mechanics, each solved by Newton–Raphson (its ABAQUS/Standard
/// comparison), on one rank.
enum class TimeMethod { explicit_dynamic, implicit_static };

/// How an implicit step couples heat and mechanics. staggered: heat with the gaps of the last step, then
/// mechanics with the new temperatures (one pass). iterated: the two solves repeated within the step until the
/// temperatures stop changing, so that the gaps and the temperatures belong to the same end-of-step state (the
/// coupled backward-Euler solution, by block Gauss–Seidel).
enum class Coupling { staggered, iterated };

/// Step control of the implicit method (time/implicit_step_control.hpp).
struct ImplicitControl {
  double initial_dt = 1.0e-4;    ///< s, the first step
  double min_dt = 1.0e-7;        ///< s: a step cut below this stops the run (exit 3)
  double max_dt = 0.01;          ///< s
  double growth = 1.5;           ///< step × this after two easy steps in a row
  double cutback = 0.25;         ///< step × this after a Newton failure
  int easy_iterations = 4;       ///< a step is easy when heat and mechanics each took at most this many iterations
  int max_iterations = 12;       ///< Newton iterations before the step is cut back
  double tolerance = 1.0e-6;     ///< mechanics: ‖r‖∞ over the force scale of the step
  double stabilization = 1.0e-8; ///< ε of the springs ε K_ee (x_e − x_e^n) that hold floating parts
  Coupling coupling = Coupling::staggered;
  double coupling_tolerance = 1.0e-3;  ///< K: iterated coupling stops when no temperature moves more than this
  int coupling_iterations = 10;        ///< passes before an iterated step is cut back
};

struct TimeControl {
  double end_time = 0.0;             ///< s
  TimeMethod method = TimeMethod::explicit_dynamic;
  SourceRef method_where;            ///< the time.method key (or the [time] table when absent), for messages
  /// s vs simulated time s: > 0 switches variable mass scaling on to reach this step. A schedule lets the step
  /// grow once a shell carries the strain energy (all its values > 0).
  Table1D target_dt{0.0};
  /// target_dt = "auto": the step is chosen as the run goes, the largest that keeps the energy audit inside its
  /// limits (time/step_control.hpp, next_auto_step).
  bool auto_step = false;
  bool mass_scaling() const { return auto_step || target_dt.y().front() > 0.0; }
  double fixed_dt = 0.0;             ///< s; > 0 forces this step (no mass scaling); refused above a stability limit
  int mass_scaling_interval = 100;   ///< steps between recomputations of the scaled masses
  double safety_factor = 0.9;        ///< applied to every stability limit
  bool thermal_subcycling = true;    ///< thermal sub-steps inside one mechanical step when its limit is lower
  double bulk_viscosity = 0.06;      ///< linear bulk viscosity coefficient (damps volumetric ringing)
  double energy_ratio_warning = 0.05;  ///< the audit's limit on KE/(SE + W_p) over a window (the paper's 5 %)
  int audit_window = 1000;           ///< steps per window of the kinetic/stored energy ratio
  double added_mass_limit = 1e9;     ///< the audit's limit on (Σm_s − Σm)/Σm
  bool audit_fails_run = true;       ///< audit = "fail": a run ending outside a limit exits with exit_audit_failure
  /// The strand's quasi-static motion is the one its molds carry it with (reference_motion = "mold"): it starts
  /// with that velocity, mass scaling adds mass moving with it, and the audit's KE is that of v − v_mold.
  bool mold_reference_motion = false;
  double checkpoint_every = 0.0;     ///< s of simulated time; 0 = only on SIGINT/failure
  double progress_interval = 1.0;    ///< s of wall time between progress lines
  ImplicitControl implicit;          ///< time.method = "implicit" only
};

}  // namespace meniscus
