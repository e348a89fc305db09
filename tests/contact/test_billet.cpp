// SPDX-License-Identifier: MIT
// The first 0.5 s of cases/billet.toml with the mold contact: the heat balance closes (all heat enters through the
// gap), the run stays quasi-static (KE/SE under the paper's 5 %), the mold carries the ferrostatic load, and the
// quarter section stays symmetric about its diagonal. The octant the case uses (a skew mirror plane on the
// diagonal) gives what the quarter gives.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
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
  // The solver's KE/SE audit counts from the first fully solid cell (solver/energy_audit.hpp); on this mesh none
  // is solid within 0.5 s (the shell is still mushy), so the bound below holds trivially here and the real run's
  // audit is the one that matters (docs/theory.md, "Energy audit").
  const Case c = load_case(MENISCUS_SOURCE_DIR "/cases/billet.toml",
                           {"time.target_dt=1e-4", "mesh.parameters.h_t=1e-3", "mesh.parameters.h_mold=0.5e-3",
                            "mesh.parameters.h_liquid=1.2e-3", "contact[0].rectangle.taper=0.0", "mesh.parameters.octant=0",
                            "mechanical_bc[1].normal=[0,1]"});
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
  EXPECT_LT(e.ke_se.value, 0.05);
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
              s.steps(), e.ke_se.value, residual_sum / samples, -fy_sum / samples, -fx_sum / samples,
              load_sum / samples, e.boundary_heat, gap_heat, asym,
              1e3 * test::isotherm_depth(m, test::symmetry_line(m, 0), m.thermal_materials[0].solidus));
}

// The octant (a skew mirror plane on x = y) against the quarter (two octants, mirror images on a symmetric mesh):
// the quarter's solution is symmetric, so it satisfies the octant's constraint, and both must give the same fields
// where they overlap. Measured over 0.1 s at the case's 35 µs step: T to 2e-15, u to 2e-13, σ to 7e-11 of their
// largest values (the liquid's stress is its bulk modulus times a small difference of total and thermal strain,
// so it carries the round-off of u a thousandfold).
TEST(Billet, OctantWithADiagonalMirrorPlaneMatchesTheQuarter) {
  const std::vector<std::string> common;  // the case as it is (its step), stopped at 0.1 s
  std::vector<std::string> quarter = common;
  quarter.insert(quarter.end(), {"mesh.parameters.octant=0", "mechanical_bc[1].normal=[0,1]"});
  const Case oc = load_case(MENISCUS_SOURCE_DIR "/cases/billet.toml", common);
  const Case qc = load_case(MENISCUS_SOURCE_DIR "/cases/billet.toml", quarter);
  ASSERT_EQ(oc.deck.mechanical_bcs.at(1).kind, MechanicalBcKind::symmetry);
  Simulation o(oc.deck, oc.mesh, Communicator::world()), q(qc.deck, qc.mesh, Communicator::world());
  o.initialize();
  q.initialize();
  ASSERT_EQ(2 * o.model().num_cells, q.model().num_cells);
  while (o.time() < 0.1 - 1e-12) o.step(0.1);
  while (q.time() < 0.1 - 1e-12) q.step(0.1);
  const Model& a = o.model();
  const Model& b = q.model();
  auto key = [](const double* x) { return std::pair<long, long>(std::lround(x[0] * 1e8), std::lround(x[1] * 1e8)); };
  std::map<std::pair<long, long>, int> in_quarter;
  for (int i = 0; i < b.num_nodes; ++i) in_quarter[key(&b.x[i * 3])] = i;
  double dT = 0, dU = 0, Tmax = 0, Umax = 0, along_normal = 0;
  for (int i = 0; i < a.num_nodes; ++i) {
    const auto it = in_quarter.find(key(&a.x[i * 3]));
    ASSERT_NE(it, in_quarter.end()) << "octant node " << i << " not in the quarter";
    const int j = it->second;
    dT = std::max(dT, std::abs(a.T[i] - b.T[j]));
    Tmax = std::max(Tmax, std::abs(b.T[j]));
    for (int d = 0; d < 2; ++d) {
      dU = std::max(dU, std::abs(a.u[i * 3 + d] - b.u[j * 3 + d]));
      Umax = std::max(Umax, std::abs(b.u[j * 3 + d]));
    }
    if (std::abs(a.x[i * 3] - a.x[i * 3 + 1]) < 1e-12)  // on the mirror plane: no displacement along (1, −1)
      along_normal = std::max(along_normal, std::abs(a.u[i * 3] - a.u[i * 3 + 1]));
  }
  std::map<std::pair<long, long>, int> cell_in_quarter;
  auto centre = [](const Model& m, const Block& blk, int c) {
    std::array<double, 2> x{};
    for (int k = 0; k < 4; ++k)
      for (int d = 0; d < 2; ++d) x[d] += 0.25 * m.x[blk.cells_to_nodes[c * 4 + k] * 3 + d];
    return x;
  };
  const Block& qb = b.blocks.at(0);
  const Block& ob = a.blocks.at(0);
  for (int c = 0; c < qb.num_cells(); ++c) cell_in_quarter[key(centre(b, qb, c).data())] = c;
  double dS = 0, Smax = 0;
  for (int c = 0; c < ob.num_cells(); ++c) {
    const auto it = cell_in_quarter.find(key(centre(a, ob, c).data()));
    ASSERT_NE(it, cell_in_quarter.end());
    for (int k = 0; k < 4; ++k) {
      dS = std::max(dS, std::abs(ob.stress[c * 6 + k] - qb.stress[it->second * 6 + k]));
      Smax = std::max(Smax, std::abs(qb.stress[it->second * 6 + k]));
    }
  }
  EXPECT_LT(dT, 1e-12 * Tmax);
  EXPECT_LT(dU, 1e-11 * Umax);
  EXPECT_LT(dS, 1e-8 * Smax);
  EXPECT_LT(along_normal, 1e-15 * Umax) << "the diagonal nodes must move along the mirror plane";
  EXPECT_GT(Smax, 1e3) << "the comparison needs a stressed shell";
  std::printf("octant vs quarter at 0.1 s: dT %.2e of %.0f C, du %.2e of %.3g m, dsigma %.2e of %.3g Pa\n", dT, Tmax,
              dU, Umax, dS, Smax);
}

}  // namespace
}  // namespace meniscus
