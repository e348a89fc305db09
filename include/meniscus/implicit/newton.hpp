// SPDX-License-Identifier: MIT
// Global Newton–Raphson with the exact tangent and a sparse direct solve (paper eqs. 8–9):
//
//   K(x_i) Δx_i = −r(x_i),   x_{i+1} = x_i + Δx_i,   until ‖r‖∞ ≤ max(ε_rel ‖r(x_0)‖∞, ε_abs)
//
// Prescribed DOFs hold the values the caller put in x: their residual entries (the reactions) are left out of
// the norm and of the solve, and K is eliminated symmetrically (SparseMatrix::eliminate), so Δx = 0 there. With
// the consistent tangent the residual falls quadratically near the root, r_{i+1} ≤ C r_i² (Simo & Taylor 1985,
// CMAME 48:101; tests/implicit/test_newton.cpp measures C on plastic patches). The symbolic analysis of K runs
// once per workspace; the values are refactorized every iteration (full Newton, as the paper's implicit runs).
// This is the building block of the implicit stepper, not the stepper: no step control, no cut-back.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "meniscus/implicit/linear_solver.hpp"
#include "meniscus/implicit/sparse_matrix.hpp"

namespace meniscus {

struct NewtonOptions {
  int max_iterations = 20;
  double relative_tolerance = 1e-10;  ///< on ‖r‖∞ against the first residual
  double absolute_tolerance = 0.0;    ///< units of r
  double scaled_tolerance = 0.0;      ///< on ‖r‖∞ against ws.scale, which `assemble` sets (a force scale)
  int diverging_iterations = 0;       ///< give up when ‖r‖∞ grew this many iterations in a row (0: never)
  /// Line search on g(α) = Δx·r(x + αΔx) (the slope of the incremental potential along the step, when there is
  /// one): α = 1 unless g(1) > 0 with |g(1)| > line_search_ratio |g(0)| (the step overshoots the minimum along
  /// its line), then Illinois regula falsi on g for at most line_search_steps residuals (Crisfield 1991,
  /// "Non-linear Finite Element Analysis of Solids and Structures" vol. 1, §9.3).
  bool line_search = false;
  double line_search_ratio = 0.8;
  int line_search_steps = 6;
};

enum class NewtonStatus { converged, not_converged, singular, material_failure };

struct NewtonReport {
  NewtonStatus status = NewtonStatus::not_converged;
  int iterations = 0;  ///< linear solves
  int worst_dof = -1;  ///< where ‖r‖∞ was reached in the last residual
  int line_searches = 0;  ///< iterations whose step was shortened, α < 1
  bool converged() const { return status == NewtonStatus::converged; }
};

/// Scratch of one Newton solve, sized once: the residual, the correction, the residual history (‖r_i‖∞ for
/// i = 0 … iterations) and the solver with its symbolic analysis.
struct NewtonWorkspace {
  std::vector<double> residual, correction, history;
  std::vector<double> trial, trial_residual;  ///< the line search's iterate and residual
  std::unique_ptr<LinearSolver> solver;
  bool analyzed = false;
  double scale = 0.0;  ///< set by `assemble` for NewtonOptions::scaled_tolerance
  NewtonWorkspace(int size, LinearSolverKind kind, int max_iterations = 64)
      : residual(static_cast<std::size_t>(size)), correction(static_cast<std::size_t>(size)),
        trial(static_cast<std::size_t>(size)), trial_residual(static_cast<std::size_t>(size)),
        solver(make_linear_solver(kind)) {
    history.reserve(static_cast<std::size_t>(max_iterations) + 1);
  }
};

namespace detail {

/// The step length α along ws.correction (see NewtonOptions::line_search); ws.residual holds −r(x).
template <class Assemble>
double line_search(Assemble& assemble, std::span<const double> x, std::span<const std::uint8_t> fixed,
                   NewtonWorkspace& ws, const NewtonOptions& options) {
  double g0 = 0.0;
  for (std::size_t d = 0; d < x.size(); ++d)
    if (!fixed[d]) g0 -= ws.correction[d] * ws.residual[d];
  if (!(g0 < 0.0)) return 1.0;  // not a descent direction of the potential: take the full step
  auto slope = [&](double alpha) {
    for (std::size_t d = 0; d < x.size(); ++d) ws.trial[d] = x[d] + alpha * ws.correction[d];
    if (!assemble(std::span<const double>(ws.trial), std::span<double>(ws.trial_residual), nullptr))
      return std::numeric_limits<double>::infinity();  // a material failure: shorter
    double g = 0.0;
    for (std::size_t d = 0; d < x.size(); ++d)
      if (!fixed[d]) g += ws.correction[d] * ws.trial_residual[d];
    return g;
  };
  const double limit = options.line_search_ratio * std::abs(g0);
  double hi = 1.0, g_hi = slope(1.0);
  if (!(g_hi > limit)) return 1.0;  // at or short of the minimum along the line
  double lo = 0.0, g_lo = g0, alpha = 1.0;
  int side = 0;  // Illinois: halve the kept end's g when the same end stays twice
  for (int k = 0; k < options.line_search_steps; ++k) {
    alpha = std::isfinite(g_hi) ? lo - g_lo * (hi - lo) / (g_hi - g_lo) : 0.5 * (lo + hi);
    alpha = std::clamp(alpha, lo + 0.05 * (hi - lo), hi - 0.05 * (hi - lo));
    const double g = slope(alpha);
    if (std::abs(g) <= limit) break;
    if (g < 0.0) {
      lo = alpha, g_lo = g;
      if (side == -1) g_hi *= 0.5;
      side = -1;
    } else {
      hi = alpha, g_hi = g;
      if (side == 1) g_lo *= 0.5;
      side = 1;
    }
  }
  return alpha;
}

}  // namespace detail

/// Solves r(x) = 0. `assemble(x, r, K)` fills r (and K when K is not null) at x and returns false when the
/// material update failed; it may set ws.scale and mark more DOFs in `fixed` (DOFs without stiffness, held).
/// `fixed[d]` marks prescribed DOFs.
template <class Assemble>
NewtonReport newton_solve(Assemble&& assemble, std::span<double> x, std::span<const std::uint8_t> fixed,
                          SparseMatrix& K, NewtonWorkspace& ws, const NewtonOptions& options) {
  NewtonReport report;
  ws.history.clear();
  double first = 0.0;
  for (int it = 0;; ++it) {
    if (!assemble(std::span<const double>(x), std::span<double>(ws.residual), &K)) {
      report.status = NewtonStatus::material_failure;
      return report;
    }
    double norm = 0.0;
    for (std::size_t d = 0; d < x.size(); ++d) {
      if (fixed[d]) ws.residual[d] = 0.0;
      if (std::abs(ws.residual[d]) > norm) norm = std::abs(ws.residual[d]), report.worst_dof = static_cast<int>(d);
    }
    ws.history.push_back(norm);
    if (it == 0) first = norm;
    const double tolerance =
        std::max({options.relative_tolerance * first, options.absolute_tolerance, options.scaled_tolerance * ws.scale});
    if (norm <= tolerance || norm == 0.0) {
      report.status = NewtonStatus::converged;
      return report;
    }
    if (it == options.max_iterations) return report;
    if (!(norm < 1e300)) return report;  // not finite: no solve can help
    if (options.diverging_iterations > 0 && it >= options.diverging_iterations) {
      bool growing = true;
      for (int k = 0; k < options.diverging_iterations; ++k)
        growing = growing && ws.history[static_cast<std::size_t>(it - k)] > ws.history[static_cast<std::size_t>(it - k - 1)];
      if (growing) return report;
    }
    K.eliminate(fixed);
    if (!ws.analyzed) {
      ws.solver->analyze(K);
      ws.analyzed = true;
    }
    if (!ws.solver->factorize(K)) {
      report.status = NewtonStatus::singular;
      return report;
    }
    for (double& r : ws.residual) r = -r;
    ws.solver->solve(ws.residual, ws.correction);
    const double alpha = options.line_search ? detail::line_search(assemble, x, fixed, ws, options) : 1.0;
    if (alpha < 1.0) ++report.line_searches;
    for (std::size_t d = 0; d < x.size(); ++d) x[d] += alpha * ws.correction[d];
    report.iterations = it + 1;
  }
}

}  // namespace meniscus
