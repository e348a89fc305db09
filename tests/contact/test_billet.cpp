// SPDX-License-Identifier: MIT
// The first 0.5 s of cases/billet.toml with the mold contact: the heat balance closes (all heat enters through the
// gap), the run stays quasi-static (KE/SE under the paper's 5 %), the mold carries the ferrostatic load, and the
// quarter section stays symmetric about its diagonal.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "contact/billet_probe.hpp"
#include "contact/contact_stepper.hpp"
#include "meniscus/solver/load_case.hpp"
#include "meniscus/thermal/heat_conduction.hpp"

namespace meniscus {
namespace {

TEST(Billet, ShortRunClosesTheHeatBalanceAndTheMoldCarriesTheFerrostaticLoad) {
  const double t_end = 0.5;
  // The case on a coarser mesh (about 3000 cells) so that the test takes seconds, without taper: a tapering mold
  // also squeezes the slice tangentially (a force of the liquid's 0.01 MPa strength times the slice thickness),
  // which is not part of the ferrostatic balance checked here.
  const Case c = load_case(MENISCUS_SOURCE_DIR "/cases/billet.toml",
                           {"time.end=0.5", "output.times=[0.5]", "time.target_dt=1e-4", "mesh.parameters.h_t=1e-3",
                            "mesh.parameters.h_mold=0.5e-3", "mesh.parameters.h_liquid=1.2e-3", "contact[0].taper=0.0"});
  test::ContactStepper s(c.deck, c.mesh);
  const Model& m = s.m;
  const MoldContact& mc = s.contacts.at(0);
  std::vector<int> cut;  // nodes on the y = 0 symmetry plane: their support reaction is the slice's membrane force
  for (int i = 0; i < m.num_nodes; ++i)
    if (std::abs(m.x[i * 3 + 1]) < 1e-12) cut.push_back(i);
  double max_ratio = 0.0, early_ratio = 0.0, fy_sum = 0.0, fx_sum = 0.0, load_sum = 0.0, residual_sum = 0.0;
  int samples = 0;
  while (s.t < t_end - 1e-12) {
    s.step();
    // While the slice is all liquid (the first ~0.25 s) its strain energy is nearly nil and the ratio means little.
    (s.t > 0.5 * t_end ? max_ratio : early_ratio) = std::max(s.t > 0.5 * t_end ? max_ratio : early_ratio,
                                                             s.energy_ratio());
    if (s.t > 0.5 * t_end) {
      double support = 0.0;
      for (int n : cut) support -= m.f[static_cast<std::size_t>(n) * 3 + 1];
      residual_sum += mc.sums().normal_force[1] + mc.sums().friction_force[1] + test::pressure_resultant(m, s.t)[1] +
                      support;
      // The mold carries p over each full half face a: the liquid behind the shell transmits the pressure that
      // acts on the slice's inner boundary and across the symmetry cut of the other arm.
      const double p = m.pressures.at(0).value(s.t);
      fx_sum += mc.sums().normal_force[0];
      fy_sum += mc.sums().normal_force[1];
      load_sum += p * 0.06;
      ++samples;
    }
  }
  // Heat: the mold gap is the only boundary with heat flow, so Σ C ΔH equals the integrated gap heat.
  const double stored = stored_enthalpy(m) - s.enthalpy0;
  EXPECT_NEAR(stored, s.contact_heat, 1e-9 * std::abs(s.contact_heat));
  EXPECT_LT(s.contact_heat, 0.0);
  EXPECT_LT(max_ratio, 0.05);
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
  std::printf("billet 0.5 s: steps %ld, KE/(SE+Wp) max %.4f (first half %.3f), residual %.2f N/m, contact -Fy %.2f, -Fx %.2f, load %.2f N/m, heat %.1f J/m, "
              "asym %.3g C, face shell %.3f mm\n",
              s.steps, max_ratio, early_ratio, residual_sum / samples, -fy_sum / samples, -fx_sum / samples, load_sum / samples, s.contact_heat, asym,
              1e3 * test::isotherm_depth(m, test::symmetry_line(m, 0), m.thermal_materials[0].solidus));
}

}  // namespace
}  // namespace meniscus
