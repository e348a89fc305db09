// SPDX-License-Identifier: MIT
// The nodal kernels of the explicit step on their own (no Simulation): the central-difference update against the
// exact motion under a constant force, a = f/m with every constraint that acts on accelerations, the kinematic
// conditions on velocities, and the two ways a NodalSink deposits a cell's values.
#include <gtest/gtest.h>

#include <cmath>

#include "meniscus/mechanics/constraints.hpp"
#include "meniscus/mechanics/mass_scaling.hpp"
#include "meniscus/mechanics/nodal_update.hpp"
#include "meniscus/mesh/structured_mesh.hpp"
#include "meniscus/model/nodal_sink.hpp"
#include "meniscus/solver/build_model.hpp"
#include "support/test_decks.hpp"

namespace meniscus {
namespace {

/// A 2 × 1 quad4 strip, 2 m × 1 m, with the deck's boundary conditions.
Model strip(const std::vector<MechanicalBc>& bcs = {}, PlaneMode plane = PlaneMode::plane_strain) {
  Deck d = test::make_deck(test::make_material({}), Integration::reduced, plane);
  d.mechanical_bcs = bcs;
  const Mesh mesh = make_box_mesh({{2, 1, 1}, {2.0, 1.0, 1.0}, {0, 0, 0}, 2});
  Model m = build_model(d, mesh);
  resolve_tie_constraints(d, mesh, m);
  return m;
}

TEST(MassScaling, AddedMassKeepsMomentumAndRemovedMassKeepsTheVelocity) {
  // A node that gains mass keeps its momentum (the mass arrives at rest); one that loses mass keeps its velocity
  // (the mass leaves moving with it, taking its own momentum): no rescaling raises a node's kinetic energy.
  Model m = strip();
  m.mass_previous.assign(static_cast<std::size_t>(m.num_nodes), 2.0);
  m.mass.assign(static_cast<std::size_t>(m.num_nodes), 2.0);
  m.mass[0] = 8.0;     // gains
  m.mass[1] = 0.5;     // loses
  for (int i = 0; i < m.num_nodes; ++i) node3(m.v, i)[0] = 1.0, node3(m.v, i)[1] = -3.0;
  conserve_momentum(m);
  EXPECT_DOUBLE_EQ(node3(m.v, 0)[0] * m.mass[0], 1.0 * 2.0);
  EXPECT_DOUBLE_EQ(node3(m.v, 0)[1] * m.mass[0], -3.0 * 2.0);
  EXPECT_DOUBLE_EQ(node3(m.v, 1)[0], 1.0);
  EXPECT_DOUBLE_EQ(node3(m.v, 1)[1], -3.0);
  EXPECT_DOUBLE_EQ(node3(m.v, 2)[0], 1.0);  // unchanged mass
  // With a reference motion the same holds for the velocity relative to it.
  m.reference_velocity.assign(m.v.size(), 0.0);
  for (int i = 0; i < m.num_nodes; ++i) node3(m.reference_velocity, i)[0] = 0.5, node3(m.v, i)[0] = 1.0;
  m.mass_previous = m.mass;
  m.mass[0] = 16.0, m.mass[1] = 0.25;
  conserve_momentum(m);
  EXPECT_DOUBLE_EQ(node3(m.v, 0)[0], 0.5 + 0.5 * 8.0 / 16.0);
  EXPECT_DOUBLE_EQ(node3(m.v, 1)[0], 1.0);
}

TEST(NodalUpdate, CentralDifferenceMovesAConstantlyForcedMassExactly) {
  // u(t) = ½ a t² is integrated exactly by the central difference started from v^{−½} = 0 with Δt^{−½} = 0.
  Model m = strip();
  const double a = 3.0, dt = 1e-3;
  for (int i = 0; i < m.num_nodes; ++i) node3(m.a, i)[0] = a;
  double dt_prev = 0.0;
  const int steps = 50;
  for (int k = 0; k < steps; ++k) {
    kick_and_drift(m, dt_prev, dt);
    dt_prev = dt;
  }
  const double t = steps * dt;
  for (int i = 0; i < m.num_nodes; ++i) {
    EXPECT_NEAR(node3(m.u, i)[0], 0.5 * a * t * t, 1e-15);
    EXPECT_NEAR(node3(m.v, i)[0], a * (t - 0.5 * dt), 1e-13);  // v at n − ½
    EXPECT_EQ(node3(m.u, i)[1], 0.0);
  }
}

TEST(NodalUpdate, KineticEnergyCountsOwnedNodesOnly) {
  Model m = strip();
  for (int i = 0; i < m.num_nodes; ++i) node3(m.v, i)[1] = 2.0;
  m.node_owned[0] = 0;  // another rank counts it
  double expected = 0.0;
  for (int i = 1; i < m.num_nodes; ++i) expected += 0.5 * m.mass[i] * 4.0;
  EXPECT_DOUBLE_EQ(kick_and_drift(m, 0.0, 1e-6), expected);
}

TEST(NodalUpdate, AccelerationsHonourFixedDofsSkewPlanesAndTies) {
  MechanicalBc sym;
  sym.group = "xmax";
  sym.kind = MechanicalBcKind::symmetry;
  sym.normal = {1.0 / std::sqrt(2.0), -1.0 / std::sqrt(2.0), 0.0};
  MechanicalBc tie;  // on the one node at the origin, clear of the skew plane (build_model refuses both on a node)
  tie.group = "origin";
  tie.kind = MechanicalBcKind::tie;
  tie.components = {false, true, false};
  Model m = strip({test::fixed("xmin", true, false), sym, tie});
  for (int i = 0; i < m.num_nodes; ++i) {
    node3(m.f, i)[0] = 1.0 + i;
    node3(m.f, i)[1] = 2.0 - 0.5 * i;
  }
  const std::vector<double> tie_force{7.0}, tie_mass{5.0};
  compute_accelerations(m, {tie_force, tie_mass, 0.0, 0.0}, 1e-4, 0.9);
  for (int i = 0; i < m.num_nodes; ++i) {
    const double* a = node3(m.a, i);
    const double* x = node3(m.x, i);
    const bool on_tie = x[0] == 0.0 && x[1] == 0.0;
    if (x[0] == 0.0) {
      EXPECT_EQ(a[0], 0.0) << "fixed x at node " << i;
    }
    if (x[0] == 2.0) {  // on the plane with normal (1, −1)/√2: no normal part, the tangential part of f/m kept
      EXPECT_NEAR(a[0] - a[1], 0.0, 1e-12) << "node " << i;
      if (!on_tie) {
        const double tangential = (node3(m.f, i)[0] + node3(m.f, i)[1]) / std::sqrt(2.0) * m.inverse_mass[i];
        EXPECT_NEAR((a[0] + a[1]) / std::sqrt(2.0), tangential, 1e-12);
      }
    }
    if (on_tie) {
      EXPECT_DOUBLE_EQ(a[1], 7.0 / 5.0) << "tie node " << i;
    }
    if (!on_tie && x[0] > 0.0 && x[0] < 2.0) {
      EXPECT_DOUBLE_EQ(a[0], node3(m.f, i)[0] / m.mass[i]);
      EXPECT_DOUBLE_EQ(a[1], node3(m.f, i)[1] / m.mass[i]);
    }
    EXPECT_EQ(a[2], 0.0);  // 2D: z never moves
  }
}

TEST(NodalUpdate, OutOfPlaneDofRelaxesAtHalfTheSafetyFactor) {
  Model m = strip({}, PlaneMode::generalized_plane_strain);
  ASSERT_TRUE(m.out_of_plane.active);
  const double k = 4e9, dt = 2e-5, f = 0.9;
  compute_accelerations(m, {{}, {}, -3e5, k}, dt, f);
  const OutOfPlane& z = m.out_of_plane;
  EXPECT_NEAR(std::sqrt(z.stiffness / z.mass) * dt, f / 2.0, 1e-14);  // ω_z Δt = f/2
  EXPECT_DOUBLE_EQ(z.acceleration, -3e5 / z.mass);
}

TEST(Constraints, VelocitiesFollowTheirConditionsAndTiesFollowAConstrainedNode) {
  MechanicalBc vel;
  vel.group = "xmin";
  vel.kind = MechanicalBcKind::velocity;
  vel.components = {true, false, false};
  vel.value = Table1D({0.0, 1.0}, {0.0, 2.0});  // v = 2t
  MechanicalBc disp;
  disp.group = "xmax";
  disp.kind = MechanicalBcKind::displacement;
  disp.components = {true, false, false};
  disp.value = Table1D({0.0, 1.0}, {0.0, 1e-3});  // u = 1e-3 t
  MechanicalBc tie;  // x of the top edge, which holds a node of xmin: the tie follows the velocity
  tie.group = "ymax";
  tie.kind = MechanicalBcKind::tie;
  tie.components = {true, false, false};
  Model m = strip({vel, disp, tie});
  ASSERT_EQ(m.ties.size(), 1u);
  EXPECT_TRUE(m.ties[0].constrained);
  const double t = 0.5, dt = 0.1;
  apply_kinematic_bcs(m, t, dt);
  for (int i = 0; i < m.num_nodes; ++i) {
    const double* x = node3(m.x, i);
    const double vx = node3(m.v, i)[0];
    if (x[1] == 1.0 || x[0] == 0.0) {
      EXPECT_DOUBLE_EQ(vx, 2.0 * (t + 0.5 * dt)) << "node " << i;
    } else if (x[0] == 2.0) {
      EXPECT_NEAR(vx, (1e-3 * (t + dt) - 0.0) / dt, 1e-15) << "node " << i;
    }
  }
}

TEST(NodalSink, DirectAddsInOrderAndGatheredNodesGoToTheCorners) {
  std::vector<double> nodal(3, 1.0), corners(2 * 2, -9.0);
  const std::int32_t conn[2] = {0, 2};
  const double values[2] = {0.5, 0.25};
  NodalSink::direct(nodal.data(), 1).deposit<1>(0, 2, conn, values, 1);
  EXPECT_EQ(nodal, (std::vector<double>{1.5, 1.0, 1.25}));
  const std::vector<std::uint8_t> gathered_nodes{0, 0, 1}, gathered_cells{0, 1};
  const NodalSink sink(nodal.data(), 1, gathered_nodes.data(), gathered_cells.data(), corners.data());
  sink.deposit<1>(0, 2, conn, values, 1);  // cell 0 touches no gathered node: straight in
  EXPECT_EQ(nodal, (std::vector<double>{2.0, 1.0, 1.5}));
  sink.deposit<1>(1, 2, conn, values, 1);  // cell 1: node 0 straight in, node 2 to its corner slot (1, 1)
  EXPECT_EQ(nodal, (std::vector<double>{2.5, 1.0, 1.5}));
  EXPECT_EQ(corners[3], 0.25);
  EXPECT_EQ(corners[2], -9.0);
  sink.skip<1>(1, 2, conn);  // a skipped cell: zero at its gathered corners only
  EXPECT_EQ(corners[3], 0.0);
  EXPECT_EQ(corners[2], -9.0);
}

}  // namespace
}  // namespace meniscus
