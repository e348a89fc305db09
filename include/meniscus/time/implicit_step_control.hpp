// SPDX-License-Identifier: MIT
// The step-size policy of the implicit method, as pure functions of the deck's [time] table and the Newton
// iteration counts, after ABAQUS/Standard's automatic incrementation (the paper's implicit runs went from
// 1e-4 s to 0.01 s in the billet):
//
//   first step        Δt = initial_dt
//   after a success   Δt ← min(growth · Δt, max_dt) when this step and the one before were easy (heat and
//                     mechanics each converged within easy_iterations); otherwise unchanged
//   after a failure   Δt ← cutback · Δt, and the step is tried again from the same state; below min_dt the run
//                     stops (exit 3)
//   then              Δt shortened to land on the next output time (land_on_output, shared with the explicit
//                     method): exactly when within one step, in two equal steps when within two. A landing cut
//                     does not change the controller's step.
#pragma once

#include "meniscus/time/step_control.hpp"
#include "meniscus/time/time_control.hpp"

namespace meniscus {

/// The controller's state between steps (checkpointed with the run).
struct ImplicitStepState {
  double dt = 0.0;       ///< the step to try next, before any landing cut, s
  int easy_streak = 0;   ///< consecutive easy steps just before it
  int cuts = 0;          ///< cut-backs since the last accepted step
};

ImplicitStepState first_implicit_step(const ImplicitControl& control);

/// The step to try now: state.dt, cut to land on an output `dt_max` away.
StepChoice choose_implicit_step(const ImplicitStepState& state, double dt_max);

/// After an accepted step that took `iterations` Newton iterations (the larger of heat and mechanics).
void accept_implicit_step(const ImplicitControl& control, int iterations, ImplicitStepState& state);

/// After a failed attempt at step `dt_tried`: the next try is cutback × dt_tried. False when that is below
/// min_dt (the run cannot go on).
bool cut_back_implicit_step(const ImplicitControl& control, double dt_tried, ImplicitStepState& state);

}  // namespace meniscus
