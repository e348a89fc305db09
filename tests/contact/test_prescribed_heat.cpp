// SPDX-License-Identifier: MIT
// A contact whose heat is prescribed instead of the gap law (contact.heat_transfer = flux | coefficient), on a
// 30 mm strip that behaves as a semi-infinite solid over 1 s (√(κt) = 2.5 mm): constant properties, no phase
// change. Against the closed forms of Carslaw & Jaeger (§2.5, §2.7) for the surface temperature,
//   constant flux q out of the surface:   T_s(t) = T_0 − (2q/k) √(κt/π)
//   coefficient h to a sink at T_m:       T_s(t) = T_m + (T_0 − T_m) exp(β²) erfc(β),  β = h√(κt)/k
// and the heat balance: the boundary heat of a prescribed flux is exactly −q A t. The implicit method (backward
// Euler, steps up to 2 ms) meets the same criteria: its contact heat follows the same mode (measured: 0.033 °C
// off for the flux, 0.090 °C for the coefficient; 0.126 and 0.41 °C with steps up to 10 ms, first order).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "meniscus/mesh/structured_mesh.hpp"
#include "meniscus/solver/simulation.hpp"
#include "support/test_decks.hpp"

namespace meniscus {
namespace {

constexpr double L = 0.03, H = 1e-4, T0 = 1000.0, k = 30.0, rho = 7800.0, cp = 600.0;
const double kappa = k / (rho * cp);

struct Result {
  double surface_temperature;  ///< °C at x = 0 (mean of the face's nodes)
  double boundary_heat;        ///< J per metre of depth
  std::vector<double> flux, conductance, node_temperature;  ///< the contact's output fields, per contact node
};

Result run(const ContactConfig& contact, double end, TimeMethod method) {
  const Mesh mesh = make_box_mesh(BoxSpec{{300, 1, 1}, {L, H, 1}, {0, 0, 0}, 2});
  test::SimpleMaterial s;
  s.conductivity = k, s.density = rho, s.specific_heat = cp;
  Deck d = test::make_deck(test::make_material(s));
  d.initial.temperature = T0;
  d.time.end_time = end;
  d.time.method = method;
  if (method == TimeMethod::explicit_dynamic) {
    d.time.target_dt = Table1D(1e-4);
  } else {
    d.time.bulk_viscosity = 0.0;
    d.time.implicit.initial_dt = 1e-4;
    d.time.implicit.max_dt = 2e-3;
  }
  d.contacts.push_back(contact);
  Simulation sim(d, mesh, Communicator::world());
  const RunSummary sum = sim.run(RunOptions{.output_dir = {}, .restart_dir = {}, .progress = false});
  double t = 0.0;
  int n = 0;
  const Model& m = sim.model();
  for (int i = 0; i < m.num_nodes; ++i)
    if (m.x[i * 3] == 0.0) t += m.T[i], ++n;
  Result r{t / n, sum.energy.boundary_heat, {}, {}, {}};
  sim.contacts().front().surface_heat(m, sim.time(), r.flux, r.conductance);
  for (int node : sim.contacts().front().nodes()) r.node_temperature.push_back(m.T[node]);
  return r;
}

ContactConfig mold_at_a_distance() {
  ContactConfig c;
  c.group = "xmin";
  c.mold = {{-1e-3, -0.01, 0.0}, {-1e-3, 0.01, 0.0}};  // 1 mm away: the mechanics never touch
  return c;
}

constexpr TimeMethod kMethods[] = {TimeMethod::explicit_dynamic, TimeMethod::implicit_static};

TEST(PrescribedHeat, ConstantFluxFollowsTheSemiInfiniteSolution) {
  const double q = 1e6, t = 1.0;
  for (TimeMethod method : kMethods) {
    SCOPED_TRACE(method == TimeMethod::implicit_static ? "implicit" : "explicit");
    ContactConfig c = mold_at_a_distance();
    c.heat = ContactHeat::flux;
    c.heat_flux = Table1D(q);
    const Result r = run(c, t, method);
    const double exact = T0 - 2.0 * q / k * std::sqrt(kappa * t / std::numbers::pi);  // 904.77 °C
    // Measured: 0.008 °C off a 95 °C drop with 0.1 mm cells (the lumped surface node); 1e-3 of the drop allowed.
    EXPECT_NEAR(r.surface_temperature, exact, 1e-3 * (T0 - exact)) << "exact " << exact;
    EXPECT_NEAR(r.boundary_heat, -q * H * t, 1e-9 * q * H * t);
    // The heat_flux output is the prescribed flux at every contact node; no conductance without a mold temperature.
    ASSERT_EQ(r.flux.size(), 2u);
    for (std::size_t i = 0; i < r.flux.size(); ++i) {
      EXPECT_EQ(r.flux[i], q);
      EXPECT_EQ(r.conductance[i], 0.0);
    }
    std::printf("%s, flux: surface %.4f degC, exact %.4f degC\n",
                method == TimeMethod::implicit_static ? "implicit" : "explicit", r.surface_temperature, exact);
  }
}

TEST(PrescribedHeat, ConstantCoefficientFollowsTheSemiInfiniteSolution) {
  const double h = 5000.0, tm = 150.0, t = 1.0;
  for (TimeMethod method : kMethods) {
    SCOPED_TRACE(method == TimeMethod::implicit_static ? "implicit" : "explicit");
    ContactConfig c = mold_at_a_distance();
    c.heat = ContactHeat::coefficient;
    c.heat_transfer_coefficient = Table1D(h);
    c.mold_temperature = Table1D(tm);
    const Result r = run(c, t, method);
    const double beta = h * std::sqrt(kappa * t) / k;
    const double exact = tm + (T0 - tm) * std::exp(beta * beta) * std::erfc(beta);  // 709.29 °C
    EXPECT_NEAR(r.surface_temperature, exact, 1e-3 * (T0 - exact)) << "exact " << exact;  // measured 0.004 °C
    // The heat out lies between the two bounds of the surface temperature history: h A t (T_s − T_m) at the
    // final and at the initial surface temperature.
    EXPECT_LT(-r.boundary_heat, h * H * t * (T0 - tm));
    EXPECT_GT(-r.boundary_heat, h * H * t * (r.surface_temperature - tm));
    // The outputs: the prescribed coefficient, and q = h (T − T_mold) out of the strand at each node.
    ASSERT_EQ(r.flux.size(), 2u);
    for (std::size_t i = 0; i < r.flux.size(); ++i) {
      EXPECT_EQ(r.conductance[i], h);
      EXPECT_DOUBLE_EQ(r.flux[i], h * (r.node_temperature[i] - tm));
    }
    std::printf("%s, coefficient: surface %.4f degC, exact %.4f degC\n",
                method == TimeMethod::implicit_static ? "implicit" : "explicit", r.surface_temperature, exact);
  }
}

}  // namespace
}  // namespace meniscus
