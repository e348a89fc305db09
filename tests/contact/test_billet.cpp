// SPDX-License-Identifier: MIT
// The first 0.5 s of cases/billet.toml with the mold contact: the heat balance closes (all heat enters through the
// gap), the run stays quasi-static (KE/SE under the paper's 5 %), the mold carries the ferrostatic load, and the
// quarter section stays symmetric about its diagonal.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "contact/billet_probe.hpp"
#include "meniscus/solver/load_case.hpp"
#include "meniscus/solver/simulation.hpp"

namespace meniscus {
namespace {

TEST(Billet, ShortRunClosesTheHeatBalanceAndTheMoldCarriesTheFerrostaticLoad) {
  const double t_end = 0.5;
  // The case on a coarser mesh (about 3000 cells) so that the test takes seconds, without taper: a tapering mold
  // also squeezes the slice tangentially (a force of the liquid's 0.01 MPa strength times the slice thickness),
  // which is not part of the ferrostatic balance checked here.
  // The deck's end (17 s) is kept, so that the solver's KE/SE audit counts from 1 % of it (0.17 s) as in the real
  // run; with time.end = 0.5 it would count from 5 ms, where the all-liquid slice holds next to no strain energy
  // (0.68 at this step, 0.19 at 5e-5 s, 0.022 at 2.5e-5 s).
  const Case c = load_case(MENISCUS_SOURCE_DIR "/cases/billet.toml",
                           {"time.target_dt=1e-4", "mesh.parameters.h_t=1e-3", "mesh.parameters.h_mold=0.5e-3",
                            "mesh.parameters.h_liquid=1.2e-3", "contact[0].taper=0.0"});
  ASSERT_TRUE(c.deck.thermal_bcs.empty()) << "the heat check below assumes the gap is the only heat path";
  Simulation s(c.deck, c.mesh, Communicator::world());
  s.initialize();
  const Model& m = s.model();
  const MoldContact& mc = s.contacts().at(0);
  std::vector<int> cut;  // nodes on the y = 0 symmetry plane: their support reaction is the slice's membrane force
  for (int i = 0; i < m.num_nodes; ++i)
    if (std::abs(m.x[i * 3 + 1]) < 1e-12) cut.push_back(i);
  double fy_sum = 0.0, fx_sum = 0.0, load_sum = 0.0, residual_sum = 0.0, gap_heat = 0.0;
  std::vector<double> scratch(m.num_nodes, 0.0);
  double q_prev = mc.add_heat(m, 0.0, scratch);
  int samples = 0;
  while (s.time() < t_end - 1e-12) {
    s.step();
    // A second quadrature of the heat through the gap: eq. 28 at the end of each step, trapezoidal in time.
    const double q = mc.add_heat(m, s.time(), scratch);
    gap_heat += 0.5 * s.last_dt() * (q_prev + q);
    q_prev = q;
    if (s.time() > 0.5 * t_end) {
      double support = 0.0;
      for (int n : cut) support -= m.f[static_cast<std::size_t>(n) * 3 + 1];
      residual_sum += mc.sums().normal_force[1] + mc.sums().friction_force[1] +
                      test::pressure_resultant(m, s.time())[1] + support;
      // The mold carries p over each full half face a: the liquid behind the shell transmits the pressure that
      // acts on the slice's inner boundary and across the symmetry cut of the other arm.
      const double p = m.pressures.at(0).value(s.time());
      fx_sum += mc.sums().normal_force[0];
      fy_sum += mc.sums().normal_force[1];
      load_sum += p * 0.06;
      ++samples;
    }
  }
  const EnergyAudit& e = s.energy();
  // The solver's audit: Σ C ΔH equals the heat that crossed the boundary.
  EXPECT_NEAR(e.stored_enthalpy_change, e.boundary_heat, 1e-9 * std::abs(e.boundary_heat));
  EXPECT_LT(e.boundary_heat, 0.0);
  // ... and that heat is the gap's (the sub-steps' forward-Euler sum against a trapezoid over whole steps).
  EXPECT_NEAR(e.boundary_heat, gap_heat, 0.01 * std::abs(gap_heat));
  // Quasi-static (paper: KE under 5 % of the strain energy), by the solver's own criterion.
  EXPECT_LT(e.max_ke_se_ratio, 0.05);
  // Quasi-static balance in the mean: the mold's force equals the ferrostatic load on the slice plus the membrane
  // force the slice carries across its y = 0 symmetry cut (the inertia of the scaled masses is what remains).
  EXPECT_LT(std::abs(residual_sum / samples), 0.05 * load_sum / samples);
  // By the diagonal symmetry the two faces carry the same force.
  EXPECT_NEAR(fx_sum, fy_sum, 1e-6 * std::abs(fy_sum));
  // Mirror symmetry about x = y: every node's temperature equals its mirror's.
  std::map<std::pair<long, long>, int> at;
  auto key = [](double x, double y) { return std::pair<long, long>(std::lround(x * 1e8), std::lround(y * 1e8)); };
  for (int i = 0; i < m.num_nodes; ++i) at[key(m.x[i * 3], m.x[i * 3 + 1])] = i;
  double asym = 0.0;
  int mirrored = 0;
  for (int i = 0; i < m.num_nodes; ++i) {
    const auto it = at.find(key(m.x[i * 3 + 1], m.x[i * 3]));
    if (it == at.end()) continue;
    asym = std::max(asym, std::abs(m.T[i] - m.T[it->second]));
    ++mirrored;
  }
  EXPECT_GT(mirrored, m.num_nodes / 2);
  EXPECT_LT(asym, 0.5) << "temperature asymmetry about the diagonal, °C";
  std::printf("billet 0.5 s: steps %ld, KE/(SE+Wp) max %.4f, residual %.2f N/m, contact -Fy %.2f, -Fx %.2f, "
              "load %.2f N/m, heat %.1f J/m (gap quadrature %.1f), asym %.3g C, face shell %.3f mm\n",
              s.steps(), e.max_ke_se_ratio, residual_sum / samples, -fy_sum / samples, -fx_sum / samples,
              load_sum / samples, e.boundary_heat, gap_heat, asym,
              1e3 * test::isotherm_depth(m, test::symmetry_line(m, 0), m.thermal_materials[0].solidus));
}

}  // namespace
}  // namespace meniscus
