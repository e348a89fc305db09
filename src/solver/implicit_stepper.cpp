// SPDX-License-Identifier: MIT
#include "meniscus/solver/implicit_stepper.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "meniscus/mechanics/constraints.hpp"
#include "meniscus/solver/diagnostics.hpp"

namespace meniscus {
namespace {

std::string history_text(const std::vector<double>& h) {
  std::ostringstream s;
  s.precision(3);
  for (std::size_t k = 0; k < h.size(); ++k) s << (k ? ", " : "") << h[k];
  return s.str();
}

}  // namespace

ImplicitStepper::ImplicitStepper(const TimeControl& time, Model& model, std::span<MoldContact> contacts)
    : control_(time.implicit), system_(make_equilibrium_system(model, contacts, time.implicit.stabilization)),
      newton_(system_.dofs.size(), system_.symmetric ? default_symmetric_solver() : default_general_solver(),
              time.implicit.max_iterations),
      heat_(make_implicit_heat_workspace(model)) {
  state.control = first_implicit_step(control_);
  heat_.contacts = contacts;
  x_.assign(static_cast<std::size_t>(system_.dofs.size()), 0.0);
  T_start_.assign(model.T.size(), 0.0);
  H_start_.assign(model.H.size(), 0.0);
  T_pass_.assign(model.T.size(), 0.0);
  molds_.resize(contacts.size());
  heat_history_.reserve(heat_.history.capacity());
}

void ImplicitStepper::restore(Model& m, std::span<MoldContact> contacts) const {
  std::copy(T_start_.begin(), T_start_.end(), m.T.begin());
  std::copy(H_start_.begin(), H_start_.end(), m.H.begin());
  for (std::size_t k = 0; k < contacts.size(); ++k) contacts[k].set_mold_state(molds_[k]);
}

StepAttempt ImplicitStepper::attempt(Model& m, std::span<MoldContact> contacts, double t, double dt, double t_new) {
  StepAttempt a;
  ++state.counters.attempts;
  // (i) the start state, the step's prescribed velocities and the predictor
  std::copy(m.T.begin(), m.T.end(), T_start_.begin());
  std::copy(m.H.begin(), m.H.end(), H_start_.begin());
  for (std::size_t k = 0; k < contacts.size(); ++k) molds_[k] = contacts[k].mold_state();
  start_equilibrium_step(m, system_);
  newton_.scale = 0.0;
  apply_kinematic_bcs(m, t, dt);
  predict_equilibrium(m, system_, dt, x_);
  HeatNewtonOptions heat_options;
  heat_options.max_iterations = control_.max_iterations;
  NewtonOptions options;
  options.max_iterations = control_.max_iterations;
  options.relative_tolerance = 0.0;
  options.scaled_tolerance = control_.tolerance;
  options.diverging_iterations = 3;
  options.line_search = true;  // perfectly plastic points (a cell born at yield) make a full step overshoot
  auto assemble = [&](std::span<const double> x, std::span<double> r, SparseMatrix* K) {
    const EquilibriumAssembly e = assemble_equilibrium(m, contacts, system_, x, t_new, dt, r, K != nullptr);
    // The force scale of the step: the largest of its iterates (a cell that contracts freely ends with almost
    // no force, the step's loads were not small).
    newton_.scale = std::max(newton_.scale, e.scale);
    a.spring_force = e.spring_force;
    return e.material.converged;
  };
  const int passes = control_.coupling == Coupling::iterated ? control_.coupling_iterations : 1;
  for (int pass = 0; pass < passes; ++pass) {
    // (ii) heat from the step's start, with the gaps of the step's start (staggered, and the first pass) or of
    // the last mechanics pass
    if (pass > 0) {
      std::copy(m.T.begin(), m.T.end(), T_pass_.begin());
      std::copy(H_start_.begin(), H_start_.end(), m.H.begin());
    }
    heat_.trial_gaps = pass > 0;
    const HeatStepReport h = advance_enthalpy_implicit(m, dt, t_new, heat_, heat_options);
    a.heat_iterations += h.iterations;
    a.boundary_heat = h.boundary_heat;
    heat_history_.assign(heat_.history.begin(), heat_.history.end());
    if (!h.converged) {
      a.failure = AttemptFailure::heat;
      break;
    }
    // (iii) mechanics at T^{n+1}
    for (MoldContact& c : contacts) c.move_mold(t_new);
    a.mechanics = newton_solve(assemble, std::span<double>(x_), system_.fixed, system_.K, newton_, options);
    a.newton_iterations += a.mechanics.iterations;
    ++a.passes;
    if (!a.mechanics.converged()) {
      a.failure = AttemptFailure::mechanics;
      break;
    }
    if (a.spring_force > control_.tolerance * newton_.scale) {  // the springs hold a load: no equilibrium
      a.failure = AttemptFailure::stabilization;
      break;
    }
    if (pass == 0) continue;
    double change = 0.0;
    for (std::size_t i = 0; i < T_pass_.size(); ++i) change = std::max(change, std::abs(m.T[i] - T_pass_[i]));
    if (change <= control_.coupling_tolerance) break;
    if (pass + 1 == passes) a.failure = AttemptFailure::coupling;
  }
  a.iterations = std::max(a.heat_iterations, a.newton_iterations);
  if (a.converged()) {
    state.counters.newton_iterations += a.newton_iterations;
    state.counters.heat_iterations += a.heat_iterations;
    state.counters.coupling_passes += a.passes;
  } else {
    state.counters.rejected_iterations += a.newton_iterations + a.heat_iterations;
    restore(m, contacts);
  }
  return a;
}

void ImplicitStepper::commit(Model& m, std::span<MoldContact> contacts, double dt) {
  const std::vector<double>& u = system_.u;  // expanded at the last (converged) residual
  for (std::size_t d = 0; d < u.size(); ++d) {
    m.v[d] = (u[d] - m.u[d]) / dt;
    m.u[d] = u[d];
  }
  OutOfPlane& z = m.out_of_plane;
  if (system_.dofs.gps) {
    const double ez = x_[static_cast<std::size_t>(system_.dofs.ez())];
    z.rate = (ez - z.strain) / dt;
    z.strain = ez;
  }
  for (MoldContact& c : contacts) c.commit_implicit();
}

std::string ImplicitStepper::describe_failure(const Model& m, const StepAttempt& a) const {
  std::ostringstream s;
  if (a.failure == AttemptFailure::heat) {
    s << "the heat Newton did not converge in " << control_.max_iterations << " iterations; ‖R‖∞ (W): "
      << history_text(heat_history_);
    return s.str();
  }
  if (a.failure == AttemptFailure::coupling) {
    s << "the iterated coupling did not settle within " << control_.coupling_iterations << " passes (time.coupling_tolerance "
      << control_.coupling_tolerance << " K)";
    return s.str();
  }
  if (a.failure == AttemptFailure::stabilization) {
    s << "the mechanics converged only with the stabilizing springs carrying " << a.spring_force
      << " N, above the equilibrium tolerance " << control_.tolerance * newton_.scale
      << " N: no equilibrium without them (a load past what the body can carry?); ‖r‖∞ (N): "
      << history_text(newton_.history);
    return s.str();
  }
  const NewtonReport& r = a.mechanics;
  s << "the mechanics Newton "
    << (r.status == NewtonStatus::singular           ? "met a singular tangent"
        : r.status == NewtonStatus::material_failure ? "met a material point whose local Newton failed"
                                                     : "did not converge")
    << " after " << r.iterations << " iterations (tolerance " << control_.tolerance << " x force scale "
    << newton_.scale << " N); ‖r‖∞ (N): " << history_text(newton_.history);
  const int e = r.worst_dof;
  if (e >= 0) {
    const MechanicsDofs& d = system_.dofs;
    if (d.gps && e == d.ez()) {
      s << "; largest at the out-of-plane strain DOF";
    } else {
      s << "; largest at component " << e % d.dim << (d.rotation_of(e / d.dim) ? " (local axes of a mirror plane)" : "")
        << " of " << describe_node(m, e / d.dim);
    }
  }
  return s.str();
}

}  // namespace meniscus
