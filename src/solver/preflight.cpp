// SPDX-License-Identifier: MIT
// What a run checks before its first step, and `meniscus check` with it: the probe points lie in the mesh and a
// fixed step is within the stability limits at t = 0. Both fail before any output file exists.
#include <sstream>

#include "meniscus/core/error.hpp"
#include "meniscus/io/line_probe.hpp"
#include "meniscus/solver/simulation.hpp"

namespace meniscus {

void Simulation::check_fixed_step() const {
  const TimeControl& tc = deck_.time;
  if (!(tc.fixed_dt > 0.0)) return;
  const double f = tc.safety_factor;
  // Until some cell is active the running limit is infinite; the all-cells limit at t = 0 stands in for it.
  const bool active = mech_limit_.dt < 1e299;
  const double limit = active ? mech_limit_.dt : initial_limit_;
  if (tc.fixed_dt > f * limit) {
    std::ostringstream s;
    s << "fixed_dt = " << tc.fixed_dt << " s exceeds the mechanical stability limit (eqs. 23-24) " << f * limit
      << " s (= " << f << " x " << limit << " s) set by "
      << (active ? describe_limit(mech_local_, mech_limit_.dt)
                 : describe_limit(initial_local_, initial_limit_) + " (evaluated as if active: every cell is still liquid)")
      << " at t = " << time_ << " s; lower time.fixed_dt or use time.target_dt with mass scaling";
    throw NumericalError(s.str());
  }
  const double dt_th = f * thermal_limit_.dt;
  if (!tc.thermal_subcycling && tc.fixed_dt > dt_th) {
    std::ostringstream s;
    s << "fixed_dt = " << tc.fixed_dt << " s exceeds the thermal stability limit (eq. 18) " << dt_th << " s (= " << f
      << " x " << thermal_limit_.dt << " s) set by " << describe_limit(thermal_local_, thermal_limit_.dt)
      << " at t = " << time_ << " s; lower time.fixed_dt or set time.thermal_subcycling = true";
    throw NumericalError(s.str());
  }
}

void Simulation::check_before_first_step() const {
  if (!deck_.output.probes.empty()) LineProbes(mesh_, deck_.output.probes);  // locates every point or throws
  check_fixed_step();
}

}  // namespace meniscus
