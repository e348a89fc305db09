// SPDX-License-Identifier: MIT
// The implicit contact law (contact/implicit_contact.hpp) through MoldContact::add_implicit_forces on a real
// strand surface and mold polyline: its tangent ∂f/∂u against central differences of the forces, Richardson-
// extrapolated (δ and δ/2, error O(δ⁴)), relative to the largest entry, 1e-6 — for nodes penetrating in stick and
// in slip, open nodes inside the damping clearance on a segment and outside a convex mold vertex (where the normal
// turns with the node), in 2D and 3D. And the gap conductance's slope ∂h_g/∂T_s against differences of h_g.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "meniscus/contact/gap_conductance.hpp"
#include "meniscus/contact/implicit_contact.hpp"
#include "meniscus/contact/mold_contact.hpp"
#include "meniscus/mesh/structured_mesh.hpp"
#include "meniscus/solver/simulation.hpp"
#include "support/test_decks.hpp"

namespace meniscus {
namespace {

constexpr double W = 0.01, H = 0.005;

/// A block [0, W] × [0, H] (× [0, W] in 3D) above a mold that runs along y = 0 and, from x = 0.6 W, bends down
/// and away from the strand: a convex vertex at (0.6 W, 0).
struct Setup {
  Mesh mesh;
  Deck deck;
};

Setup make_setup(int dim, double friction, double damping) {
  Setup s;
  s.mesh = make_box_mesh(BoxSpec{{5, 2, 2}, {W, H, W}, {0, 0, 0}, dim});
  test::SimpleMaterial mat;
  s.deck = test::make_deck(test::make_material(mat));
  ContactConfig c;
  c.group = "ymin";
  c.mold = {{-0.1, 0.0, 0.0}, {0.6 * W, 0.0, 0.0}, {0.1, -0.05, 0.0}};
  c.friction = friction;
  c.damping = damping;
  c.damping_clearance = 2e-5;
  c.mold_temperature = Table1D(150.0);
  s.deck.contacts.push_back(c);
  s.deck.initial.temperature = 20.0;
  return s;
}

struct Probe {
  std::vector<double> u0;       ///< start of the step (model.u)
  std::vector<double> u;        ///< the iterate
};

/// Start and iterate displacements that put the bottom nodes in every regime: penetration with a small slip
/// (stick) and with a large one (slip), open within the damping clearance, and open near the vertex.
Probe make_probe(const Model& m, const std::vector<std::int32_t>& nodes) {
  Probe p{std::vector<double>(m.u.size(), 0.0), std::vector<double>(m.u.size(), 0.0)};
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const int n = nodes[k];
    const double x = node3(m.x, n)[0], z = node3(m.x, n)[2];
    double* u = node3(p.u, n);
    double* u0 = node3(p.u0, n);
    u0[1] = 3e-6;
    if (x < 0.3 * W) {  // stick: penetrating, slid 1 nm
      u[1] = -2e-6 - 1e-7 * x / W;
      u[0] = 1e-9 * (1.0 + z / W);
      u[2] = m.dim == 3 ? 0.5e-9 : 0.0;
    } else if (x < 0.5 * W) {  // slip: penetrating, slid 5 µm
      u[1] = -1.5e-6;
      u[0] = 5e-6 * (1.0 + x / W);
      u[2] = m.dim == 3 ? -2e-6 * (1.0 + z / W) : 0.0;
    } else if (x < 0.7 * W) {  // open within the clearance, past the vertex (the wedge between its two normals)
      u[1] = 6e-6;
      u[0] = 1e-6 + 2e-7 * z / W;
      u[2] = m.dim == 3 ? 1e-6 : 0.0;
    } else {  // open beyond the vertex: the normal turns with the node
      u[1] = 5e-6;
      u[0] = 1e-6;
      u[2] = 0.0;
    }
  }
  return p;
}

struct Worst {
  double relative = 0.0, largest = 0.0;
  int in_contact = 0, slipping = 0, damped_open = 0, at_vertex = 0;
};

Worst check_tangent(int dim, double friction, double damping) {
  Setup s = make_setup(dim, friction, damping);
  Simulation sim(s.deck, s.mesh, Communicator::world());
  sim.initialize();
  Model m = sim.model();
  std::vector<MoldContact> contacts = sim.contacts();
  MoldContact& c = contacts.front();
  const std::vector<std::int32_t>& nodes = c.nodes();
  const Probe probe = make_probe(m, nodes);
  // The step's start: gaps and friction forces of a committed first evaluation at u0.
  const double dt = 1e-3;
  std::vector<double> f(m.u.size()), tangent(nodes.size() * 9);
  m.u = probe.u0;
  {
    std::vector<double> zero(m.u.size(), 0.0);
    m.u = zero;
    c.add_implicit_forces(m, probe.u0, dt, f, tangent);  // at u0 from a resting start: f_t,n ≠ 0 where stuck
    c.commit_implicit();
    m.u = probe.u0;
  }
  auto forces = [&](const std::vector<double>& u) {
    std::fill(f.begin(), f.end(), 0.0);
    c.add_implicit_forces(m, u, dt, f, tangent);
    return f;
  };
  forces(probe.u);
  const std::vector<double> K = tangent;
  Worst w;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const MoldPoint p = c.mold().closest(node3(m.x, nodes[k])[0], node3(m.x, nodes[k])[1], node3(probe.u, nodes[k])[0],
                                         node3(probe.u, nodes[k])[1]);
    w.in_contact += p.gap < 0.0;
    w.damped_open += p.gap >= 0.0 && c.gap()[k] < 2e-5;
    w.at_vertex += p.curvature > 0.0;
  }
  for (double v : K) w.largest = std::max(w.largest, std::abs(v));
  const double h = 1e-9;  // m: small against the slip and gap scales (µm), large against round-off
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const int n = nodes[k];
    for (int j = 0; j < dim; ++j) {
      auto central = [&](double step) {
        std::vector<double> up = probe.u, um = probe.u;
        up[static_cast<std::size_t>(n) * 3 + j] += step;
        um[static_cast<std::size_t>(n) * 3 + j] -= step;
        const std::vector<double> fp = forces(up), fm = forces(um);
        std::array<double, 3> d{};
        for (int i = 0; i < 3; ++i) d[i] = (fp[static_cast<std::size_t>(n) * 3 + i] - fm[static_cast<std::size_t>(n) * 3 + i]) / (2 * step);
        return d;
      };
      const auto d1 = central(h), d2 = central(0.5 * h);
      for (int i = 0; i < dim; ++i) {
        const double fd = (4.0 * d2[i] - d1[i]) / 3.0;
        w.relative = std::max(w.relative, std::abs(fd - K[k * 9 + i * 3 + j]) / w.largest);
      }
    }
  }
  forces(probe.u);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const double* X = node3(m.x, nodes[k]);
    const double* u = node3(probe.u, nodes[k]);
    ContactPointInput in;
    const MoldPoint p = c.mold().closest(X[0], X[1], u[0], u[1]);
    if (p.gap >= 0.0) continue;
    in.gap = p.gap;
    in.normal = {p.normal[0], p.normal[1], 0.0};
    in.gap_start = c.gap()[k];
    for (int d = 0; d < 3; ++d) in.slip[d] = u[d] - node3(m.u, nodes[k])[d];
    in.stiffness = c.stiffness()[k];
    in.friction = friction;
    in.dt = dt;
    in.friction_start = {0.0, 0.0, 0.0};
    w.slipping += implicit_contact_point(in).slipping;
  }
  return w;
}

TEST(ImplicitContact, TangentMatchesFiniteDifferences2D) {
  for (double friction : {0.0, 0.3})
    for (double damping : {0.0, 1e-4}) {  // c = τ k/Δt = 0.1 k: the damping entries do not hide the others
      const Worst w = check_tangent(2, friction, damping);
      std::printf("2D mu = %.1f tau = %.0e s: max |K_fd - K|/max|K| = %.2e (in contact %d, slipping %d, damped open %d, "
                  "at the vertex %d; max |K| = %.3e N/m)\n",
                  friction, damping, w.relative, w.in_contact, w.slipping, w.damped_open, w.at_vertex, w.largest);
      EXPECT_LE(w.relative, 1e-6) << "mu " << friction << " tau " << damping;
      EXPECT_GE(w.in_contact, 2);
      if (damping > 0.0) {
        EXPECT_GE(w.damped_open, 1);
        EXPECT_GE(w.at_vertex, 1);
      }
    }
}

TEST(ImplicitContact, TangentMatchesFiniteDifferences3D) {
  for (double damping : {0.0, 1e-4}) {
    const Worst w = check_tangent(3, 0.3, damping);
    std::printf("3D mu = 0.3 tau = %.0e s: max |K_fd - K|/max|K| = %.2e (in contact %d, slipping %d, damped open %d, "
                "at the vertex %d)\n", damping, w.relative, w.in_contact, w.slipping, w.damped_open, w.at_vertex);
    EXPECT_LE(w.relative, 1e-6);
    EXPECT_GE(w.in_contact, 4);
    EXPECT_GE(w.slipping, 2);
  }
}

TEST(ImplicitContact, SlipAndStickAreBothExercised) {
  // The probe's slip node must slip and its stick node stick, or the friction tangents above go untested.
  ContactPointInput in;
  in.gap = -1e-6;
  in.normal = {0.0, 1.0, 0.0};
  in.stiffness = 1e10;
  in.friction = 0.3;
  in.slip = {1e-9, 0.0, 0.0};
  EXPECT_FALSE(implicit_contact_point(in).slipping);  // k Δs = 10 N < μ k g = 3000 N
  in.slip = {5e-6, 0.0, 0.0};
  const ContactPointResponse r = implicit_contact_point(in);
  EXPECT_TRUE(r.slipping);
  EXPECT_NEAR(r.friction[0], -0.3 * 1e10 * 1e-6, 1e-9);  // at the Coulomb limit, against the slip
  EXPECT_NEAR(r.force[1], 1e4, 1e-9);
}

TEST(GapConductance, StrandSlopeMatchesFiniteDifferences) {
  GapConductance h;
  h.critical_gap = 1e-4;
  h.gas_conductivity = air_conductivity_table();
  h.contact_resistance = 1e-4;
  double worst = 0.0;
  for (double gap : {5e-5, 2e-4, 1e-3})
    for (double ts : {900.0, 1250.0, 1480.0}) {  // between the air table's points
      const double d = 1e-3;
      const double fd = (h(gap, ts + d, 150.0) - h(gap, ts - d, 150.0)) / (2 * d);
      const double s = h.strand_slope(gap, ts, 150.0);
      worst = std::max(worst, std::abs(fd - s) / std::abs(s));
    }
  std::printf("gap conductance: max |dh/dTs_fd - dh/dTs| / |dh/dTs| = %.2e\n", worst);
  EXPECT_LE(worst, 1e-6);
}

}  // namespace
}  // namespace meniscus
