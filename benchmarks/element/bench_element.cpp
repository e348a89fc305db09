// SPDX-License-Identifier: MIT
// ns per element-step of the element kernels on structured boxes of the Weiner–Boley elastic–perfectly-plastic
// material (box_case.hpp): 200×200 quad4 (generalized plane strain) and 40³ hex8, full and reduced integration.
//
//   thermal:    compute_heat_flow + advance_enthalpy, temperatures 1000 → 1500 °C across x (solid, mushy and
//               liquid nodes, so every branch of the enthalpy tables is taken); Δt small enough that the field
//               hardly moves between iterations.
//   mech_elastic / mech_plastic: compute_internal_forces at a fixed displacement u = ε(x + 0.3 y, −0.5 y + 0.2 x,
//               −0.5 z) over solid temperatures 1000 → 1450 °C, from a stress-free state at those temperatures,
//               with ε = 1e-5 (every point elastic) or 1e-3 (every point on the yield surface). The update is in
//               total form and old states are never committed, so every iteration does the same work.
// A 20×20 variant separates compute from memory traffic. items_per_second = cells per second; the "plastic" counter is the fraction of points that returned plastic.
#include <benchmark/benchmark.h>

#include <variant>

#include "../solver/box_case.hpp"
#include "meniscus/mechanics/internal_force.hpp"
#include "meniscus/thermal/heat_conduction.hpp"

using namespace meniscus;

namespace {

int box_size(int dim) { return dim == 2 ? 200 : 40; }

/// Nodal temperatures linear in x from t0 at x = 0 to t1 at the far face, enthalpies to match.
void set_temperatures(Model& m, double t0, double t1) {
  double xmax = 0.0;
  for (int i = 0; i < m.num_nodes; ++i) xmax = std::max(xmax, m.x[3 * i]);
  for (int i = 0; i < m.num_nodes; ++i) {
    m.T[i] = t0 + (t1 - t0) * m.x[3 * i] / xmax;
    m.H[i] = m.thermal_materials[m.node_material[i]].enthalpy(m.T[i]);
  }
}

double plastic_fraction(const Model& m) {
  long plastic = 0, total = 0;
  for (const Block& b : m.blocks)
    if (const auto* mp = std::get_if<MaterialPoints<ElasticPlastic>>(&b.material))
      for (const auto& s : mp->new_state) {
        plastic += s.law == ActiveLaw::plastic;
        ++total;
      }
  return total ? static_cast<double>(plastic) / static_cast<double>(total) : 0.0;
}

void thermal(benchmark::State& st, int dim, Integration integration) {
  const bench::BoxCase c = bench::make_box_case(dim, integration, box_size(dim));
  Simulation sim(c.deck, c.mesh, Communicator::world());
  sim.initialize();
  Model& m = sim.model();
  set_temperatures(m, 1000.0, 1500.0);
  double boundary = 0.0;
  for (auto _ : st) {
    compute_heat_flow(m, 0.0);
    boundary += advance_enthalpy(m, 1e-7, 0.0);
    benchmark::DoNotOptimize(m.T.data());
  }
  benchmark::DoNotOptimize(boundary);
  st.SetItemsProcessed(st.iterations() * m.num_cells);
}

void mechanics(benchmark::State& st, int dim, Integration integration, double strain, int n = 0) {
  const bench::BoxCase c = bench::make_box_case(dim, integration, n > 0 ? n : box_size(dim));
  Simulation sim(c.deck, c.mesh, Communicator::world());
  sim.initialize();
  Model& m = sim.model();
  set_temperatures(m, 1000.0, 1450.0);
  make_all_stress_free(m);
  for (int i = 0; i < m.num_nodes; ++i) {
    const double* x = &m.x[3 * i];
    m.u[3 * i + 0] = strain * (x[0] + 0.3 * x[1]);
    m.u[3 * i + 1] = strain * (-0.5 * x[1] + 0.2 * x[0]);
    m.u[3 * i + 2] = dim == 3 ? -0.5 * strain * x[2] : 0.0;
    m.v[3 * i] = 1e-6 * x[0];
  }
  MechanicsSums sums;
  for (auto _ : st) {
    std::fill(m.f.begin(), m.f.end(), 0.0);
    sums = MechanicsSums{};
    compute_internal_forces(m, 1e-4, 0.06, sums);
    benchmark::DoNotOptimize(m.f.data());
  }
  st.counters["plastic"] = plastic_fraction(m);
  st.SetItemsProcessed(st.iterations() * m.num_cells);
}

}  // namespace

BENCHMARK_CAPTURE(thermal, quad4_reduced, 2, Integration::reduced)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(thermal, quad4_full, 2, Integration::full)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(thermal, hex8_reduced, 3, Integration::reduced)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(thermal, hex8_full, 3, Integration::full)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(mechanics, elastic_quad4_reduced, 2, Integration::reduced, 1e-5)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(mechanics, elastic_quad4_full, 2, Integration::full, 1e-5)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(mechanics, elastic_hex8_reduced, 3, Integration::reduced, 1e-5)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(mechanics, elastic_hex8_full, 3, Integration::full, 1e-5)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(mechanics, plastic_quad4_reduced, 2, Integration::reduced, 1e-3)->Unit(benchmark::kMicrosecond);
// 20×20 = 400 cells: everything in L1/L2, the kernel's compute cost without the memory traffic of the big box
BENCHMARK_CAPTURE(mechanics, plastic_quad4_reduced_20x20, 2, Integration::reduced, 1e-3, 20);
BENCHMARK_CAPTURE(mechanics, plastic_quad4_full, 2, Integration::full, 1e-3)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(mechanics, plastic_hex8_reduced, 3, Integration::reduced, 1e-3)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(mechanics, plastic_hex8_full, 3, Integration::full, 1e-3)->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv) {
  const MpiSession mpi(&argc, &argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
