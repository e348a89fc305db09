// SPDX-License-Identifier: MIT
// The first 0.2 s of cases/funnel_2d.toml on a coarse mesh: the heat balance closes (all heat enters through the
// gap), the run stays quasi-static (the audit's kinetic energy of the unsteady motion under 5 % of the strain
// energy), the slice follows the funnel (the centreline moves with eq. 31) and the mold, the ferrostatic load and
// the y = 0 support balance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "contact/billet_probe.hpp"
#include "meniscus/solver/load_case.hpp"
#include "meniscus/solver/simulation.hpp"

namespace meniscus {
namespace {

TEST(Funnel, ShortRunClosesTheHeatBalanceStaysQuasiStaticAndFollowsTheMold) {
  const double t_end = 0.2;
  // 5 600 cells (2 mm along the perimeter, 0.5 → 2 mm through the slice). The deck's end (5 s) is kept, so that the
  // audit counts from 1 % of it (0.05 s) as in the real run.
  const Case c = load_case(MENISCUS_SOURCE_DIR "/cases/funnel_2d.toml",
                           {"mesh.parameters.h_mold=0.5e-3", "mesh.parameters.h_liquid=2e-3", "mesh.parameters.h_t=2e-3"});
  ASSERT_TRUE(c.deck.thermal_bcs.empty()) << "the heat check below assumes the gap is the only heat path";
  ASSERT_TRUE(std::holds_alternative<FunnelMold>(c.deck.contacts.at(0).profile));
  const FunnelMold& f = std::get<FunnelMold>(c.deck.contacts[0].profile);
  const double vc = c.deck.contacts[0].casting_speed;
  Simulation s(c.deck, c.mesh, Communicator::world());
  s.initialize();
  const Model& m = s.model();
  const MoldContact& mc = s.contacts().at(0);
  std::vector<int> support;  // nodes on the y = 0 mirror plane: their reaction closes the y balance
  int centre = -1;           // the wide-face surface node on x = 0
  for (int i = 0; i < m.num_nodes; ++i) {
    if (std::abs(m.x[i * 3 + 1]) < 1e-12) support.push_back(i);
    if (std::abs(m.x[i * 3]) < 1e-12 && (centre < 0 || m.x[i * 3 + 1] > m.x[centre * 3 + 1])) centre = i;
  }
  std::vector<double> scratch(m.num_nodes, 0.0);
  double q_prev = mc.add_heat(m, 0.0, scratch), gap_heat = 0.0, residual = 0.0, load = 0.0, vy = 0.0;
  int samples = 0;
  while (s.time() < t_end - 1e-12) {
    s.step();
    const double q = mc.add_heat(m, s.time(), scratch);
    gap_heat += 0.5 * s.last_dt() * (q_prev + q);
    q_prev = q;
    if (s.time() > 0.5 * t_end) {
      double reaction = 0.0;
      for (int n : support) reaction -= m.f[static_cast<std::size_t>(n) * 3 + 1];
      const double py = test::pressure_resultant(m, s.time())[1];
      residual += mc.sums().normal_force[1] + mc.sums().friction_force[1] + py + reaction;
      load += std::abs(py);
      vy += m.v[static_cast<std::size_t>(centre) * 3 + 1];
      ++samples;
    }
  }
  const EnergyAudit& e = s.energy();
  EXPECT_NEAR(e.stored_enthalpy_change, e.boundary_heat, 1e-9 * std::abs(e.boundary_heat));
  EXPECT_LT(e.boundary_heat, 0.0);
  EXPECT_NEAR(e.boundary_heat, gap_heat, 0.01 * std::abs(gap_heat));
  EXPECT_LT(e.ke_se.value, 0.05);
  // eq. 31: the centreline moves with V_c (d_CLT − d_NF)/L_f towards the strand.
  const double v31 = -vc * f.crown / f.funnel_length;
  EXPECT_NEAR(vy / samples, v31, 0.01 * std::abs(v31));
  // Quasi-static in the mean: the mold, the ferrostatic load and the reaction on y = 0 balance; what remains is the
  // inertia of the scaled masses (27 % of the load at a 100 µs step on this mesh, 0.8 % at the case's 50 µs).
  EXPECT_LT(std::abs(residual), 0.05 * load);
  std::printf("funnel 0.2 s: %d cells, steps %ld, audit KE/(SE+Wp) peak %.4f, heat %.1f J/m (gap quadrature %.1f), "
              "centre v_y %.4f mm/s (eq. 31: %.4f), y residual %.3g of the ferrostatic load\n",
              m.num_cells, s.steps(), e.ke_se.value, e.boundary_heat, gap_heat, 1e3 * vy / samples, 1e3 * v31,
              residual / load);
}

}  // namespace
}  // namespace meniscus
