// SPDX-License-Identifier: MIT
// The implicit step as the Simulation takes it (docs/implicit.md, "The implicit step"): the step control of
// time/implicit_step_control.hpp around ImplicitStepper::attempt, then the same commit, energy audit and
// counters as the explicit increment, so that outputs, probes, checkpoints and summary.json are shared.
#include <sstream>

#include "meniscus/core/error.hpp"
#include "meniscus/solver/implicit_stepper.hpp"
#include "meniscus/solver/simulation.hpp"

namespace meniscus {

void Simulation::implicit_step(double t_land) {
  ImplicitStepper& s = *implicit_;
  const ImplicitControl& c = deck_.time.implicit;
  for (;;) {
    const StepChoice choice = choose_implicit_step(s.state.control, t_land - time_);
    const double dt = choice.dt;
    const double t_new = choice.control == StepControl::landing ? t_land : time_ + dt;
    const StepAttempt a = s.attempt(model_, contacts_, time_, dt, t_new);
    if (!a.converged()) {
      ++s.state.counters.cutbacks;
      if (cut_back_implicit_step(c, dt, s.state.control)) continue;
      std::ostringstream m;
      m.precision(10);
      m << "implicit step " << steps_ + 1 << " from t = " << time_ << " s did not converge at dt = " << dt
        << " s after " << s.state.control.cuts - 1 << " cut-backs in a row (the next, " << s.state.control.dt
        << " s, would be below time.min_dt = " << c.min_dt << " s): " << s.describe_failure(model_, a);
      throw NumericalError(m.str());
    }
    // The solution becomes the state; the explicit kernel then gives the stresses, tangent moduli and energy
    // sums at it exactly as an explicit run reports them (the same material update from the same history).
    s.commit(model_, contacts_, dt);
    update_cells(dt);
    boundary_heat_step_ = a.boundary_heat;
    reduce_step(0.0, dt);
    commit_material_states(model_);
    for (MoldContact& k : contacts_) k.update_stiffness(model_);
    dt_nominal_ = choice.nominal;
    control_ = choice.control;
    time_ = t_new;
    dt_prev_ = dt;
    ++steps_;
    audit_energy();
    accept_implicit_step(c, a.iterations, s.state.control);
    return;
  }
}

}  // namespace meniscus
