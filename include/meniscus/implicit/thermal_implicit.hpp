// SPDX-License-Identifier: MIT
// One backward-Euler step of the enthalpy form of the heat equation on the whole model, by Newton's method
// (paper eqs. 12–13, with the explicit's lumped capacity):
//
//   R_a(H) = C_a (H_a − H_aⁿ)/Δt − Q_a(T(H)) = 0   at every free node,   T = T(H) node by node
//   Q = the explicit's heat flow (thermal/heat_conduction.hpp: k(T̄_e) per cell, flux and convection at t_{n+1}),
//       and the gap heat of the mold contacts (contact/mold_contact.hpp) when the workspace names them
//   [C (dH/dT)/Δt − ∂Q/∂T] ΔT = −R,   ΔH_a = (dH/dT)_a ΔT_a,   H ← H + ΔH,   T = T(H)
//
// The linear system is the paper's eq. 13 (Newton on the nodal temperatures with the consistent dH/dT), but
// the step is applied to the enthalpy and T read back from the table T(H): this is Newton's method on R(H), whose
// slope ∂R_a/∂H_a = C_a/Δt + k G_aa dT/dH is bounded and smallest in the mushy range, so the iterates cross the
// solidus and liquidus kinks without the overshoot that Newton on T(H)'s inverse suffers where dH/dT jumps by
// L/ΔT_mush (a 0.1 K range: ×4500). Nedjar 2002 (Comput. Struct. 80:9) and Swaminathan & Voller 1992 (Metall.
// Trans. B 23:651) make the same choice. Measured (docs/implicit.md): with the update in T the Weiner–Boley
// Stefan problem does not converge without a line search and needs up to 21 iterations with one; in H it needs
// ≤ 9 with none, and a line search on ‖R‖ only slows it (the productive first overshoot raises ‖R‖).
//
// Energy: after convergence, the step ends as the explicit one does, H^{n+1} = Hⁿ + Δt Q(T^{n+1})/C and
// T = T(H^{n+1}) (advance_enthalpy), so Σ C ΔH equals the boundary heat to round-off whatever the tolerance;
// the converged R ≈ 0 only makes T(H^{n+1}) the Newton temperature.
//
// ∂Q/∂T holds k′(T̄) and h′(T) terms, so the Jacobian is unsymmetric: a general (LU) solver. One rank only.
#pragma once
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "meniscus/contact/mold_contact.hpp"
#include "meniscus/implicit/linear_solver.hpp"
#include "meniscus/implicit/sparse_matrix.hpp"
#include "meniscus/model/model.hpp"

namespace meniscus {

struct HeatNewtonOptions {
  int max_iterations = 30;
  double relative_tolerance = 1e-12;     ///< ‖R‖∞ against the largest nodal flow term at the start, −
  double temperature_tolerance = 1e-10;  ///< or max |ΔT| below this, K
};

struct HeatStepReport {
  bool converged = false;
  int iterations = 0;       ///< linear solves
  double boundary_heat = 0.0;  ///< J that entered in the step (surface flows and prescribed-temperature reactions)
};

/// The Jacobian's pattern (the node graph of the cells), the solver with its analysis, and the scratch, sized
/// once for a model.
struct ImplicitHeatWorkspace {
  SparseMatrix jacobian;
  std::unique_ptr<LinearSolver> solver;
  bool analyzed = false;
  std::vector<double> enthalpy, residual, step, dhdt, history;  ///< per node (history: per iteration)
  std::vector<std::uint8_t> fixed;  ///< 1 at prescribed-temperature nodes
  /// Mold contacts whose gap heat Q = h_g (T_m − T) A enters R and its slope the Jacobian's diagonal, with their
  /// committed gaps (staggered) or those of their last implicit force evaluation (`trial_gaps`).
  std::span<const MoldContact> contacts;
  bool trial_gaps = false;
  std::vector<double> contact_slope;  ///< −∂Q/∂T of the gap heat per node, W/K
};

ImplicitHeatWorkspace make_implicit_heat_workspace(const Model& model, LinearSolverKind kind = default_general_solver());

/// The Newton system at the iterate ws.enthalpy (the prescribed nodes at their values): sets model.T = T(H) at
/// the free nodes, model.heat = Q(T) at t_new, ws.residual = R (0 at prescribed nodes) and returns ‖R‖∞; with
/// `jacobian`, also ws.jacobian = C (dH/dT)/Δt − ∂Q/∂T (prescribed rows and columns eliminated) and ws.dhdt.
double evaluate_heat_system(Model& model, double dt, double t_new, ImplicitHeatWorkspace& ws, bool jacobian);

/// Advances model.H and model.T from t_n to t_new = t_n + dt by backward Euler; model.heat ends as Q(T^{n+1}).
/// On non-convergence (the caller cuts the step back) the model keeps its last iterate's temperatures and the
/// start-of-step enthalpy. ws.history holds ‖R‖∞ of every iteration.
HeatStepReport advance_enthalpy_implicit(Model& model, double dt, double t_new, ImplicitHeatWorkspace& ws,
                                         const HeatNewtonOptions& options = {});

}  // namespace meniscus
