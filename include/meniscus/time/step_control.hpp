// SPDX-License-Identifier: MIT
// The step-size policy of the explicit increment, as a pure function of the deck's [time] table and the current
// stability limits (eqs. 18 and 23–24 of Koric, Hibbeler & Thomas 2009, each with the safety factor f):
//
//   fixed_dt > 0      Δt = fixed_dt, refused above f·Δt_mech or (without thermal sub-cycling) f·Δt_th
//   target_dt > 0     Δt = target (variable mass scaling: when the target exceeds f·Δt_mech the masses must be
//                     rescaled before the step, which restores f·Δt_mech ≥ target)
//   neither           Δt = f·Δt_mech, growing by at most 10 % a step (LULESH's deltatimemultub)
//   then              Δt ≤ f·Δt_th unless the heat sub-cycles, and Δt shortened to land on the next output time:
//                     exactly on it when it is within one step, in two equal steps when it is within two (no
//                     sliver of a step before an output).
//
// target_dt = "auto" takes the target of next_auto_step in place of the deck's, otherwise the same rules.
//
// Until some cell is active (all liquid and skipped) the running mechanical limit is unlimited; the limit of
// every cell evaluated as if active at t = 0 stands in for it.
#pragma once

#include "meniscus/time/time_control.hpp"

namespace meniscus {

enum class StepControl { fixed, target, mechanical_limit, thermal_limit, landing, adaptive };
/// "fixed", "target", "mechanical limit", "thermal limit", "output time", "adaptive" (progress lines;
/// adaptive: the implicit method's Newton-driven step).
const char* to_string(StepControl control);

enum class StepRefusal { none, above_mechanical_limit, above_thermal_limit };

/// Stability limits without the safety factor, s.
struct StepLimits {
  double mechanical;          ///< running limit of the active cells (unlimited when none is active)
  double initial_mechanical;  ///< every cell as if active at t = 0
  double thermal;
};

struct StepChoice {
  double dt = 0.0;       ///< the step to take, s
  double nominal = 0.0;  ///< the step before a landing cut, s (sizes the out-of-plane generalized mass)
  StepControl control = StepControl::target;
  bool rescale_masses = false;  ///< the target exceeds the mechanical limit: rescale before stepping
  StepRefusal refusal = StepRefusal::none;
  bool from_initial_limit = false;  ///< the mechanical limit used is the t = 0 all-cells one
  double refused_limit = 0.0;       ///< f × the limit that refuses a fixed step, s
};

/// A step `dt` shortened to land on an output `dt_max` away: exactly on it when within one step (lands), in two
/// equal steps when within two.
struct Landing {
  double dt = 0.0;
  bool lands = false;
};
Landing land_on_output(double dt, double dt_max);

/// The step from `time` (the previous one `dt_prev`, 0 at the start), at most `dt_max` to the next landing.
StepChoice choose_step(const TimeControl& tc, double time, double dt_prev, const StepLimits& limits, double dt_max);
/// The same with the mass-scaling target given (the automatic one, or the deck's at `time`).
StepChoice choose_step_to(const TimeControl& tc, double target, double dt_prev, const StepLimits& limits,
                          double dt_max);

// The automatic mass-scaled step (target_dt = "auto"), chosen again at every audit window. At a quasi-static
// state the velocities are set by the load, not by the step, and the scaled masses grow as Δt²
// (mechanics/mass_scaling.hpp), so both audited ratios scale as Δt²: the step that brings a ratio R measured at Δt
// to a goal G is Δt √(G/R).
//   - Once some cell is solid the goal is a sixteenth of each limit (auto_goal). The window's ratio is a mean over
//     the whole slice, and the part of it that inertia alters most, the corner of a billet curling away from the
//     mold, holds little of the strain energy: measured on the billet, a quarter of the limit moved the corner
//     shell 6.9 % when the step was halved, an eighth 5.2 %, a sixteenth 3.8 % (docs/theory.md).
//   - While every cell is liquid or mushy the ratio steers the step but is not judged (energy_audit.hpp): its goal
//     is the limit itself (auto_liquid_goal). There is no shell to protect; the step only has to keep the slice
//     following the mold. The billet's hand schedule ran that phase at ratios of 0.03 to 0.29 and passed its
//     halving test.
// The step grows by at most auto_growth a window and shrinks by at most auto_shrink; it never falls below the
// natural limit f·Δt_mech (where nothing is scaled) and never rises above a tenth of the run (the set-up's refusal).
inline constexpr double auto_goal = 1.0 / 16.0, auto_liquid_goal = 1.0, auto_growth = 2.0, auto_shrink = 0.25;

/// What set the automatic step.
enum class AutoStepReason { growth, kinetic_energy, added_mass, natural_limit, ceiling };
/// "growth", "KE/SE", "added mass", "natural limit", "a tenth of the run".
const char* to_string(AutoStepReason reason);

/// The audit of the last window, as the automatic step sees it.
struct AutoStepInput {
  double dt = 0.0;                ///< the target of the window, s
  double ke_se_ratio = 0.0;       ///< R_w (0 when the window held no stored energy)
  double added_mass_ratio = 0.0;  ///< at the window's mass scaling
  double natural_dt = 0.0;        ///< f·Δt_mech with the physical masses, s
  bool shell = true;              ///< some cell was solid in the window (else the ratio steers with the liquid goal)
};

struct AutoStep {
  double dt = 0.0;
  AutoStepReason reason = AutoStepReason::growth;
};

/// The step rounded down to the ladder 2^(k/auto_ladder_rungs) s (k an integer): the ratios the step is chosen
/// from carry the strain energy, a sum whose last bits depend on how the cells are split among ranks; on a ladder
/// a step differs between rank counts only if a ratio falls within those last bits of a rung (about one chance
/// in 10¹¹ per choice), so an automatic run is bit for bit the same on any rank count. A rung is 1.1 %.
inline constexpr double auto_ladder_rungs = 64.0;
double auto_ladder_step(double dt);

/// The next window's target step (pure).
AutoStep next_auto_step(const TimeControl& tc, const AutoStepInput& in);

}  // namespace meniscus
