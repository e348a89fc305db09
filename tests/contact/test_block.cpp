// SPDX-License-Identifier: MIT
// Penalty contact with Coulomb friction on small elastic blocks, against closed-form expectations: a block pressed
// onto a rigid plane carries the load, a sliding block stops where Coulomb friction says, a cooling block opens a
// gap of its thermal contraction, and the interface conducts per eq. 28 at a prescribed gap.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "contact/contact_stepper.hpp"
#include "meniscus/core/structured_mesh.hpp"
#include "support/test_decks.hpp"

namespace meniscus {
namespace {

constexpr double W = 0.01, H = 0.005;  // block, m
constexpr double E = 200e9, nu = 0.3, rho = 7800.0;
const double lambda2mu = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu));

Mesh block_mesh() { return make_box_mesh(BoxSpec{{8, 4, 1}, {W, H, 1}, {0, 0, 0}, 2}); }

ContactConfig floor_contact(double friction) {
  ContactConfig c;
  c.group = "ymin";
  c.mold = {{-0.1, 0.0, 0.0}, {0.1, 0.0, 0.0}};
  c.friction = friction;
  c.mold_temperature = Table1D(20.0);
  return c;
}

Deck pressed_deck(double p0, double ramp, double friction) {
  test::SimpleMaterial s;
  s.youngs_modulus = E, s.poisson_ratio = nu, s.density = rho;
  Deck d = test::make_deck(test::make_material(s));
  MechanicalBc p;
  p.group = "ymax";
  p.kind = MechanicalBcKind::pressure;
  p.value = Table1D({0.0, ramp}, {0.0, p0});
  d.mechanical_bcs.push_back(p);
  d.contacts.push_back(floor_contact(friction));
  d.initial.temperature = 20.0;
  return d;
}

TEST(MoldContact, PressedBlockCarriesTheLoadWithinThePenaltyTolerance) {
  const double p0 = 10e6, ramp = 60e-6, hold = 60e-6;
  const Mesh mesh = block_mesh();
  Deck d = pressed_deck(p0, ramp, 0.1);
  d.mechanical_bcs.push_back(test::fixed("xmin", true, false));
  test::ContactStepper s(d, mesh);
  double force_sum = 0.0, pen_sum = 0.0, max_pen = 0.0, max_imbalance = 0.0;
  int samples = 0;
  while (s.t < ramp + hold) {
    s.step();
    const ContactSums& c = s.contacts[0].sums();
    max_pen = std::max(max_pen, c.max_penetration);
    // Energy: what the pressure did is held as kinetic, strain, hourglass and penalty energy or was dissipated by
    // friction; nothing may be created.
    const double held = s.kinetic_energy() + s.sums.strain_energy + s.sums.hourglass_energy + c.penalty_energy +
                        c.friction_work;
    if (s.t > 0.2 * ramp) max_imbalance = std::max(max_imbalance, (held - s.external_work) / s.external_work);
    if (s.t > ramp) {
      force_sum += c.normal_force[1];
      // Area-weighted mean penetration (k_a ∝ A_a, so Σ f = (λ+2μ)/h Σ A g: this mean is exact at equilibrium).
      const MoldContact& mc = s.contacts[0];
      double ag = 0.0, a = 0.0;
      for (std::size_t i = 0; i < mc.gap().size(); ++i) ag -= mc.area()[i] * mc.gap()[i], a += mc.area()[i];
      pen_sum += ag / a;
      ++samples;
    }
  }
  ASSERT_GT(samples, 50);
  // The mean contact force equals the applied load p W (per unit thickness).
  EXPECT_NEAR(force_sum / samples, p0 * W, 0.01 * p0 * W);
  // Penalty tolerance: a spring of the surface cell's stiffness gives g = p h / (λ+2μ) under the load.
  const double h = H / 4, g_static = p0 * h / lambda2mu;
  EXPECT_NEAR(pen_sum / samples, g_static, 0.1 * g_static);
  EXPECT_LT(max_pen, 1.5 * g_static);
  EXPECT_LT(max_imbalance, 0.01) << "energy grew";
  std::printf("pressed: force/pW %.5f, penetration/g_static %.4f, max/g_static %.3f, energy excess %.2e\n",
              force_sum / samples / (p0 * W), pen_sum / samples / g_static, max_pen / g_static, max_imbalance);
}

TEST(MoldContact, SlidingBlockStopsWhereCoulombFrictionSays) {
  const double p0 = 1e6, mu = 0.3, v0 = 1.0, settle = 60e-6;
  const Mesh mesh = block_mesh();
  test::ContactStepper s(pressed_deck(p0, 0.5 * settle, mu), mesh);
  // Settle under the load with every x held, then release the block at v0.
  KinematicBc hold;
  hold.kind = MechanicalBcKind::fixed;
  for (int i = 0; i < s.m.num_nodes; ++i) hold.dofs.push_back(i * 3);
  s.m.kinematic_bcs.push_back(hold);
  while (s.t < settle) s.step();
  s.m.kinematic_bcs.pop_back();
  double m_total = 0.0, x0 = 0.0;
  for (int i = 0; i < s.m.num_nodes; ++i) {
    s.m.v[i * 3] = v0;
    m_total += s.m.mass[i];
    x0 += s.m.mass[i] * s.m.u[i * 3];
  }
  const double t_stop = m_total * v0 / (mu * p0 * W);
  const double expected = m_total * v0 * v0 / (2 * mu * p0 * W);
  const double t_release = s.t;
  while (s.t < t_release + 2.0 * t_stop) s.step();
  double x = 0.0, p = 0.0;
  for (int i = 0; i < s.m.num_nodes; ++i) {
    x += s.m.mass[i] * s.m.u[i * 3];
    p += s.m.mass[i] * s.m.v[i * 3];
  }
  const double travelled = (x - x0) / m_total;
  EXPECT_NEAR(travelled, expected, 0.03 * expected);
  std::printf("sliding: travelled/expected %.4f, friction work/KE0 %.4f\n", travelled / expected,
              s.contacts[0].sums().friction_work / (0.5 * m_total * v0 * v0));
  // Stopped and sticking: the remaining momentum is elastic ringing, far below the initial one.
  EXPECT_LT(std::abs(p), 0.02 * m_total * v0);
  // Friction dissipated the kinetic energy it took.
  EXPECT_NEAR(s.contacts[0].sums().friction_work, 0.5 * m_total * v0 * v0, 0.05 * 0.5 * m_total * v0 * v0);
}

TEST(MoldContact, CoolingBlockOpensTheGapOfItsThermalContraction) {
  const double alpha = 1.5e-5, dT = -100.0, ramp = 60e-6, hold = 60e-6;
  test::SimpleMaterial mat;
  mat.youngs_modulus = E, mat.poisson_ratio = nu, mat.density = rho, mat.expansion = alpha;
  mat.reference_temperature = 1000.0;
  Deck d = test::make_deck(test::make_material(mat));
  d.initial.temperature = 1000.0;
  d.mechanical_bcs.push_back(test::fixed("xmin", true, false));
  d.mechanical_bcs.push_back(test::fixed("ymin", false, true));
  ContactConfig c;
  c.group = "xmax";
  c.mold = {{W, -0.1, 0.0}, {W, 0.1, 0.0}};  // touching the right face at t = 0
  c.mold_temperature = Table1D(1000.0);       // no heat flow: the temperature is prescribed below
  d.contacts.push_back(c);
  const Mesh mesh = block_mesh();
  test::ContactStepper s(d, mesh);
  const ThermalMaterial& tm = s.m.thermal_materials[0];
  double gap_sum = 0.0, pressure_max = 0.0;
  int samples = 0;
  while (s.t < ramp + hold) {
    const double T = 1000.0 + dT * std::min(1.0, (s.t + s.dt) / ramp);
    for (int i = 0; i < s.m.num_nodes; ++i) s.m.T[i] = T, s.m.H[i] = tm.enthalpy(T);
    s.step();
    for (int i = 0; i < s.m.num_nodes; ++i) s.m.T[i] = T, s.m.H[i] = tm.enthalpy(T);
    if (s.t > ramp) {
      double g = 0.0;
      for (double gi : s.contacts[0].gap()) g += gi / s.contacts[0].gap().size();
      gap_sum += g;
      ++samples;
      for (double pi : s.contacts[0].pressure()) pressure_max = std::max(pressure_max, pi);
    }
  }
  // Plane strain, free in x and y: ε_xx = (1+ν) α ΔT, so the face recedes by (1+ν) α |ΔT| W.
  const double expected = (1 + nu) * alpha * -dT * W;
  EXPECT_NEAR(gap_sum / samples, expected, 0.02 * expected);
  std::printf("cooling: gap/expected %.4f\n", gap_sum / samples / expected);
  EXPECT_EQ(pressure_max, 0.0) << "an open contact carries no pressure";
}

TEST(MoldContact, HeatFlowFollowsEquation28AtAPrescribedGap) {
  test::SimpleMaterial mat;
  Deck d = test::make_deck(test::make_material(mat));
  d.initial.temperature = 1300.0;
  ContactConfig c;
  c.group = "xmax";
  c.mold = {{W, -0.1, 0.0}, {W, 0.1, 0.0}};
  c.velocity_x = Table1D(1e-3);  // the mold recedes at 1 mm/s: gap d = 1e-3 t
  c.mold_temperature = Table1D(150.0);
  c.contact_resistance = 1e-4;
  d.contacts.push_back(c);
  const Mesh mesh = block_mesh();
  const Model m = build_model(d, mesh);
  MoldContact contact(d.contacts[0], mesh, m);
  std::vector<double> f(m.f.size(), 0.0), heat(m.num_nodes, 0.0);
  for (double t : {0.0, 0.05, 0.3, 1.0}) {
    contact.add_forces(m, t, 0.0, f);
    std::fill(heat.begin(), heat.end(), 0.0);
    const double q = contact.add_heat(m, t, heat);
    const double gap = 1e-3 * t;
    for (double g : contact.gap()) EXPECT_NEAR(g, gap, 1e-12);
    const double h = 1.0 / (std::max(gap, 1e-4) / air_conductivity_table()(0.5 * (1300.0 + 150.0)) + 1e-4) +
                     radiation_coefficient(1300.0, 150.0, 0.8, 0.5);
    // Σ ∫N dA over the face is its length H: the whole face conducts h (T_m − T) H.
    EXPECT_NEAR(q, h * (150.0 - 1300.0) * H, 1e-9 * std::abs(q)) << "t = " << t;
  }
}

}  // namespace
}  // namespace meniscus
