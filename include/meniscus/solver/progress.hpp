// SPDX-License-Identifier: MIT
// The progress line's time to go. A run's steps are not evenly spread over simulated time: a target_dt schedule
// grows the step tenfold as the shell forms (the billet's 35 → 400 µs), so "elapsed × remaining / done" in
// simulated time overestimates the rest by as much. The remaining work is counted in steps instead,
//   N_rest = ∫_t^end ds / Δt(s),   Δt(s) = target_dt(s) with a target (not "auto"), the current step otherwise,
// and the time to go is N_rest times the wall time per step measured over the last progress interval.
#pragma once
#include "meniscus/input/deck.hpp"

namespace meniscus {

/// Steps from time t to `end` at the deck's step schedule (the current step `dt_now` without mass scaling).
double remaining_steps(const TimeControl& time, double t, double end, double dt_now);

}  // namespace meniscus
