// SPDX-License-Identifier: MIT
#include "meniscus/time/implicit_step_control.hpp"

#include <algorithm>

namespace meniscus {

ImplicitStepState first_implicit_step(const ImplicitControl& c) { return {std::min(c.initial_dt, c.max_dt), 0, 0}; }

StepChoice choose_implicit_step(const ImplicitStepState& state, double dt_max) {
  StepChoice c;
  c.control = StepControl::adaptive;
  c.nominal = state.dt;
  const Landing l = land_on_output(state.dt, dt_max);
  c.dt = l.dt;
  if (l.lands) c.control = StepControl::landing;
  return c;
}

void accept_implicit_step(const ImplicitControl& c, int iterations, ImplicitStepState& state) {
  state.cuts = 0;
  state.easy_streak = iterations <= c.easy_iterations ? state.easy_streak + 1 : 0;
  if (state.easy_streak >= 2) {
    state.dt = std::min(c.growth * state.dt, c.max_dt);
    state.easy_streak = 0;
  }
}

bool cut_back_implicit_step(const ImplicitControl& c, double dt_tried, ImplicitStepState& state) {
  state.dt = c.cutback * dt_tried;
  state.easy_streak = 0;
  ++state.cuts;
  return state.dt >= c.min_dt;
}

}  // namespace meniscus
