// SPDX-License-Identifier: MIT
// Global Newton–Raphson on small plastic patches under imposed displacement, with nothing but the implicit
// pieces (mechanics residual and consistent tangent, sparse assembly, direct solver):
//  - it converges, and quadratically: over the last iterations before round-off, (r_{k+1}/r_0)/(r_k/r_0)² stays
//    bounded (linear convergence would make it grow like r_0/r_k);
//  - the converged displacements do not depend on the direct solver (LDLᵀ against CHOLMOD or LU);
// for quad4 plane strain and generalized plane strain (e_z solved with the rest), hex8, reduced and full
// integration, J2 (Weiner–Boley-like, perfectly plastic) and the steel's Kozlowski III at 1300–1400 °C.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <variant>
#include <vector>

#include "implicit/implicit_models.hpp"
#include "meniscus/implicit/mechanics_implicit.hpp"
#include "meniscus/implicit/newton.hpp"

using namespace meniscus;

namespace {

struct Patch {
  std::string name;
  test::ModelSpec spec;
  double t_cold, t_hot;
  double dt;
  LinearSolverKind solver;
};

struct Outcome {
  NewtonReport report;
  std::vector<double> history;
  double inelastic = 0.0;
  std::vector<double> solution;
};

/// Imposed displacement: x = 0 fixed in x, y = 0 fixed in y (and z = 0 in z), the far faces pulled (y) and
/// pushed (x) by 0.3 % and 0.15 % of the side; everything else free.
Outcome solve_patch(const Patch& p) {
  Model m = test::make_model(p.spec);
  test::set_temperature_ramp(m, p.t_cold, p.t_hot);
  const MechanicsDofs dofs = mechanics_dofs(m);
  const int n = dofs.size();
  const double L = 0.01;
  std::vector<std::uint8_t> fixed(n, 0);
  std::vector<double> x(n, 0.0);
  for (int i = 0; i < m.num_nodes; ++i)
    for (int d = 0; d < m.dim; ++d) {
      const double c = m.x[i * 3 + d];
      if (c < 1e-12) fixed[dofs.dof(i, d)] = 1;
      if (c > L * (1 - 1e-9)) {
        fixed[dofs.dof(i, d)] = 1;
        x[dofs.dof(i, d)] = (d == 1 ? 3e-3 : -1.5e-3) * L;
      }
    }
  SparseMatrix K = mechanics_matrix(m, dofs);
  NewtonWorkspace ws(n, p.solver);
  std::vector<double> u(static_cast<std::size_t>(m.num_nodes) * 3, 0.0);
  auto assemble = [&](std::span<const double> xs, std::span<double> r, SparseMatrix* k) {
    for (int i = 0; i < m.num_nodes; ++i)
      for (int d = 0; d < m.dim; ++d) u[i * 3 + d] = xs[dofs.dof(i, d)];
    return assemble_mechanics(m, dofs, u, dofs.gps ? xs[dofs.ez()] : 0.0, p.dt, r, k).converged;
  };
  NewtonOptions options;
  options.relative_tolerance = 1e-11;
  Outcome out;
  out.report = newton_solve(assemble, x, fixed, K, ws, options);
  out.history = ws.history;
  int total = 0, inelastic = 0;
  for (const Block& b : m.blocks)
    std::visit(
        [&](const auto& mp) {
          for (const auto& s : mp.new_state) ++total, inelastic += s.law != ActiveLaw::elastic;
        },
        b.material);
  out.inelastic = double(inelastic) / total;
  out.solution = x;
  return out;
}

}  // namespace

TEST(Newton, PlasticPatchesConvergeQuadratically) {
  using test::ModelSpec;
  const LinearSolverKind sym = default_symmetric_solver();
  const Patch patches[] = {
      {"quad4 plane strain reduced, J2", {2, 4, Integration::reduced, PlaneMode::plane_strain, false, false}, 1100, 1450, 1.0, sym},
      {"quad4 plane strain full, J2", {2, 4, Integration::full, PlaneMode::plane_strain, false, false}, 1100, 1450, 1.0, LinearSolverKind::eigen_ldlt},
      {"quad4 GPS reduced, J2", {2, 4, Integration::reduced, PlaneMode::generalized_plane_strain, false, false}, 1100, 1450, 1.0, sym},
      {"quad4 GPS full, Kozlowski 1300-1400 C", {2, 4, Integration::full, PlaneMode::generalized_plane_strain, true, false}, 1300, 1400, 1.0, sym},
      {"quad4 plane strain reduced, Kozlowski 1300-1400 C", {2, 4, Integration::reduced, PlaneMode::plane_strain, true, false}, 1300, 1400, 0.2, LinearSolverKind::eigen_ldlt},
      {"hex8 reduced, J2", {3, 3, Integration::reduced, PlaneMode::plane_strain, false, false}, 1100, 1450, 1.0, sym},
      {"hex8 full, Kozlowski 1300-1400 C", {3, 3, Integration::full, PlaneMode::plane_strain, true, false}, 1300, 1400, 1.0, sym},
  };
  for (const Patch& p : patches) {
    const Outcome o = solve_patch(p);
    const auto& h = o.history;
    std::printf("%-46s %-10s its %d, inelastic %3.0f %%, r_k/r_0:", p.name.c_str(), linear_solver_name(p.solver),
                o.report.iterations, 100 * o.inelastic);
    for (double r : h) std::printf(" %.1e", r / h[0]);
    std::printf("\n");
    ASSERT_TRUE(o.report.converged()) << p.name;
    EXPECT_GT(o.inelastic, 0.5) << p.name;  // a plastic patch, not an elastic one
    EXPECT_GE(o.report.iterations, 3) << p.name;
    EXPECT_LE(o.report.iterations, 12) << p.name;
    // the quadratic rate: pairs in the asymptotic range (r_k/r_0 ≤ 1e-2) whose predicted r_{k+1} is still
    // above round-off ((r_k/r_0)² ≥ 1e-14)
    double worst = 0.0;
    int pairs = 0;
    for (std::size_t k = 1; k + 1 < h.size(); ++k) {
      const double a = h[k] / h[0], b = h[k + 1] / h[0];
      if (a > 1e-2 || a * a < 1e-14) continue;
      worst = std::max(worst, b / (a * a));
      ++pairs;
    }
    std::printf("    quadratic constant max (r_{k+1}/r_0)/(r_k/r_0)^2 = %.3g over %d pairs\n", worst, pairs);
    EXPECT_GE(pairs, 1) << p.name;
    EXPECT_LT(worst, 1e2) << p.name;
  }
}

TEST(Newton, SolutionDoesNotDependOnTheDirectSolver) {
  using test::ModelSpec;
  for (const bool steel : {false, true}) {
    Patch p{"quad4 GPS", {2, 4, Integration::reduced, PlaneMode::generalized_plane_strain, steel, false},
            steel ? 1300.0 : 1100.0, steel ? 1400.0 : 1450.0, 1.0, LinearSolverKind::eigen_ldlt};
    const Outcome a = solve_patch(p);
    for (LinearSolverKind kind : {LinearSolverKind::eigen_lu, LinearSolverKind::cholmod, LinearSolverKind::umfpack}) {
      p.solver = kind;
      const Outcome b = solve_patch(p);
      ASSERT_TRUE(a.report.converged() && b.report.converged());
      double scale = 0.0, diff = 0.0;
      for (std::size_t i = 0; i < a.solution.size(); ++i) {
        scale = std::max(scale, std::abs(a.solution[i]));
        diff = std::max(diff, std::abs(a.solution[i] - b.solution[i]));
      }
      EXPECT_LT(diff, 1e-9 * scale) << linear_solver_name(kind) << (steel ? " steel" : " J2");
    }
  }
}
