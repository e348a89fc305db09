// SPDX-License-Identifier: MIT
// What a run checks before its first step, and `meniscus check` with it: the probe points lie in the mesh and a
// fixed step is within the stability limits at t = 0. Both fail before any output file exists.
#include "meniscus/core/error.hpp"
#include "meniscus/io/line_probe.hpp"
#include "meniscus/solver/simulation.hpp"

namespace meniscus {

void Simulation::check_before_first_step() const {
  if (!deck_.output.probes.empty()) LineProbes(mesh_, deck_.output.probes);  // locates every point or throws
  // The step policy's own refusal of a fixed step, at the t = 0 limits.
  const StepChoice c = choose_step(deck_.time, time_, dt_prev_, limits(), unlimited);
  if (c.refusal != StepRefusal::none) throw NumericalError(refusal_message(c));
}

}  // namespace meniscus
