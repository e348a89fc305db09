// SPDX-License-Identifier: MIT
// The steel laws inside the solver: cases/solidifying_slab_steel.toml (0.27 %C steel poured at 1540 °C into a
// convection-cooled Weiner–Boley slice), on a coarser mesh so that the test takes seconds. Asserted physics:
//  - the switching rule acts cell by cell: liquid J2 at and above T_sol, Kozlowski III below it (0.27 %C has no
//    δ-ferrite share > 10 % below the solidus, so the δ law never acts);
//  - the shell surface is in compression and the sub-surface in tension (Weiner & Boley 1963; the paper's
//    billet and slice results): the surface, cooling fastest, is pulled by the hotter interior and yields;
//  - no local-Newton failure (a failure throws NumericalError from step()), KE/(SE + W_p) < 5 % once a shell
//    exists, and the enthalpy balance closes: Σ C ΔH equals the heat that crossed the boundary;
//  - with a fixed surface temperature the problem has the Boltzmann similarity x/√t (uniform start, semi-
//    infinite liquid: true for any T-dependent k and H), so the solidus front grows as √t: s(4t)/s(t) = 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <variant>
#include <vector>

#include "meniscus/solver/load_case.hpp"
#include "meniscus/solver/output_fields.hpp"
#include "meniscus/solver/simulation.hpp"

using namespace meniscus;

namespace {

const char* const deck_file = MENISCUS_SOURCE_DIR "/cases/solidifying_slab_steel.toml";
constexpr double solidus = 1411.79;  // °C, paper_0.27C

Case coarse_case(double end_time) {
  return load_case(deck_file, {"mesh.parameters.h=2e-4", "mesh.parameters.L=0.02",
                               "time.end=" + std::to_string(end_time), "output.times=[]"});
}

/// Nodes on y = 0, sorted by x: the profile across the slice.
std::vector<int> bottom_row(const Model& m) {
  std::vector<int> row;
  for (int i = 0; i < m.num_nodes; ++i)
    if (m.x[i * 3 + 1] == 0.0) row.push_back(i);
  std::sort(row.begin(), row.end(), [&](int a, int b) { return m.x[a * 3] < m.x[b * 3]; });
  return row;
}

/// Position of the solidus along the bottom row (linear between nodes), m; 0 when the surface is above it.
double solidus_position(const Model& m) {
  const std::vector<int> row = bottom_row(m);
  for (std::size_t k = 0; k + 1 < row.size(); ++k) {
    const double t0 = m.T[row[k]], t1 = m.T[row[k + 1]];
    if (t0 < solidus && t1 >= solidus) {
      const double x0 = m.x[row[k] * 3], x1 = m.x[row[k + 1] * 3];
      return x0 + (solidus - t0) / (t1 - t0) * (x1 - x0);
    }
  }
  return 0.0;
}

void run_to(Simulation& sim, double t) {
  while (sim.time() < t * (1 - 1e-14)) sim.step(t);
}

}  // namespace

TEST(SteelSlab, LawsStressesAndBalancesInTheSolidifyingSlab) {
  const double end = 8.0;
  const Case c = coarse_case(end);
  Simulation sim(c.deck, c.mesh, Communicator::world());
  sim.initialize();
  // KE/(SE + W_p), sampled every step once the shell is three cells thick (the first solid cell starts from
  // zero strain energy, so the ratio of two vanishing energies is meaningless before).
  double worst_ratio = 0.0, ratio_from = -1.0;
  int worst_iterations = 0;
  while (sim.time() < end * (1 - 1e-14)) {
    sim.step(end);
    worst_iterations = std::max(worst_iterations, sim.last_mechanics().max_iterations);
    if (ratio_from < 0.0 && solidus_position(sim.model()) > 6e-4) ratio_from = sim.time();
    if (ratio_from >= 0.0) {
      const EnergyAudit& e = sim.energy();
      worst_ratio = std::max(worst_ratio, e.kinetic / (e.strain + e.plastic_work));
    }
  }
  const Model& m = sim.model();
  const double front = solidus_position(m);
  std::printf("t = %.1f s: shell %.3f mm (KE/SE counted from %.2f s), max KE/(SE+Wp) %.3g, max local its %d\n",
              sim.time(), front * 1e3, ratio_from, worst_ratio, worst_iterations);
  ASSERT_GT(front, 1.5e-3) << "the shell must be several cells thick for the checks below";
  EXPECT_LT(worst_ratio, 0.05);
  EXPECT_LE(worst_iterations, 6);

  // (1) the active law of every cell against its temperature (one reduced point at the cell-mean temperature)
  const Block& blk = m.blocks.at(0);
  const auto& mp = std::get<MaterialPoints<Steel>>(blk.material);
  const std::vector<double> tc = cell_temperature(sim.model());
  const std::vector<double> stress = cell_stress(sim.model());
  int liquid = 0, kozlowski = 0;
  for (int e = 0; e < blk.num_cells(); ++e) {
    const double t = tc[blk.first_cell + e];
    const ActiveLaw law = mp.old_state[static_cast<std::size_t>(e)].law;
    if (t >= solidus) {
      EXPECT_EQ(law, ActiveLaw::liquid) << "cell " << e << " at " << t << " °C";
      ++liquid;
    } else {
      EXPECT_LE(mp.params.ferrite_fraction(t), mp.params.ferrite_switch);  // 0.27 %C: austenite below T_sol
      EXPECT_EQ(law, ActiveLaw::kozlowski) << "cell " << e << " at " << t << " °C";
      ++kozlowski;
    }
  }
  EXPECT_GT(kozlowski, 5);
  EXPECT_GT(liquid, 5);

  // (2) surface compression, sub-surface tension: σ_yy (in the slice plane, along the surface) of the cells
  // across the shell, ordered from the chill (cell centroids sorted by x)
  std::vector<std::pair<double, double>> shell;  // (x, σ_yy) of solid cells
  for (int e = 0; e < blk.num_cells(); ++e) {
    if (tc[blk.first_cell + e] >= solidus) continue;
    double xc = 0.0;
    for (int a = 0; a < 4; ++a) xc += 0.25 * m.x[blk.cells_to_nodes[static_cast<std::size_t>(e) * 4 + a] * 3];
    shell.push_back({xc, stress[static_cast<std::size_t>(blk.first_cell + e) * 6 + 1]});
  }
  std::sort(shell.begin(), shell.end());
  const auto peak = std::max_element(shell.begin(), shell.end(),
                                     [](const auto& a, const auto& b) { return a.second < b.second; });
  std::printf("surface σ_yy %.3f MPa, peak tension %.3f MPa at %.2f mm (front %.2f mm)\n", shell.front().second / 1e6,
              peak->second / 1e6, peak->first * 1e3, front * 1e3);
  EXPECT_LT(shell.front().second, -0.1e6);  // compression at the surface, Pa
  EXPECT_GT(peak->second, 0.1e6);           // tension inside the shell
  EXPECT_GT(peak->first, shell.front().first);
  EXPECT_LT(peak->first, front);
  // the out-of-plane stress follows the in-plane one (generalized plane strain, isotropic slice)
  EXPECT_LT(stress[static_cast<std::size_t>(blk.first_cell) * 6 + 2], 0.0);

  // (3) enthalpy balance: stored change equals boundary heat, to round-off of the sums
  const EnergyAudit& en = sim.energy();
  std::printf("boundary heat %.9g J, stored enthalpy change %.9g J\n", en.boundary_heat, en.stored_enthalpy_change);
  EXPECT_LT(en.boundary_heat, 0.0);
  EXPECT_NEAR(en.stored_enthalpy_change, en.boundary_heat, 1e-9 * std::abs(en.boundary_heat));
}

TEST(SteelSlab, ShellGrowsAsTheSquareRootOfTimeUnderAFixedSurfaceTemperature) {
  // Same steel and slice; the chill held at 1100 °C. The similarity solution gives s(t) = λ √t exactly (any
  // T-dependent properties), so s(4 t1)/s(t1) = 2; the discrete front is linear between nodes.
  Case c = coarse_case(4.0);
  ThermalBc& bc = c.deck.thermal_bcs.at(0);
  bc.kind = ThermalBcKind::temperature;
  bc.value = Table1D(1100.0);
  bc.h = Table1D();
  Simulation sim(c.deck, c.mesh, Communicator::world());
  sim.initialize();
  run_to(sim, 1.0);
  const double s1 = solidus_position(sim.model());
  run_to(sim, 4.0);
  const double s4 = solidus_position(sim.model());
  std::printf("fixed 1100 °C surface: s(1 s) = %.4f mm, s(4 s) = %.4f mm, ratio %.4f (similarity: 2)\n", s1 * 1e3,
              s4 * 1e3, s4 / s1);
  ASSERT_GT(s1, 4 * 2e-4);  // the front is at least four cells in
  EXPECT_NEAR(s4 / s1, 2.0, 0.04);
  EXPECT_NEAR(sim.energy().stored_enthalpy_change, sim.energy().boundary_heat,
              1e-9 * std::abs(sim.energy().boundary_heat));
}
