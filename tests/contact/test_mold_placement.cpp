// SPDX-License-Identifier: MIT
// Where a mold starts against its strand (input/mold_placement.hpp): a mold inside the strand is measured and
// refused, `adjust` offsets it so that every segment moves out parallel to itself by the deepest penetration
// (checked against the offset geometry computed by hand), and a far mold is warned about.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "meniscus/input/mold_placement.hpp"
#include "meniscus/core/error.hpp"
#include "meniscus/mesh/structured_mesh.hpp"

namespace meniscus {
namespace {

/// 0.1 m × 0.1 m, 10 × 10 cells, with the node set "corner_faces" = xmax ∪ ymax.
Mesh box() {
  Mesh m = make_box_mesh(BoxSpec{{10, 10, 1}, {0.1, 0.1, 1.0}, {0, 0, 0}, 2});
  NodeSet both{"corner_faces", {}};
  for (const char* g : {"xmax", "ymax"})
    for (int n : m.find_node_set(g)->nodes) both.nodes.push_back(n);
  std::sort(both.nodes.begin(), both.nodes.end());
  both.nodes.erase(std::unique(both.nodes.begin(), both.nodes.end()), both.nodes.end());
  m.node_sets.push_back(both);
  return m;
}

ContactConfig contact(const std::string& group, std::vector<std::array<double, 3>> mold) {
  ContactConfig c;
  c.group = group;
  c.mold = std::move(mold);
  return c;
}

/// Distance of point p from the line through a and b.
double distance_to_line(const std::array<double, 3>& a, const std::array<double, 3>& b, double px, double py) {
  const double ex = b[0] - a[0], ey = b[1] - a[1];
  return std::abs(ex * (py - a[1]) - ey * (px - a[0])) / std::hypot(ex, ey);
}

TEST(MoldPlacement, AMoldInsideTheStrandIsMeasured) {
  const Mesh m = box();
  // A straight wall 2 mm inside the x = 0.1 m face: all 11 nodes of xmax are 2 mm behind it.
  const MoldPlacement p = mold_placement(contact("xmax", {{0.098, -0.01, 0}, {0.098, 0.11, 0}}), m);
  EXPECT_EQ(p.nodes, 11);
  EXPECT_EQ(p.penetrating, 11);
  EXPECT_NEAR(p.deepest, 0.002, 1e-15);
  EXPECT_NEAR(p.nearest_gap, -0.002, 1e-15);
  // Touching (within the tolerance of a polyline chord), nothing behind it.
  const MoldPlacement q = mold_placement(contact("xmax", {{0.1, -0.01, 0}, {0.1, 0.11, 0}}), m);
  EXPECT_EQ(q.penetrating, 0);
  EXPECT_NEAR(q.nearest_gap, 0.0, 1e-15);
}

TEST(MoldPlacement, AdjustMovesEverySegmentOutByTheDeepestPenetration) {
  const Mesh m = box();
  // An L-shaped mold 2 mm inside both faces: the offset puts its corner on the strand's, (0.1, 0.1).
  const ContactConfig c = contact("corner_faces", {{0.098, -0.01, 0}, {0.098, 0.098, 0}, {-0.01, 0.098, 0}});
  const MoldPlacement p = mold_placement(c, m);
  EXPECT_EQ(p.penetrating, 21);
  EXPECT_NEAR(p.deepest, 0.002, 1e-15);
  const auto moved = offset_mold(c, m, p.deepest);
  const double expected[3][2] = {{0.1, -0.01}, {0.1, 0.1}, {-0.01, 0.1}};
  for (int j = 0; j < 3; ++j)
    for (int d = 0; d < 2; ++d) EXPECT_NEAR(moved[j][d], expected[j][d], 1e-15) << j << " " << d;
  // A polygon arc (a rounded mold corner, 1° chords, radius 4 mm about (0.056, 0.056) as in the billet deck)
  // offset by 1 mm: every chord line moves 1 mm farther from the centre, as the concentric arc would.
  ContactConfig arc;
  arc.group = "corner_faces";
  const double r = 0.004, cx = 0.056, cy = 0.056;
  for (int k = 0; k <= 90; ++k) {
    const double a = k * std::numbers::pi / 180.0 / 2.0;  // 0 … 45°, half-degree vertices
    arc.mold.push_back({cx + r * std::cos(a), cy + r * std::sin(a), 0});
  }
  const auto out = offset_mold(arc, m, 1e-3);
  for (std::size_t i = 0; i + 1 < arc.mold.size(); ++i)
    EXPECT_NEAR(distance_to_line(out[i], out[i + 1], cx, cy) - distance_to_line(arc.mold[i], arc.mold[i + 1], cx, cy),
                1e-3, 1e-12)
        << i;
}

TEST(MoldPlacement, TheCheckRefusesAdjustsOrWarns) {
  const Mesh m = box();
  Deck d;
  d.sources.file = "deck.toml";
  d.sources.given["contact[0].mold"] = SourceRef{"deck.toml", 12, 8, "contact[0].mold"};
  d.contacts.push_back(contact("corner_faces", {{0.098, -0.01, 0}, {0.098, 0.098, 0}, {-0.01, 0.098, 0}}));
  try {
    check_mold_placement(d, m);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("deck.toml:12:8: contact[0].mold: the strand starts inside this mold: 21 of the 21 nodes of "
                       "'corner_faces' are behind it, the deepest 2 mm"),
              std::string::npos)
        << msg;
  }
  d.contacts[0].adjust = true;
  EXPECT_TRUE(check_mold_placement(d, m).empty());
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_NE(d.notes[0].find("adjust = true moved this mold outward by 2 mm"), std::string::npos) << d.notes[0];
  EXPECT_NEAR(d.contacts[0].mold[1][0], 0.1, 1e-15);
  EXPECT_EQ(mold_placement(d.contacts[0], m).penetrating, 0);
  // A mold 30 mm away (a polyline typed in mm would be metres away): warned, not refused.
  d.contacts[0] = contact("xmax", {{0.13, -0.01, 0}, {0.13, 0.11, 0}});
  const auto w = check_mold_placement(d, m);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("the nearest node of 'xmax' is 30 mm from this mold at the start"), std::string::npos) << w[0];
}

}  // namespace
}  // namespace meniscus
