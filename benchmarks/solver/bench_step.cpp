// SPDX-License-Identifier: MIT
// ns per element-step of the whole coupled explicit step (Simulation::step: thermal + mechanical + nodal updates,
// energy audit, stable steps, mass scaling every 100 steps) and of the per-step pieces outside the kernels.
//
//   step_box:  box_case.hpp at 1400 °C chilled to 1000 °C on x = 0 (every cell solid: no liquid cell is skipped;
//              plastic near the chill, elastic inside), 200×200 quad4 / 40³ hex8, full / reduced; `steel_*` the
//              same boxes of the billet's steel (every point on the Kozlowski III law).
//   step_weiner_boley: cases/weiner_boley_2d.toml (300 cells, one row) after 2 s of solidification, the run the
//              CLI's summary.json ns_per_element_step reports on.
//   thermal_stable_step, stored_enthalpy, compute_scaled_masses: the per-step (or per-100-step) extras on the 200×200 box.
// Every benchmark reports ns_per_element_step (CPU time / (cells × steps)) and the steps it timed; a before/after
// pair is run interleaved with benchmarks/compare.sh.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "box_case.hpp"
#include "meniscus/mechanics/mass_scaling.hpp"
#include "meniscus/solver/load_case.hpp"
#include "meniscus/thermal/heat_conduction.hpp"

using namespace meniscus;

namespace {

/// items_per_second = cells per second; ns_per_element_step its inverse in ns; steps = the timed iterations.
void report(benchmark::State& st, int cells) {
  st.SetItemsProcessed(st.iterations() * cells);
  st.counters["ns_per_element_step"] =
      benchmark::Counter(1e-9 * cells, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  st.counters["steps"] = static_cast<double>(st.iterations());
}

void step_box(benchmark::State& st, int dim, Integration integration, bench::BoxMaterial material) {
  const bench::BoxCase c = bench::make_box_case(dim, integration, dim == 2 ? 200 : 40, 1400.0, material);
  Simulation sim(c.deck, c.mesh, Communicator::world());
  sim.initialize();
  for (int k = 0; k < 10; ++k) sim.step();  // past the start-up transient of the chill
  for (auto _ : st) sim.step();
  st.counters["dt_us"] = sim.last_dt() * 1e6;
  report(st, sim.model().num_cells);
}

void step_weiner_boley(benchmark::State& st) {
  const Case c = load_case(std::filesystem::path(MENISCUS_SOURCE_DIR) / "cases" / "weiner_boley_2d.toml");
  Simulation sim(c.deck, c.mesh, Communicator::world());
  sim.initialize();
  while (sim.time() < 2.0) sim.step(2.0);
  for (auto _ : st) sim.step();
  int liquid = 0;
  for (const Block& b : sim.model().blocks)
    for (auto l : b.liquid) liquid += l;
  st.counters["liquid_cells"] = liquid;
  report(st, sim.model().num_cells);
}

template <class Fn>
void piece(benchmark::State& st, Fn&& fn) {
  const bench::BoxCase c = bench::make_box_case(2, Integration::reduced, 200);
  Simulation sim(c.deck, c.mesh, Communicator::world());
  sim.initialize();
  for (int k = 0; k < 10; ++k) sim.step();
  for (auto _ : st) fn(sim.model());
  report(st, sim.model().num_cells);
}

}  // namespace

using bench::BoxMaterial;
BENCHMARK_CAPTURE(step_box, quad4_reduced, 2, Integration::reduced, BoxMaterial::table1)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(step_box, quad4_full, 2, Integration::full, BoxMaterial::table1)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(step_box, hex8_reduced, 3, Integration::reduced, BoxMaterial::table1)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(step_box, hex8_full, 3, Integration::full, BoxMaterial::table1)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(step_box, steel_quad4_reduced, 2, Integration::reduced, BoxMaterial::steel)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(step_box, steel_hex8_reduced, 3, Integration::reduced, BoxMaterial::steel)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(step_weiner_boley)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(piece, thermal_stable_step_quad4, [](Model& m) {
  benchmark::DoNotOptimize(thermal_stable_step(m));
})->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(piece, stored_enthalpy_quad4, [](Model& m) {
  benchmark::DoNotOptimize(stored_enthalpy(m));
})->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(piece, compute_scaled_masses_quad4, [](Model& m) {
  std::fill(m.mass.begin(), m.mass.end(), 0.0);
  compute_scaled_masses(m, NodalSink::direct(m.mass.data(), 1), 1e-4, 0.9, 0.06);
  benchmark::DoNotOptimize(m.mass.data());
})->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv) {
  const MpiSession mpi(&argc, &argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
