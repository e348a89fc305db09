// SPDX-License-Identifier: MIT
// The implicit step (docs/implicit.md, "The implicit step"): backward-Euler heat, then quasi-static mechanics, on
// the same Model, kernels and contacts as the explicit increment, tried from the step's start state and cut
// back when a Newton solve fails.
//
//   attempt(t, Δt):  save T, H and the molds                       (the start state for a cut-back)
//                    apply_kinematic_bcs                           prescribed velocities of the step
//                    predict_equilibrium                           x = u^n + Δt v (equations)
//                    advance_enthalpy_implicit                     heat, with the gaps of the last step
//                    move_mold, newton_solve(assemble_equilibrium)   mechanics at T^{n+1}
//                    [iterated coupling: heat again with the new gaps, mechanics again, until T settles]
//                    on failure: T, H and the molds restored; model.u, the material history and the contact
//                    state were never touched
//
// Staggered coupling is the default: the gap of the heat solve is the one at t_n. The mechanics feeds back into
// the heat only through the gap, so this lags one step there and nowhere else; without contact the two couplings
// are the same solution (time.coupling = "iterated" repeats both until T settles). The whole stepper is scratch sized once; within a step only the
// direct solvers allocate (their numeric factors, every factorization).
#pragma once
#include <array>
#include <span>
#include <string>
#include <vector>

#include "meniscus/contact/mold_contact.hpp"
#include "meniscus/implicit/equilibrium.hpp"
#include "meniscus/implicit/newton.hpp"
#include "meniscus/implicit/thermal_implicit.hpp"
#include "meniscus/model/model.hpp"
#include "meniscus/time/implicit_step_control.hpp"

namespace meniscus {

/// Counters of an implicit run (summary.json; checkpointed with the step controller).
struct ImplicitCounters {
  long newton_iterations = 0;  ///< mechanics linear solves, accepted steps only
  long heat_iterations = 0;    ///< heat linear solves, accepted steps only
  long attempts = 0;           ///< every try, the failed ones included
  long cutbacks = 0;
  long coupling_passes = 0;    ///< heat + mechanics passes (one per step when staggered)
  long rejected_iterations = 0;  ///< linear solves of the failed tries (their cost)
};

struct ImplicitRunState {
  ImplicitStepState control;
  ImplicitCounters counters;
};

enum class AttemptFailure { none, heat, mechanics, stabilization, coupling };

struct StepAttempt {
  AttemptFailure failure = AttemptFailure::none;
  int iterations = 0;  ///< the larger of the heat and mechanics Newton iterations (summed over coupling passes)
  int heat_iterations = 0, newton_iterations = 0, passes = 0;
  double boundary_heat = 0.0;  ///< J that entered in the step (the last heat pass)
  double spring_force = 0.0;   ///< what the stabilizing springs carry at the solution, N
  NewtonReport mechanics;
  bool converged() const { return failure == AttemptFailure::none; }
};

class ImplicitStepper {
 public:
  ImplicitStepper(const TimeControl& time, Model& model, std::span<MoldContact> contacts);

  /// Tries the step from t to t_new = t + dt (see the top of this file). On success the solution is in
  /// displacements() and the model's T, H; commit() makes it the state.
  StepAttempt attempt(Model& model, std::span<MoldContact> contacts, double t, double dt, double t_new);
  /// u ← the solution, v ← Δu/Δt, e_z and its rate, the contacts' state.
  void commit(Model& model, std::span<MoldContact> contacts, double dt);

  /// What the failed attempt saw: the Newton residual histories, and where the mechanics residual peaked.
  std::string describe_failure(const Model& model, const StepAttempt& a) const;

  ImplicitRunState state;

 private:
  void restore(Model& model, std::span<MoldContact> contacts) const;
  ImplicitControl control_;
  EquilibriumSystem system_;
  NewtonWorkspace newton_;
  ImplicitHeatWorkspace heat_;
  std::vector<double> x_;                 ///< the equations' values
  std::vector<double> T_start_, H_start_, T_pass_;  ///< per node
  std::vector<std::array<double, 3>> molds_;        ///< per contact, the mold at the step's start
  std::vector<double> heat_history_;      ///< ‖R‖∞ of the last heat solve tried
};

}  // namespace meniscus
