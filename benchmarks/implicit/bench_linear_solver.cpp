// SPDX-License-Identifier: MIT
// The sparse direct solvers of implicit/linear_solver.hpp on a funnel-slice-sized 2-D problem, one solver per
// process so that its peak memory is its own (run by compare_solvers.sh; never a pass/fail test).
//
//   elastic: the mechanical tangent of an n×n quad4 box (generalized plane strain, so one dense e_z row and
//            column, as the funnel slice has), symmetry planes on x = 0 and y = 0: 2(n+1)² + 1 DOFs,
//            symmetric positive definite — every solver;
//   heat:    the backward-Euler heat Jacobian of the same mesh at temperatures 1000 → 1500 °C (1450 °C for the
//            elastic one) (the Weiner–Boley
//            tables, k(T) makes it unsymmetric): (n+1)² DOFs — the LU solvers.
// Printed (CSV): solver, problem, DOFs, nonzeros of A and of the factors, CPU seconds of the symbolic analysis,
// of one numerical factorization (median of 3) and of one solve (median of 5), the wall seconds of the
// factorization, the peak resident memory the solver added over the assembled system (MB; VmHWM reset before the
// analysis), and the relative residual ‖Ax − b‖/‖b‖. BLAS threads: set OPENBLAS_NUM_THREADS=1 for CPU figures.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include "../solver/box_case.hpp"
#include "meniscus/implicit/linear_solver.hpp"
#include "meniscus/implicit/mechanics_implicit.hpp"
#include "meniscus/solver/build_model.hpp"
#include "meniscus/implicit/thermal_implicit.hpp"

using namespace meniscus;

namespace {

double cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}
double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// VmRSS or VmHWM of this process, MB.
double status_mb(const char* key) {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind(key, 0) == 0) return std::stod(line.substr(std::strlen(key))) / 1024.0;
  return 0.0;
}
void reset_peak() { std::ofstream("/proc/self/clear_refs") << "5"; }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

LinearSolverKind parse_kind(const std::string& s) {
  for (LinearSolverKind k : {LinearSolverKind::eigen_ldlt, LinearSolverKind::eigen_lu, LinearSolverKind::cholmod,
                             LinearSolverKind::umfpack})
    if (s == linear_solver_name(k)) return k;
  throw std::invalid_argument("unknown solver " + s);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: bench_linear_solver SOLVER CELLS elastic|heat\n");
    return 2;
  }
  const MpiSession mpi(&argc, &argv);
  const LinearSolverKind kind = parse_kind(argv[1]);
  const int n = std::stoi(argv[2]);
  const bool heat = std::string(argv[3]) == "heat";
  const bench::BoxCase c = bench::make_box_case(2, Integration::reduced, n);
  Model m = build_model(c.deck, c.mesh);
  double xmax = 0.0;
  for (int i = 0; i < m.num_nodes; ++i) xmax = std::max(xmax, m.x[3 * i]);
  for (int i = 0; i < m.num_nodes; ++i) {
    // solid everywhere for the mechanics (cells above the liquidus are skipped: no stiffness), through the
    // mushy range for the heat
    m.T[i] = 1000.0 + (heat ? 500.0 : 450.0) * m.x[3 * i] / xmax;
    m.H[i] = m.thermal_materials[m.node_material[i]].enthalpy(m.T[i]);
  }
  make_all_stress_free(m);
  SparseMatrix a;
  if (heat) {
    ImplicitHeatWorkspace ws = make_implicit_heat_workspace(m, LinearSolverKind::eigen_lu);
    std::copy(m.H.begin(), m.H.end(), ws.enthalpy.begin());
    for (double& h : ws.enthalpy) h -= 1e3;  // a step of cooling: the capacity and conduction terms both matter
    evaluate_heat_system(m, 0.1, 0.1, ws, true);
    a = std::move(ws.jacobian);
  } else {
    const MechanicsDofs dofs = mechanics_dofs(m);
    a = mechanics_matrix(m, dofs);
    std::vector<double> r(dofs.size());
    assemble_mechanics(m, dofs, m.u, 0.0, 0.1, r, &a);
    std::vector<std::uint8_t> fixed(dofs.size(), 0);
    for (int i = 0; i < m.num_nodes; ++i) {
      if (m.x[3 * i] == 0.0) fixed[dofs.dof(i, 0)] = 1;
      if (m.x[3 * i + 1] == 0.0) fixed[dofs.dof(i, 1)] = 1;
    }
    a.eliminate(fixed);
  }
  const int size = a.size();
  std::vector<double> b(size), x(size), ax(size);
  for (int i = 0; i < size; ++i) b[i] = std::sin(0.001 * i) + 0.5;
  auto solver = make_linear_solver(kind);
  const double rss_before = status_mb("VmRSS:");
  reset_peak();
  double t0 = cpu_seconds();
  solver->analyze(a);
  const double analyze = cpu_seconds() - t0;
  std::vector<double> factorize, factorize_wall, solve;
  for (int k = 0; k < 3; ++k) {
    t0 = cpu_seconds();
    const double w0 = wall_seconds();
    if (!solver->factorize(a)) {
      std::fprintf(stderr, "%s: factorization failed\n", argv[1]);
      return 3;
    }
    factorize.push_back(cpu_seconds() - t0);
    factorize_wall.push_back(wall_seconds() - w0);
  }
  for (int k = 0; k < 5; ++k) {
    t0 = cpu_seconds();
    solver->solve(b, x);
    solve.push_back(cpu_seconds() - t0);
  }
  const double peak = status_mb("VmHWM:") - rss_before;
  a.multiply(x, ax);
  double num = 0.0, den = 0.0;
  for (int i = 0; i < size; ++i) num += (ax[i] - b[i]) * (ax[i] - b[i]), den += b[i] * b[i];
  std::printf("%s,%s,%d,%lld,%lld,%.4f,%.4f,%.4f,%.5f,%.1f,%.2e\n", argv[1], heat ? "heat" : "elastic", size,
              static_cast<long long>(a.nonzeros()), static_cast<long long>(solver->factor_nonzeros()), analyze,
              median(factorize), median(factorize_wall), median(solve), peak, std::sqrt(num / den));
  return 0;
}
