// SPDX-License-Identifier: MIT
// The four sparse direct solvers behind LinearSolver (see the header).
#include "meniscus/implicit/linear_solver.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <Eigen/UmfPackSupport>
#include <stdexcept>

namespace meniscus {
namespace {

using Matrix = Eigen::SparseMatrix<double>;
using VectorMap = Eigen::Map<const Eigen::VectorXd>;
using VectorOut = Eigen::Map<Eigen::VectorXd>;

/// Eigen-style decompositions share analyzePattern / factorize / solve.
template <class Decomposition, LinearSolverKind Kind>
class EigenSolver final : public LinearSolver {
 public:
  void analyze(const SparseMatrix& a) override { solver_.analyzePattern(a.eigen()); }
  bool factorize(const SparseMatrix& a) override {
    solver_.factorize(a.eigen());
    return solver_.info() == Eigen::Success;
  }
  void solve(std::span<const double> b, std::span<double> x) override {
    VectorOut(x.data(), static_cast<Eigen::Index>(x.size())) =
        solver_.solve(VectorMap(b.data(), static_cast<Eigen::Index>(b.size())));
  }
  std::int64_t factor_nonzeros() const override;
  LinearSolverKind kind() const override { return Kind; }

 private:
  Decomposition solver_;
};

using Ldlt = Eigen::SimplicialLDLT<Matrix, Eigen::Lower, Eigen::AMDOrdering<int>>;
using Lu = Eigen::SparseLU<Matrix, Eigen::COLAMDOrdering<int>>;

template <>
std::int64_t EigenSolver<Ldlt, LinearSolverKind::eigen_ldlt>::factor_nonzeros() const {
  return solver_.matrixL().nestedExpression().nonZeros();
}
template <>
std::int64_t EigenSolver<Lu, LinearSolverKind::eigen_lu>::factor_nonzeros() const {
  return solver_.nnzL() + solver_.nnzU();
}

using Cholmod = Eigen::CholmodSupernodalLLT<Matrix, Eigen::Lower>;
using Umfpack = Eigen::UmfPackLU<Matrix>;
template <>
std::int64_t EigenSolver<Cholmod, LinearSolverKind::cholmod>::factor_nonzeros() const {
  return static_cast<std::int64_t>(const_cast<Cholmod&>(solver_).cholmod().lnz);  // from the analysis
}
template <>
std::int64_t EigenSolver<Umfpack, LinearSolverKind::umfpack>::factor_nonzeros() const {
  return solver_.matrixL().nonZeros() + solver_.matrixU().nonZeros();  // extracts copies: statistics only
}

}  // namespace

const char* linear_solver_name(LinearSolverKind kind) {
  switch (kind) {
    case LinearSolverKind::eigen_ldlt: return "eigen_ldlt";
    case LinearSolverKind::eigen_lu: return "eigen_lu";
    case LinearSolverKind::cholmod: return "cholmod";
    case LinearSolverKind::umfpack: return "umfpack";
  }
  return "?";
}

bool linear_solver_symmetric(LinearSolverKind kind) {
  return kind == LinearSolverKind::eigen_ldlt || kind == LinearSolverKind::cholmod;
}

LinearSolverKind default_symmetric_solver() { return LinearSolverKind::cholmod; }

LinearSolverKind default_general_solver() { return LinearSolverKind::umfpack; }

std::unique_ptr<LinearSolver> make_linear_solver(LinearSolverKind kind) {
  switch (kind) {
    case LinearSolverKind::eigen_ldlt: return std::make_unique<EigenSolver<Ldlt, LinearSolverKind::eigen_ldlt>>();
    case LinearSolverKind::eigen_lu: return std::make_unique<EigenSolver<Lu, LinearSolverKind::eigen_lu>>();
    case LinearSolverKind::cholmod: return std::make_unique<EigenSolver<Cholmod, LinearSolverKind::cholmod>>();
    case LinearSolverKind::umfpack: return std::make_unique<EigenSolver<Umfpack, LinearSolverKind::umfpack>>();
  }
  throw std::invalid_argument("unknown linear solver kind");
}

}  // namespace meniscus
