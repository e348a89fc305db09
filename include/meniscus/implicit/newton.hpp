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
};

enum class NewtonStatus { converged, not_converged, singular, material_failure };

struct NewtonReport {
  NewtonStatus status = NewtonStatus::not_converged;
  int iterations = 0;  ///< linear solves
  bool converged() const { return status == NewtonStatus::converged; }
};

/// Scratch of one Newton solve, sized once: the residual, the correction, the residual history (‖r_i‖∞ for
/// i = 0 … iterations) and the solver with its symbolic analysis.
struct NewtonWorkspace {
  std::vector<double> residual, correction, history;
  std::unique_ptr<LinearSolver> solver;
  bool analyzed = false;
  NewtonWorkspace(int size, LinearSolverKind kind, int max_iterations = 64)
      : residual(static_cast<std::size_t>(size)), correction(static_cast<std::size_t>(size)),
        solver(make_linear_solver(kind)) {
    history.reserve(static_cast<std::size_t>(max_iterations) + 1);
  }
};

/// Solves r(x) = 0. `assemble(x, r, K)` fills r (and K when K is not null) at x and returns false when the
/// material update failed. `fixed[d]` marks prescribed DOFs.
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
      norm = std::max(norm, std::abs(ws.residual[d]));
    }
    ws.history.push_back(norm);
    if (it == 0) first = norm;
    if (norm <= std::max(options.relative_tolerance * first, options.absolute_tolerance) || norm == 0.0) {
      report.status = NewtonStatus::converged;
      return report;
    }
    if (it == options.max_iterations) return report;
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
    for (std::size_t d = 0; d < x.size(); ++d) x[d] += ws.correction[d];
    report.iterations = it + 1;
  }
}

}  // namespace meniscus
