// SPDX-License-Identifier: MIT
#include "meniscus/time/step_control.hpp"

#include <algorithm>
#include <cmath>

namespace meniscus {

const char* to_string(StepControl control) {
  switch (control) {
    case StepControl::fixed: return "fixed";
    case StepControl::target: return "target";
    case StepControl::mechanical_limit: return "mechanical limit";
    case StepControl::thermal_limit: return "thermal limit";
    case StepControl::landing: return "output time";
    case StepControl::adaptive: return "adaptive";
  }
  return "?";
}

StepChoice choose_step(const TimeControl& tc, double time, double dt_prev, const StepLimits& limits, double dt_max) {
  return choose_step_to(tc, tc.mass_scaling() ? tc.target_dt(time) : 0.0, dt_prev, limits, dt_max);
}

StepChoice choose_step_to(const TimeControl& tc, double target, double dt_prev, const StepLimits& limits,
                          double dt_max) {
  const double f = tc.safety_factor;
  StepChoice c;
  c.from_initial_limit = !std::isfinite(limits.mechanical);
  const double limit = c.from_initial_limit ? limits.initial_mechanical : limits.mechanical;
  double dt_mech = f * limit;
  double dt;
  if (tc.fixed_dt > 0.0) {
    if (tc.fixed_dt > dt_mech) {
      c.refusal = StepRefusal::above_mechanical_limit;
      c.refused_limit = dt_mech;
      return c;
    }
    dt = tc.fixed_dt;
    c.control = StepControl::fixed;
  } else if (tc.mass_scaling()) {
    if (target > dt_mech) {
      // Stiffness rose since the last scaling (cooling): rescale now rather than let the step shrink. The limit
      // scales with √ρ, which the new densities restore for every cell.
      c.rescale_masses = true;
      dt_mech = target;
    }
    dt = std::min(target, dt_mech);
    c.control = StepControl::target;
  } else {
    dt = dt_mech;
    if (dt_prev > 0.0) dt = std::min(dt, 1.1 * dt_prev);
    c.control = StepControl::mechanical_limit;
  }
  const double dt_th = f * limits.thermal;
  if (!tc.thermal_subcycling && dt > dt_th) {
    if (tc.fixed_dt > 0.0) {
      c.refusal = StepRefusal::above_thermal_limit;
      c.refused_limit = dt_th;
      return c;
    }
    dt = dt_th;
    c.control = StepControl::thermal_limit;
  }
  c.nominal = dt;
  const Landing l = land_on_output(dt, dt_max);
  if (l.lands) c.control = StepControl::landing;
  c.dt = l.dt;
  return c;
}

const char* to_string(AutoStepReason reason) {
  switch (reason) {
    case AutoStepReason::growth: return "growth";
    case AutoStepReason::kinetic_energy: return "KE/SE";
    case AutoStepReason::added_mass: return "added mass";
    case AutoStepReason::natural_limit: return "natural limit";
    case AutoStepReason::ceiling: return "a tenth of the run";
  }
  return "?";
}

double auto_ladder_step(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) return dt;
  return std::exp2(std::floor(auto_ladder_rungs * std::log2(dt)) / auto_ladder_rungs);
}

AutoStep next_auto_step(const TimeControl& tc, const AutoStepInput& in) {
  AutoStep s{in.dt * auto_growth, AutoStepReason::growth};
  const double goal = in.shell ? auto_goal : auto_liquid_goal;
  auto cap = [&](double ratio, double limit, AutoStepReason why) {
    if (ratio <= 0.0) return;
    const double dt = in.dt * std::max(auto_shrink, std::sqrt(goal * limit / ratio));
    if (dt < s.dt) s = {dt, why};
  };
  cap(in.ke_se_ratio, tc.energy_ratio_warning, AutoStepReason::kinetic_energy);
  cap(in.added_mass_ratio, tc.added_mass_limit, AutoStepReason::added_mass);
  s.dt = auto_ladder_step(s.dt);
  if (s.dt > 0.1 * tc.end_time) s = {0.1 * tc.end_time, AutoStepReason::ceiling};
  if (s.dt < in.natural_dt) s = {in.natural_dt, AutoStepReason::natural_limit};
  return s;
}

Landing land_on_output(double dt, double dt_max) {
  if (dt >= dt_max) return {dt_max, true};
  // Land in two equal steps rather than one full step and a sliver: a step of 1e-14 s would divide a
  // prescribed displacement's increment by it, and it says nothing about the run's resolution.
  if (dt_max < 2.0 * dt) return {0.5 * dt_max, false};
  return {dt, false};
}

}  // namespace meniscus
