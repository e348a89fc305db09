// SPDX-License-Identifier: MIT
// The quasi-static equilibrium of the implicit step (implicit/equilibrium.hpp) on small models with every
// constraint: its tangent against Richardson central differences of its residual (relative 1e-6) with
// generalized plane strain, a tie, pressure, penalty contact with friction and damping, and a skew mirror plane in
// a rotated box; the mirror and tie conditions hold exactly in the expanded displacements; the stabilizing
// springs hold a floating part and nothing else.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "implicit/implicit_models.hpp"
#include "meniscus/implicit/equilibrium.hpp"
#include "meniscus/implicit/newton.hpp"
#include "meniscus/mechanics/constraints.hpp"
#include "meniscus/solver/simulation.hpp"

namespace meniscus {
namespace {

constexpr double L = 0.01;

/// A 4×4 distorted J2 box, hot on the right (liquid above 1494.4 °C: skipped cells when skip_liquid).
Deck box_deck(PlaneMode plane, bool skip_liquid) {
  Deck d = test::make_deck(test::j2_material(), Integration::reduced, plane);
  d.blocks[0].skip_liquid = skip_liquid;
  d.initial.temperature = 1100.0;
  return d;
}

struct FdResult {
  double relative = 0.0;
  int free = 0;
};

/// max over free rows and columns |K − ∂r/∂x| / max |K| at x, by Richardson central differences.
FdResult compare_with_differences(Model& m, std::span<MoldContact> contacts, EquilibriumSystem& s,
                                  const std::vector<double>& x, double t, double dt) {
  const int n = s.dofs.size();
  std::vector<double> r(static_cast<std::size_t>(n)), rp(r.size()), rm(r.size());
  assemble_equilibrium(m, contacts, s, x, t, dt, r, true);
  const std::vector<double> K = test::dense(s.K);
  const std::vector<std::uint8_t> fixed = s.fixed;
  double largest = 0.0;
  for (double v : K) largest = std::max(largest, std::abs(v));
  FdResult out;
  double scale = 0.0;
  for (int j = 0; j < n; ++j) scale = std::max(scale, std::abs(x[static_cast<std::size_t>(j)]));
  const double h = 1e-7 * scale;
  for (int j = 0; j < n; ++j) {
    if (fixed[static_cast<std::size_t>(j)]) continue;
    ++out.free;
    const double hj = j == s.dofs.ez() && s.dofs.gps ? 1e-7 * std::abs(x[static_cast<std::size_t>(j)]) + 1e-12 : h;
    auto column = [&](double step) {
      std::vector<double> xp = x, xm = x;
      xp[static_cast<std::size_t>(j)] += step;
      xm[static_cast<std::size_t>(j)] -= step;
      assemble_equilibrium(m, contacts, s, xp, t, dt, rp, false);
      assemble_equilibrium(m, contacts, s, xm, t, dt, rm, false);
      std::vector<double> c(r.size());
      for (std::size_t i = 0; i < c.size(); ++i) c[i] = (rp[i] - rm[i]) / (2 * step);
      return c;
    };
    const std::vector<double> c1 = column(hj), c2 = column(0.5 * hj);
    for (int i = 0; i < n; ++i) {
      if (fixed[static_cast<std::size_t>(i)]) continue;
      const double fd = (4.0 * c2[static_cast<std::size_t>(i)] - c1[static_cast<std::size_t>(i)]) / 3.0;
      out.relative = std::max(out.relative, std::abs(fd - K[static_cast<std::size_t>(i) * n + j]) / largest);
    }
  }
  return out;
}

TEST(Equilibrium, TangentMatchesDifferencesWithTiesPressureAndFrictionalContact) {
  const Mesh mesh = test::distorted_box(2, 4, L);
  Deck d = box_deck(PlaneMode::generalized_plane_strain, true);
  d.mechanical_bcs.push_back(test::fixed("xmin", true, false));
  MechanicalBc tie;
  tie.group = "ymax";
  tie.kind = MechanicalBcKind::tie;
  tie.components = {false, true, false};
  d.mechanical_bcs.push_back(tie);
  MechanicalBc p;
  p.group = "xmax";
  p.kind = MechanicalBcKind::pressure;
  p.value = Table1D(2e6);
  d.mechanical_bcs.push_back(p);
  ContactConfig c;
  c.group = "ymin";
  c.mold = {{-0.1, 0.0, 0.0}, {0.1, 0.0, 0.0}};
  c.friction = 0.3;
  c.damping = 1e-4;
  c.damping_clearance = 1e-5;
  c.mold_temperature = Table1D(150.0);
  d.contacts.push_back(c);
  Simulation sim(d, mesh, Communicator::world());
  sim.initialize();
  Model m = sim.model();
  test::set_temperature_ramp(m, 1000.0, 1600.0, L);  // cells right of x ≈ 8 mm are liquid and skipped
  std::vector<MoldContact> contacts = sim.contacts();
  EquilibriumSystem s = make_equilibrium_system(m, contacts, 1e-8);
  EXPECT_FALSE(s.symmetric);
  start_equilibrium_step(m, s);
  // The iterate: a smooth field with a random part, pressed 2 µm into the mold and slid along it.
  const std::vector<double> u = test::displacement_field(m, 1e-3, 5, L);
  std::vector<double> x(static_cast<std::size_t>(s.dofs.size()), 0.0);
  for (int node = 0; node < m.num_nodes; ++node)
    for (int i = 0; i < 2; ++i) {
      const double y = m.x[static_cast<std::size_t>(node) * 3 + 1];
      const double v = u[static_cast<std::size_t>(node) * 3 + i] + (i == 1 ? -2e-6 * (1.0 - y / L) - 1e-7 : 0.0);
      if (s.dofs.dof(node, i) == node * 2 + i) x[static_cast<std::size_t>(node * 2 + i)] = v;
    }
  x[static_cast<std::size_t>(s.dofs.ez())] = -4e-4;
  const FdResult r = compare_with_differences(m, contacts, s, x, 1.0, 0.01);
  int held = 0, in_contact = 0;
  for (std::size_t e = 0; e < s.fixed.size(); ++e) held += s.fixed[e] && !s.prescribed[e];
  in_contact = contacts.front().sums().nodes_in_contact;
  expand_displacements(s, x, s.u);
  std::vector<double> r0(x.size());
  assemble_equilibrium(m, contacts, s, x, 1.0, 0.01, r0, true);
  in_contact = 0;
  for (std::size_t k = 0; k < contacts.front().nodes().size(); ++k) {
    const int node = contacts.front().nodes()[k];
    in_contact += contacts.front().mold().closest(m.x[node * 3], m.x[node * 3 + 1], s.u[node * 3], s.u[node * 3 + 1]).gap < 0.0;
  }
  std::printf("GPS + tie + pressure + friction: max |K_fd - K|/max|K| = %.2e over %d free equations (%d held, %d "
              "nodes in contact)\n", r.relative, r.free, held, in_contact);
  EXPECT_LE(r.relative, 1e-6);
  EXPECT_GT(held, 0);
  EXPECT_GE(in_contact, 3);
  // The tie: every node of ymax has the y displacement of the first.
  const NodeSet* top = mesh.find_node_set("ymax");
  for (int node : top->nodes) EXPECT_EQ(s.u[static_cast<std::size_t>(node) * 3 + 1], s.u[static_cast<std::size_t>(top->nodes[0]) * 3 + 1]);
}

TEST(Equilibrium, SkewMirrorPlaneByLocalAxesIsExactAndItsTangentMatches) {
  // The box turned by 30°: its xmin face is the plane through the origin with normal (cos 30°, sin 30°).
  Mesh mesh = test::distorted_box(2, 4, L);
  const double a = M_PI / 6, c = std::cos(a), sn = std::sin(a);
  for (int i = 0; i < mesh.num_nodes(); ++i) {
    double* X = &mesh.coordinates[static_cast<std::size_t>(i) * 3];
    const double x = X[0], y = X[1];
    X[0] = c * x - sn * y, X[1] = sn * x + c * y;
  }
  Deck d = box_deck(PlaneMode::plane_strain, false);
  MechanicalBc sym;
  sym.group = "xmin";
  sym.kind = MechanicalBcKind::symmetry;
  sym.normal = {c, sn, 0.0};
  d.mechanical_bcs.push_back(sym);
  d.mechanical_bcs.push_back(test::fixed("origin", false, true));  // with the plane, the origin is held
  Simulation sim(d, mesh, Communicator::world());
  sim.initialize();
  Model m = sim.model();
  test::set_temperature_ramp(m, 1000.0, 1450.0, L);
  ASSERT_FALSE(m.skew_constraints.empty());
  EquilibriumSystem s = make_equilibrium_system(m, {}, 0.0);
  EXPECT_TRUE(s.symmetric);
  start_equilibrium_step(m, s);
  const std::vector<double> u = test::displacement_field(m, 1e-3, 9, L);
  std::vector<double> x(static_cast<std::size_t>(s.dofs.size()), 0.0);
  for (int node = 0; node < m.num_nodes; ++node) {
    const double* R = s.dofs.rotation_of(node);
    for (int i = 0; i < 2; ++i) {
      double v = u[static_cast<std::size_t>(node) * 3 + i];
      if (R) v = R[i * 3] * u[static_cast<std::size_t>(node) * 3] + R[i * 3 + 1] * u[static_cast<std::size_t>(node) * 3 + 1];
      x[static_cast<std::size_t>(s.dofs.dof(node, i))] = s.prescribed[static_cast<std::size_t>(s.dofs.dof(node, i))] ? 0.0 : v;
    }
  }
  const FdResult r = compare_with_differences(m, {}, s, x, 1.0, 0.01);
  std::printf("skew mirror plane (local axes): max |K_fd - K|/max|K| = %.2e over %d free equations, %zu nodes on it\n",
              r.relative, r.free, m.skew_constraints.size());
  EXPECT_LE(r.relative, 1e-6);
  EXPECT_LT(s.K.asymmetry(), 1e-15);
  // u·n = 0 at every node of the plane, to round-off of the rotation.
  expand_displacements(s, x, s.u);
  double worst = 0.0, largest = 0.0;
  for (const SkewConstraint& k : m.skew_constraints) {
    const double* un = &s.u[static_cast<std::size_t>(k.node) * 3];
    worst = std::max(worst, std::abs(un[0] * c + un[1] * sn));
    largest = std::max(largest, std::hypot(un[0], un[1]));
  }
  std::printf("  max |u.n| on the plane = %.2e m (|u| up to %.2e m)\n", worst, largest);
  EXPECT_LE(worst, 1e-15 * largest + 1e-30);
  EXPECT_GT(largest, 0.0);
}

TEST(Equilibrium, StabilizingSpringsHoldAFloatingPartAndOnlyThat) {
  // A 4×1 strip fixed in y on ymin only: free to translate in x, a rigid-body mode. Cooling contracts it.
  const Mesh mesh = make_box_mesh(BoxSpec{{4, 1, 1}, {L, L / 4, 1}, {0, 0, 0}, 2});
  Deck d = box_deck(PlaneMode::plane_strain, false);
  d.mechanical_bcs.push_back(test::fixed("ymin", false, true));
  Simulation sim(d, mesh, Communicator::world());
  sim.initialize();
  Model m = sim.model();
  for (double& T : m.T) T = 1050.0;  // 50 K of cooling from the stress-free 1100 °C
  std::vector<double> r(static_cast<std::size_t>(make_equilibrium_system(m, {}).dofs.size()));
  for (double eps : {0.0, 1e-8}) {
    EquilibriumSystem s = make_equilibrium_system(m, {}, eps);
    start_equilibrium_step(m, s);
    std::vector<double> x = s.x_start;
    NewtonWorkspace ws(s.dofs.size(), default_symmetric_solver());
    NewtonOptions o;
    o.relative_tolerance = 1e-12;
    auto assemble = [&](std::span<const double> xi, std::span<double> ri, SparseMatrix*) {
      return assemble_equilibrium(m, {}, s, xi, 1.0, 1.0, ri, true).material.converged;
    };
    const NewtonReport rep = newton_solve(assemble, std::span<double>(x), s.fixed, s.K, ws, o);
    if (eps == 0.0) {
      EXPECT_EQ(rep.status, NewtonStatus::singular) << "the strip floats in x";
      continue;
    }
    ASSERT_TRUE(rep.converged());
    // The springs' forces are all that is left of the internal forces: the strip contracts freely, each equation
    // off equilibrium by about its spring ε K_ee Δx_e (K_ee of the step's start, stiffer than the yielded one) and
    // no more, against K_ee Δx_e for the same motion held; nodes that do not move carry round-off only.
    EquilibriumSystem plain = make_equilibrium_system(m, {}, 0.0);
    assemble_equilibrium(m, {}, plain, x, 1.0, 1.0, r, true);
    double dx = 0.0, kmax = 0.0;
    for (std::size_t k = 0; k < r.size(); ++k)
      if (!s.fixed[k]) dx = std::max(dx, std::abs(x[k] - s.x_start[k])), kmax = std::max(kmax, std::abs(plain.diagonal[k]));
    double worst = 0.0;
    for (std::size_t k = 0; k < r.size(); ++k) {
      if (s.fixed[k]) continue;
      const double held = std::abs(plain.diagonal[k]) * std::abs(x[k] - s.x_start[k]) + 1e-6 * kmax * dx;
      worst = std::max(worst, std::abs(r[k]) / held);
    }
    std::printf("floating strip held by springs eps = %.0e: %d Newton iterations, max |f_int,e| / (K_ee |dx_e|) = %.2e "
                "(contraction up to %.2e m)\n", eps, rep.iterations, worst, dx);
    EXPECT_LE(worst, 2.0 * eps);
    EXPECT_GT(dx, 0.0);
    EXPECT_LE(rep.iterations, 3);
    EXPECT_GT(dx, 0.0);
  }
}

}  // namespace
}  // namespace meniscus
