// SPDX-License-Identifier: MIT
// ns per material-point update for each law at typical mold conditions.
//
// A block of 4096 points in quasi-steady creep (prepared by driving each along a uniaxial history at its own
// temperature) is updated once more per benchmark iteration, cycling through the points, so table lookups and the
// local Newton see realistic, varied inputs; the last steps of the preparation are steps of dt, so the history is
// that of a point the solver has been stepping. The mold step: dt = 1e-4 s (explicit with mass scaling) and
// 1e-2 s (a large step), strain rate 1e-4 /s.
#include <benchmark/benchmark.h>

#include <vector>

#include "meniscus/material/elastic_plastic.hpp"
#include "meniscus/material/point_driver.hpp"
#include "meniscus/material/steel.hpp"
#include "meniscus/material/steel_properties.hpp"

using namespace meniscus;

namespace {

constexpr int block = 4096;

template <class M>
struct Block {
  typename M::Params params;
  std::vector<typename M::State> old;
  std::vector<PointInput> input;
};

/// Drives each point at temperature t_lo..t_hi to a strain in 0.2–1 %, takes two steps of dt at 1e-4 /s, then
/// prepares one more.
template <class M>
Block<M> make_block(const MaterialConfig& m, double t_lo, double t_hi, double dt) {
  Block<M> b{M::make_params(m), {}, {}};
  for (int i = 0; i < block; ++i) {
    const double t = t_lo + (t_hi - t_lo) * ((i * 37) % block) / double(block);
    const double strain = 0.002 + 0.008 * ((i * 101) % block) / double(block);
    typename M::State s{};
    M::make_stress_free(b.params, voigt_zero, t, s);
    // a few large steps along a uniaxial-strain path put the point into quasi-steady creep
    Voigt6 e = voigt_zero;
    for (int k = 1; k <= 20; ++k) {
      e = {strain * k / 20.0, -0.5 * strain * k / 20.0, -0.5 * strain * k / 20.0, 0, 0, 0};
      typename M::State next{};
      M::update(b.params, s, {e, t, strain / 20.0 / 1e-4}, next);
      s = next;
    }
    // then two steps of dt at 1e-4 /s while cooling at 50 K/s, as the solver's steps come: the history then
    // looks like that of a point that has been stepping at dt (Steel's back-stress reference included)
    const double de = 1e-4 * dt;
    const double cooling = 50.0 * dt;
    for (int k = 1; k <= 2; ++k) {
      e = {e[0] + de, e[1] - 0.5 * de, e[2] - 0.5 * de, 0, 0, 0};
      typename M::State next{};
      M::update(b.params, s, {e, t + (3 - k) * cooling, dt}, next);
      s = next;
    }
    b.old.push_back(s);
    b.input.push_back({{e[0] + de, e[1] - 0.5 * de, e[2] - 0.5 * de, 0, 0, 0}, t, dt});
  }
  return b;
}

template <class M>
void run(benchmark::State& bs, const Block<M>& b) {
  typename M::State next{};
  int i = 0;
  long iterations = 0;
  for (auto _ : bs) {
    const PointResponse r = M::update(b.params, b.old[i], b.input[i], next);
    iterations += r.iterations;
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(next);
    i = (i + 1) & (block - 1);
  }
  bs.counters["newton_its"] = benchmark::Counter(double(iterations), benchmark::Counter::kAvgIterations);
}

MaterialConfig paper() {
  MaterialConfig m;
  apply_steel_grade("paper_0.27C", m);
  return m;
}

MaterialConfig low_carbon() {
  MaterialConfig m = paper();
  m.steel.carbon = 0.05;
  m.thermal.liquidus = 1528.0;
  m.thermal.solidus = 1500.0;
  return m;
}

void BM_Kozlowski(benchmark::State& s) {
  static const Block<Steel> b = make_block<Steel>(paper(), 1000.0, 1400.0, s.range(0) * 1e-6);
  run(s, b);
}
void BM_Kozlowski_large_step(benchmark::State& s) {
  static const Block<Steel> b = make_block<Steel>(paper(), 1000.0, 1400.0, 1e-2);
  run(s, b);
}
void BM_DeltaFerrite(benchmark::State& s) {
  static const Block<Steel> b = make_block<Steel>(low_carbon(), 1440.0, 1495.0, 1e-4);
  run(s, b);
}
void BM_Liquid(benchmark::State& s) {
  static const Block<Steel> b = make_block<Steel>(paper(), 1412.0, 1550.0, 1e-4);
  run(s, b);
}
void BM_ElasticPlastic(benchmark::State& s) {
  MaterialConfig m;
  m.model = MaterialModel::elastic_plastic;
  m.elastic.youngs_modulus = Table1D(40e9);
  m.elastic.thermal_strain = Table1D({0.0, 1500.0}, {-3e-2, 0.0});
  m.yield_stress = Table1D({1000.0, 1494.4}, {20e6, 0.03e6});
  static const Block<ElasticPlastic> b = make_block<ElasticPlastic>(m, 1000.0, 1490.0, 1e-4);
  run(s, b);
}

}  // namespace

BENCHMARK(BM_Kozlowski)->Arg(100);  // dt in µs
BENCHMARK(BM_Kozlowski_large_step);
BENCHMARK(BM_DeltaFerrite);
BENCHMARK(BM_Liquid);
BENCHMARK(BM_ElasticPlastic);
BENCHMARK_MAIN();
