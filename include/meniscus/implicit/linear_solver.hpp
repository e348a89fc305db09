// SPDX-License-Identifier: MIT
// Sparse direct solvers of the implicit Newton behind one small interface: analyse the pattern once, factorize
// the values of every iteration, solve.
//
//   eigen_ldlt  Eigen SimplicialLDLT, AMD ordering             symmetric (reads the lower triangle)
//   eigen_lu    Eigen SparseLU, COLAMD ordering                general
//   cholmod     CHOLMOD supernodal LLᵀ (SuiteSparse), AMD      symmetric positive definite — the default for the
//               mechanical tangent (symmetric: material/tangent.hpp)
//   umfpack     UMFPACK multifrontal LU (SuiteSparse)          general — the default for the heat Jacobian (k′(T),
//               h′(T) make it unsymmetric) and for any unsymmetric tangent
// Chosen by measurement on a 150k-DOF 2-D slice (docs/implicit.md, "Sparse direct solver";
// benchmarks/implicit/compare_solvers.sh): CHOLMOD factorizes 6.5× faster than SimplicialLDLT with the same
// memory, UMFPACK 2.2× faster than SparseLU with 30 % less. Davis 2006, "Direct Methods for Sparse Linear
// Systems" (SIAM), describes all four. A Cholesky of an indefinite matrix fails (factorize() returns false).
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

std::unique_ptr<LinearSolver> make_linear_solver(LinearSolverKind kind);

}  // namespace meniscus
