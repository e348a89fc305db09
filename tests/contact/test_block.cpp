// SPDX-License-Identifier: MIT
// Penalty contact with Coulomb friction on small elastic blocks, against closed-form expectations: a block pressed
// onto a rigid plane carries the load, a sliding block stops where Coulomb friction says, a cooling block opens a
// gap of its thermal contraction, and the interface conducts per eq. 28 at a prescribed gap.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "meniscus/core/error.hpp"
#include "meniscus/mesh/structured_mesh.hpp"
#include "meniscus/solver/build_model.hpp"
#include "meniscus/solver/simulation.hpp"
#include "support/test_decks.hpp"

namespace meniscus {
namespace {

constexpr double W = 0.01, H = 0.005;  // block, m
constexpr double E = 200e9, nu = 0.3, rho = 7800.0;
const double lambda2mu = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu));

Mesh block_mesh() { return make_box_mesh(BoxSpec{{8, 4, 1}, {W, H, 1}, {0, 0, 0}, 2}); }

/// Σ −p(t) ∫N n dA · v: the power of the pressure loads for a velocity field v, W (W/m in 2D).
double pressure_power(const Model& m, double t, const std::vector<double>& v) {
  double w = 0.0;
  for (const PressureLoad& p : m.pressures)
    for (std::size_t i = 0; i < p.nodes.size(); ++i)
      for (int d = 0; d < m.dim; ++d) w -= p.value(t) * p.area_normal[i * 3 + d] * v[p.nodes[i] * 3 + d];
  return w;
}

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
  Simulation s(d, mesh, Communicator::world());
  s.initialize();
  const Model& m = s.model();
  double force_sum = 0.0, pen_sum = 0.0, max_pen = 0.0, max_imbalance = 0.0, external_work = 0.0;
  int samples = 0;
  while (s.time() < ramp + hold) {
    // The pressure's work over the step, trapezoidal in the load: ½ (f(t_n) + f(t_n+1)) · Δt v^{n+½}.
    const double t0 = s.time();
    s.step();
    external_work += 0.5 * s.last_dt() * (pressure_power(m, t0, m.v) + pressure_power(m, s.time(), m.v));
    const ContactSums& c = s.contacts()[0].sums();
    max_pen = std::max(max_pen, c.max_penetration);
    // Energy: what the pressure did is held as kinetic, strain, hourglass and penalty energy or was dissipated by
    // friction; nothing may be created.
    const EnergyAudit& e = s.energy();
    const double held = e.kinetic + e.strain + e.hourglass + c.penalty_energy + c.friction_work;
    if (s.time() > 0.2 * ramp) max_imbalance = std::max(max_imbalance, (held - external_work) / external_work);
    if (s.time() > ramp) {
      force_sum += c.normal_force[1];
      // Area-weighted mean penetration (k_a ∝ A_a, so Σ f = (λ+2μ)/h Σ A g: this mean is exact at equilibrium).
      const MoldContact& mc = s.contacts()[0];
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

TEST(MoldContact, PressedHexBlockOnAnExtrudedMoldCarriesTheLoad) {
  // The same block in 3D (hex8, 8 × 4 × 2 cells, 4 mm deep) on the floor polyline extruded along z: the contact
  // force is p W D and the penetration the surface cell's spring, as in 2D.
  const double p0 = 10e6, ramp = 60e-6, hold = 60e-6, D = 0.004;
  const Mesh mesh = make_box_mesh(BoxSpec{{8, 4, 2}, {W, H, D}, {0, 0, 0}, 3});
  Deck d = pressed_deck(p0, ramp, 0.1);
  d.mechanical_bcs.push_back(test::fixed("xmin", true, false));
  d.mechanical_bcs.push_back(test::fixed("zmin", false, false, true));
  Simulation s(d, mesh, Communicator::world());
  s.initialize();
  double force_sum = 0.0, pen_sum = 0.0, lateral = 0.0;
  int samples = 0;
  while (s.time() < ramp + hold) {
    s.step();
    if (s.time() <= ramp) continue;
    const MoldContact& mc = s.contacts()[0];
    force_sum += mc.sums().normal_force[1];
    lateral = std::max({lateral, std::abs(mc.sums().normal_force[0]), std::abs(mc.sums().normal_force[2])});
    double ag = 0.0, a = 0.0;
    for (std::size_t i = 0; i < mc.gap().size(); ++i) ag -= mc.area()[i] * mc.gap()[i], a += mc.area()[i];
    pen_sum += ag / a;
    ++samples;
  }
  ASSERT_GT(samples, 50);
  EXPECT_EQ(s.contacts()[0].nodes().size(), 9u * 3u) << "every node of the ymin face is a contact node";
  EXPECT_NEAR(force_sum / samples, p0 * W * D, 0.01 * p0 * W * D);
  const double g_static = p0 * (H / 4) / lambda2mu;
  EXPECT_NEAR(pen_sum / samples, g_static, 0.1 * g_static);
  EXPECT_LT(lateral, 1e-9 * p0 * W * D) << "a horizontal floor pushes only along y";
  std::printf("pressed hex: force/pWD %.5f, penetration/g_static %.4f\n", force_sum / samples / (p0 * W * D),
              pen_sum / samples / g_static);
}

TEST(MoldContact, HexBlockPressedOntoTheCurvedFunnelSurfaceCarriesTheLoad) {
  // A hex block (8 × 4 × 4 cells, 25 × 5 × 4 mm) whose top face lies on the funnel's wide face across the
  // inflection point, where the surface is steepest (slope 0.11 at this depth), pressed up into the mold by a
  // pressure on its bottom face (a copy of the top, 5 mm lower). With local time each z has its own depth, so the
  // surface also tilts along z (0.12 mm over the 4 mm). The mold moves at a casting speed slow enough (1 mm/s:
  // 0.4 nm during the test, against a 46 nm penalty penetration) to stand still. x is fixed at one end: the slope
  // pushes the block sideways.
  const double p0 = 10e6, ramp = 60e-6, hold = 60e-6, W = 0.025, H = 0.005, D = 0.004, x0 = 0.29;
  ContactConfig c;
  c.group = "ymax";
  c.friction = 0.1;
  c.mold_temperature = Table1D(20.0);
  c.casting_speed = 1e-3;
  c.meniscus_level = 0.1;
  FunnelMold f;  // the docs/funnel.md funnel
  c.profile = f;
  c.local_time = LocalTime{true, c.casting_speed, -0.3};  // every z below the meniscus already: Z = 0.4 + z
  auto depth = [&](double z) { return c.meniscus_level + (z - c.local_time.leading_edge); };
  Mesh mesh = make_box_mesh(BoxSpec{{8, 4, 4}, {W, H, D}, {x0, 0, 0}, 3});
  for (std::size_t i = 0; i * 3 < mesh.coordinates.size(); ++i) {
    double* X = &mesh.coordinates[i * 3];
    X[1] += funnel_wide_face(f, X[0], depth(X[2])) - H;
  }
  Deck d = pressed_deck(p0, ramp, 0.1);
  d.contacts = {c};
  d.mechanical_bcs[0].group = "ymin";  // the pressure, pushing up (+y) into the mold
  d.mechanical_bcs.push_back(test::fixed("xmin", true, false));
  d.mechanical_bcs.push_back(test::fixed("zmin", false, false, true));
  Simulation s(d, mesh, Communicator::world());
  s.initialize();
  const Model& m = s.model();
  const MoldContact& mc = s.contacts()[0];
  EXPECT_EQ(mc.nodes().size(), 9u * 5u) << "every node of the top face is a contact node";
  double force = 0.0, pen_sum = 0.0, normal_error = 0.0;
  int samples = 0;
  while (s.time() < ramp + hold) {
    s.step();
    if (s.time() <= ramp) continue;
    force += mc.sums().normal_force[1] + mc.sums().friction_force[1];
    double ag = 0.0, a = 0.0;
    for (std::size_t i = 0; i < mc.gap().size(); ++i) {
      ag -= mc.area()[i] * mc.gap()[i], a += mc.area()[i];
      // The normal the contact used is the surface's at the node's x and depth.
      const double* X = &m.x[static_cast<std::size_t>(mc.nodes()[i]) * 3];
      double slope = 0.0;
      funnel_shape(f, X[0], &slope);
      slope *= funnel_crown(f, depth(X[2]) + c.casting_speed * s.time());
      const double len = std::hypot(1.0, slope);
      normal_error = std::max({normal_error, std::abs(mc.normals()[i * 2] - slope / len),
                               std::abs(mc.normals()[i * 2 + 1] + 1.0 / len)});
    }
    pen_sum += ag / a;
    ++samples;
  }
  ASSERT_GT(samples, 50);
  // The load's y part: p times the block's plan area W D (the bottom face is curved, its projection is W D).
  EXPECT_NEAR(-force / samples, p0 * W * D, 0.01 * p0 * W * D);
  // The penetration is the surface cell's spring under the local normal pressure p cos: within 10 %.
  const double g_static = p0 * (H / 4) / lambda2mu;
  EXPECT_NEAR(pen_sum / samples, g_static, 0.1 * g_static);
  EXPECT_LT(normal_error, 1e-6) << "contact normals against the curved surface's";
  std::printf("pressed hex on the funnel: force/pWD %.5f, penetration/g_static %.4f, normal error %.2e\n",
              -force / samples / (p0 * W * D), pen_sum / samples / g_static, normal_error);
}

TEST(MoldContact, SlidingBlockStopsWhereCoulombFrictionSays) {
  const double p0 = 1e6, mu = 0.3, v0 = 1.0, settle = 60e-6;
  const Mesh mesh = block_mesh();
  Simulation s(pressed_deck(p0, 0.5 * settle, mu), mesh, Communicator::world());
  s.initialize();
  Model& m = s.model();
  // Settle under the load while every x is driven at v0 (the block slides, friction at its Coulomb limit), then
  // release it: from there only friction decelerates it. (Releasing a block at rest with a velocity kick would
  // trip the solver's runaway check, which compares the kinetic energy with its value 256 steps earlier.)
  KinematicBc drive;
  drive.kind = MechanicalBcKind::velocity;
  drive.value = Table1D(v0);
  for (int i = 0; i < m.num_nodes; ++i) drive.dofs.push_back(i * 3);
  m.kinematic_bcs.push_back(drive);
  while (s.time() < settle) s.step();
  m.kinematic_bcs.pop_back();
  const double work0 = s.contacts()[0].sums().friction_work;
  double m_total = 0.0, x0 = 0.0;
  for (int i = 0; i < m.num_nodes; ++i) {
    m_total += m.mass[i];
    x0 += m.mass[i] * m.u[i * 3];
  }
  const double t_stop = m_total * v0 / (mu * p0 * W);
  const double expected = m_total * v0 * v0 / (2 * mu * p0 * W);
  const double t_release = s.time();
  while (s.time() < t_release + 2.0 * t_stop) s.step();
  double x = 0.0, p = 0.0;
  for (int i = 0; i < m.num_nodes; ++i) {
    x += m.mass[i] * m.u[i * 3];
    p += m.mass[i] * m.v[i * 3];
  }
  const double travelled = (x - x0) / m_total;
  EXPECT_NEAR(travelled, expected, 0.03 * expected);
  std::printf("sliding: travelled/expected %.4f, friction work/KE0 %.4f\n", travelled / expected,
              (s.contacts()[0].sums().friction_work - work0) / (0.5 * m_total * v0 * v0));
  // Stopped and sticking: the remaining momentum is elastic ringing, far below the initial one.
  EXPECT_LT(std::abs(p), 0.02 * m_total * v0);
  // Friction dissipated the kinetic energy it took.
  EXPECT_NEAR(s.contacts()[0].sums().friction_work - work0, 0.5 * m_total * v0 * v0, 0.05 * 0.5 * m_total * v0 * v0);
}

TEST(MoldContact, SaveAndLoadRestoreTheContactStateBitForBit) {
  // A mold sliding under the pressed block drags it by friction (stick, then slip): the tangential forces and the
  // mold's step-by-step translation are history. A contact rebuilt from the deck and loaded from save() must then
  // give exactly the forces of the one the solver keeps stepping.
  const Mesh mesh = block_mesh();
  Deck d = pressed_deck(1e6, 20e-6, 0.3);
  d.contacts[0].velocity_x = Table1D({0.0, 400e-6}, {0.0, 0.5});  // 1250 m/s²: within what μ p W can drag
  Simulation s(d, mesh, Communicator::world());
  s.initialize();
  const Model& m = s.model();
  while (s.time() < 30e-6) s.step();
  std::vector<char> saved;
  s.contacts()[0].save(saved);
  MoldContact copy(d.contacts[0], mesh, m);
  std::size_t offset = 0;
  copy.load(saved, offset);
  EXPECT_EQ(offset, saved.size());
  std::vector<double> f(m.f.size());
  int stuck = 0;
  for (int k = 0; k < 200; ++k) {
    s.step();
    std::fill(f.begin(), f.end(), 0.0);
    copy.add_forces(m, s.time(), s.last_dt(), f);
    const MoldContact& live = s.contacts()[0];
    ASSERT_EQ(copy.sums().friction_force, live.sums().friction_force) << "step " << k;
    ASSERT_EQ(copy.sums().normal_force, live.sums().normal_force) << "step " << k;
    ASSERT_EQ(copy.sums().friction_work, live.sums().friction_work) << "step " << k;
    ASSERT_EQ(copy.gap(), live.gap()) << "step " << k;
    ASSERT_EQ(copy.mold().vertices(), live.mold().vertices()) << "step " << k;
    stuck += std::abs(live.sums().friction_force[0]) < 0.3 * std::abs(live.sums().normal_force[1]) * 0.99;
  }
  EXPECT_GT(stuck, 0) << "the history must include sticking nodes";
  std::vector<char> bad(saved.begin(), saved.begin() + 16);
  offset = 0;
  EXPECT_THROW(copy.load(bad, offset), InputError);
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
  Simulation s(d, mesh, Communicator::world());
  s.initialize();
  Model& m = s.model();
  const ThermalMaterial& tm = m.thermal_materials[0];
  double gap_sum = 0.0, pressure_max = 0.0;
  int samples = 0;
  while (s.time() < ramp + hold) {
    // The step to come is the last one's (fixed by the mass scaling or the natural limit).
    const double T = 1000.0 + dT * std::min(1.0, (s.time() + s.last_dt()) / ramp);
    for (int i = 0; i < m.num_nodes; ++i) m.T[i] = T, m.H[i] = tm.enthalpy(T);
    s.step();
    for (int i = 0; i < m.num_nodes; ++i) m.T[i] = T, m.H[i] = tm.enthalpy(T);
    if (s.time() > ramp) {
      const MoldContact& mc = s.contacts()[0];
      double g = 0.0;
      for (double gi : mc.gap()) g += gi / mc.gap().size();
      gap_sum += g;
      ++samples;
      for (double pi : mc.pressure()) pressure_max = std::max(pressure_max, pi);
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
