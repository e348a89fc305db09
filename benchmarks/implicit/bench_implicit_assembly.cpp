// SPDX-License-Identifier: MIT
// ns per cell of the implicit assembly against the explicit internal force, on the boxes of bench_element
// (box_case.hpp: the Weiner–Boley J2 material, temperatures 1000 → 1450 °C across x, a fixed displacement
// u = ε(x + 0.3 y, −0.5 y + 0.2 x, −0.5 z) from a stress-free state, ε = 1e-5 elastic or 1e-3 plastic):
//
//   explicit:  compute_internal_forces (material update + internal force + hourglass + stable step)
//   residual:  assemble_mechanics without K (material update + internal force + hourglass)
//   tangent:   assemble_mechanics with K (also the consistent tangent, B^T D B and the sparse scatter)
//   heat:      evaluate_heat_system with the Jacobian (heat flow + conduction Jacobian + capacity)
// 100×100 quad4 (generalized plane strain) and 20³ hex8, full and reduced. items_per_second = cells per second.
#include <benchmark/benchmark.h>

#include <variant>

#include "../solver/box_case.hpp"
#include "meniscus/implicit/mechanics_implicit.hpp"
#include "meniscus/solver/build_model.hpp"
#include "meniscus/implicit/thermal_implicit.hpp"
#include "meniscus/mechanics/internal_force.hpp"

using namespace meniscus;

namespace {

int box_size(int dim) { return dim == 2 ? 100 : 20; }

Model prepare(int dim, Integration integration, double strain) {
  const bench::BoxCase c = bench::make_box_case(dim, integration, box_size(dim));
  Model m = build_model(c.deck, c.mesh);
  double xmax = 0.0;
  for (int i = 0; i < m.num_nodes; ++i) xmax = std::max(xmax, m.x[3 * i]);
  for (int i = 0; i < m.num_nodes; ++i) {
    m.T[i] = 1000.0 + 450.0 * m.x[3 * i] / xmax;
    m.H[i] = m.thermal_materials[m.node_material[i]].enthalpy(m.T[i]);
  }
  make_all_stress_free(m);
  for (int i = 0; i < m.num_nodes; ++i) {
    const double* x = &m.x[3 * i];
    m.u[3 * i + 0] = strain * (x[0] + 0.3 * x[1]);
    m.u[3 * i + 1] = strain * (-0.5 * x[1] + 0.2 * x[0]);
    m.u[3 * i + 2] = dim == 3 ? -0.5 * strain * x[2] : 0.0;
  }
  return m;
}

void explicit_force(benchmark::State& st, int dim, Integration integration, double strain) {
  Model m = prepare(dim, integration, strain);
  MechanicsSums sums;
  for (auto _ : st) {
    std::fill(m.f.begin(), m.f.end(), 0.0);
    sums = MechanicsSums{};
    compute_internal_forces(m, 1e-4, 0.0, sums);
    benchmark::DoNotOptimize(m.f.data());
  }
  st.SetItemsProcessed(st.iterations() * m.num_cells);
}

void implicit_mechanics(benchmark::State& st, int dim, Integration integration, double strain, bool tangent) {
  Model m = prepare(dim, integration, strain);
  const MechanicsDofs dofs = mechanics_dofs(m);
  SparseMatrix K = mechanics_matrix(m, dofs);
  std::vector<double> r(dofs.size());
  for (auto _ : st) {
    assemble_mechanics(m, dofs, m.u, 0.0, 1e-4, r, tangent ? &K : nullptr);
    benchmark::DoNotOptimize(r.data());
  }
  st.counters["nnz_per_dof"] = double(K.nonzeros()) / dofs.size();
  st.SetItemsProcessed(st.iterations() * m.num_cells);
}

void heat_jacobian(benchmark::State& st, int dim, Integration integration) {
  Model m = prepare(dim, integration, 0.0);
  ImplicitHeatWorkspace ws = make_implicit_heat_workspace(m, LinearSolverKind::eigen_lu);
  std::copy(m.H.begin(), m.H.end(), ws.enthalpy.begin());
  for (auto _ : st) {
    benchmark::DoNotOptimize(evaluate_heat_system(m, 0.1, 0.1, ws, true));
  }
  st.SetItemsProcessed(st.iterations() * m.num_cells);
}

}  // namespace

#define MECH(name, dim, integ)                                                                                      \
  BENCHMARK_CAPTURE(explicit_force, name##_elastic, dim, integ, 1e-5)->Unit(benchmark::kMicrosecond);               \
  BENCHMARK_CAPTURE(implicit_mechanics, residual_##name##_elastic, dim, integ, 1e-5, false)->Unit(benchmark::kMicrosecond); \
  BENCHMARK_CAPTURE(implicit_mechanics, tangent_##name##_elastic, dim, integ, 1e-5, true)->Unit(benchmark::kMicrosecond);   \
  BENCHMARK_CAPTURE(explicit_force, name##_plastic, dim, integ, 1e-3)->Unit(benchmark::kMicrosecond);               \
  BENCHMARK_CAPTURE(implicit_mechanics, residual_##name##_plastic, dim, integ, 1e-3, false)->Unit(benchmark::kMicrosecond); \
  BENCHMARK_CAPTURE(implicit_mechanics, tangent_##name##_plastic, dim, integ, 1e-3, true)->Unit(benchmark::kMicrosecond);   \
  BENCHMARK_CAPTURE(heat_jacobian, name, dim, integ)->Unit(benchmark::kMicrosecond);

MECH(quad4_reduced, 2, Integration::reduced)
MECH(quad4_full, 2, Integration::full)
MECH(hex8_reduced, 3, Integration::reduced)
MECH(hex8_full, 3, Integration::full)

int main(int argc, char** argv) {
  const MpiSession mpi(&argc, &argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
