// SPDX-License-Identifier: MIT
// Sparse assembly and the direct solvers:
//  - the pattern holds exactly the couplings of the elements, and block assembly equals a dense assembly;
//  - elimination zeroes the prescribed rows and columns, keeps symmetry, puts 1 on their diagonals;
//  - every compiled-in solver solves an elastic stiffness (symmetric) and, for the LU ones, an unsymmetric
//    heat-like matrix, to the accuracy of a dense LU of the same matrix.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <vector>

#include "implicit/implicit_models.hpp"
#include "meniscus/implicit/linear_solver.hpp"
#include "meniscus/implicit/mechanics_implicit.hpp"
#include "meniscus/implicit/sparse_matrix.hpp"

using namespace meniscus;

TEST(SparseMatrix, PatternAndBlockAssemblyMatchADenseAssembly) {
  // three overlapping "elements" on 7 DOFs, one with an absent slot
  const std::vector<std::int32_t> dofs = {0, 2, 4, 1, 2, 3, 5, 6, 3, -1, 6, 0};
  SparseMatrix k(7, 4, dofs);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> r(-1, 1);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(7, 7);
  Eigen::MatrixXi coupled = Eigen::MatrixXi::Identity(7, 7);
  for (int e = 0; e < 3; ++e) {
    double ke[16];
    for (double& x : ke) x = r(rng);
    k.add_block(&dofs[e * 4], 4, ke);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const int a = dofs[e * 4 + i], b = dofs[e * 4 + j];
        if (a < 0 || b < 0) continue;
        dense(a, b) += ke[i * 4 + j];
        coupled(a, b) = 1;
      }
  }
  EXPECT_EQ(k.nonzeros(), coupled.sum());
  const Eigen::MatrixXd assembled(k.eigen());
  EXPECT_LT((assembled - dense).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_THROW(k.add(4, 5, 1.0), std::logic_error);  // DOFs 4 and 5 share no element

  std::vector<std::uint8_t> fixed(7, 0);
  fixed[2] = 1;
  k.eliminate(fixed);
  const Eigen::MatrixXd e(k.eigen());
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(e(2, i), i == 2 ? 1.0 : 0.0);
    EXPECT_EQ(e(i, 2), i == 2 ? 1.0 : 0.0);
  }
  std::vector<double> x(7, 1.0), y(7);
  k.multiply(x, y);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(y[i], e.row(i).sum(), 1e-15);
}

TEST(SparseMatrix, EverySolverMatchesADenseLu) {
  // symmetric: the elastic stiffness of a hex8 box fixed on x = 0
  test::ModelSpec spec;
  spec.dim = 3;
  spec.cells = 3;
  Model m = test::make_model(spec);
  test::set_temperature_ramp(m, 1100, 1100);
  const MechanicsDofs dofs = mechanics_dofs(m);
  SparseMatrix k = mechanics_matrix(m, dofs);
  std::vector<double> r(dofs.size());
  assemble_mechanics(m, dofs, std::vector<double>(m.num_nodes * 3, 0.0), 0.0, 1.0, r, &k);
  std::vector<std::uint8_t> fixed(dofs.size(), 0);
  for (int i = 0; i < m.num_nodes; ++i)
    if (m.x[i * 3] < 1e-12)
      for (int d = 0; d < 3; ++d) fixed[dofs.dof(i, d)] = 1;
  k.eliminate(fixed);
  EXPECT_LT(k.asymmetry(), 1e-15);
  // unsymmetric: the same pattern, the stiffness plus a skew part (as k′(T) adds to the heat Jacobian)
  SparseMatrix g = k;
  {
    auto& e = g.eigen();
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-0.05, 0.05);
    const double scale = Eigen::MatrixXd(k.eigen()).cwiseAbs().maxCoeff();
    for (int j = 0; j < e.cols(); ++j)
      for (int p = e.outerIndexPtr()[j]; p < e.outerIndexPtr()[j + 1]; ++p)
        if (e.innerIndexPtr()[p] != j && !fixed[j] && !fixed[e.innerIndexPtr()[p]]) e.valuePtr()[p] += scale * u(rng);
  }
  EXPECT_GT(g.asymmetry(), 1e-3);
  const int n = dofs.size();
  std::vector<double> b(n), x(n);
  for (int i = 0; i < n; ++i) b[i] = fixed[i] ? 0.0 : std::sin(0.37 * i);
  const Eigen::VectorXd bv = Eigen::Map<Eigen::VectorXd>(b.data(), n);
  for (const SparseMatrix* a : {&k, &g}) {
    const bool symmetric = a == &k;
    const Eigen::VectorXd ref = Eigen::MatrixXd(a->eigen()).partialPivLu().solve(bv);
    for (LinearSolverKind kind : {LinearSolverKind::eigen_ldlt, LinearSolverKind::eigen_lu, LinearSolverKind::cholmod,
                                  LinearSolverKind::umfpack}) {
      if (!symmetric && linear_solver_symmetric(kind)) continue;
      auto solver = make_linear_solver(kind);
      solver->analyze(*a);
      ASSERT_TRUE(solver->factorize(*a)) << linear_solver_name(kind);
      solver->solve(b, x);
      double err = 0.0;
      for (int i = 0; i < n; ++i) err = std::max(err, std::abs(x[i] - ref[i]));
      EXPECT_LT(err, 1e-10 * ref.cwiseAbs().maxCoeff()) << linear_solver_name(kind) << (symmetric ? " sym" : " unsym");
      EXPECT_GT(solver->factor_nonzeros(), a->nonzeros() / 4) << linear_solver_name(kind);
      // refactorizing new values on the analysed pattern
      ASSERT_TRUE(solver->factorize(*a));
    }
  }
}
