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

}  // namespace meniscus
