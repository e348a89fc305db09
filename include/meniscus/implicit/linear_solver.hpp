// SPDX-License-Identifier: MIT
// Sparse direct solvers of the implicit Newton behind one small interface: analyse the pattern once, factorize
// the values of every iteration, solve.
//
//   eigen_ldlt  Eigen SimplicialLDLT, AMD ordering            symmetric (the mechanical tangent, tangent.hpp)
//   eigen_lu    Eigen SparseLU, COLAMD ordering               general (the heat Jacobian: k′(T) and h′(T) terms)
//   cholmod     CHOLMOD supernodal LLᵀ (SuiteSparse), AMD/METIS   symmetric positive definite
//   umfpack     UMFPACK multifrontal LU (SuiteSparse)         general
// The choice between them was made by measurement (docs/implicit.md, "Sparse direct solver"; benchmarks/implicit/
// bench_linear_solver.cpp). Davis 2006, "Direct Methods for Sparse Linear Systems" (SIAM), describes all four.
// One virtual call per factorization, never inside an element loop.
#pragma once
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "meniscus/implicit/sparse_matrix.hpp"

namespace meniscus {

enum class LinearSolverKind { eigen_ldlt, eigen_lu, cholmod, umfpack };

const char* linear_solver_name(LinearSolverKind kind);
/// Whether the solver was compiled in (the SuiteSparse ones need libsuitesparse-dev at configure time).
bool linear_solver_available(LinearSolverKind kind);
/// Whether it needs a symmetric matrix (it reads one triangle).
bool linear_solver_symmetric(LinearSolverKind kind);

/// The solver chosen by measurement for symmetric (mechanics) and general (heat) systems.
LinearSolverKind default_symmetric_solver();
LinearSolverKind default_general_solver();

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  /// Symbolic analysis (fill-reducing ordering, elimination tree) of a's pattern; again only if it changes.
  virtual void analyze(const SparseMatrix& a) = 0;
  /// Numerical factorization of a's current values (analyze() first). False when singular or indefinite for a
  /// Cholesky.
  virtual bool factorize(const SparseMatrix& a) = 0;
  /// x = A⁻¹ b with the last factorization (b and x may not alias).
  virtual void solve(std::span<const double> b, std::span<double> x) = 0;
  /// Entries of the factors (L, or L + U), for the memory comparison.
  virtual std::int64_t factor_nonzeros() const = 0;
  virtual LinearSolverKind kind() const = 0;
};

/// Throws std::invalid_argument when the kind is not compiled in.
std::unique_ptr<LinearSolver> make_linear_solver(LinearSolverKind kind);

}  // namespace meniscus
