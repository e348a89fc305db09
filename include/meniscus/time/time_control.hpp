// SPDX-License-Identifier: MIT
// The deck's [time] table: the run's length and how its steps are chosen.
#pragma once

#include "meniscus/core/table.hpp"

namespace meniscus {

struct TimeControl {
  double end_time = 0.0;             ///< s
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
  double checkpoint_every = 0.0;     ///< s of simulated time; 0 = only on SIGINT/failure
  double progress_interval = 1.0;    ///< s of wall time between progress lines
};

}  // namespace meniscus
