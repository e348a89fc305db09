// SPDX-License-Identifier: MIT
// Mold kinematics: the funnel, rectangle and profile sections against their defining equations. The surface at
// depth Z is the profile there (eq. 30 at the centreline, the tangent arcs elsewhere), the prescribed velocity is
// eq. 31 (V_c ∂P/∂Z at a fixed surface point), and the two agree: a fixed strand point's gap changes at −v·n, the
// rate at which the surface that the velocity moves approaches it.
#include <gtest/gtest.h>

#include <cmath>

#include "meniscus/contact/mold_profile.hpp"

namespace meniscus {
namespace {

constexpr double vc = 5.5 / 60.0;  // 5.5 m/min

FunnelMold funnel() { return FunnelMold{}; }  // the paper-like case of docs/funnel.md

TEST(FunnelMold, ShapeIsFlatThenTwoTangentArcsThenFlat) {
  const FunnelMold m = funnel();
  EXPECT_EQ(funnel_shape(m, 0.0), 1.0);
  EXPECT_EQ(funnel_shape(m, m.inner_flat), 1.0);
  EXPECT_NEAR(funnel_shape(m, m.inflection), 0.5, 1e-14) << "x2 is the mid-point of [x1, x3]";
  EXPECT_EQ(funnel_shape(m, m.outer_flat), 0.0);
  EXPECT_EQ(funnel_shape(m, 0.6), 0.0);
  // f and f' continuous at the break points: both sides, 1e-7 m away and extrapolated to the point, meet.
  for (double xb : {m.inner_flat, m.inflection, m.outer_flat}) {
    const double e = 1e-7;
    double sl = 0.0, sr = 0.0;
    const double fl = funnel_shape(m, xb - e, &sl), fr = funnel_shape(m, xb + e, &sr);
    EXPECT_NEAR(fl + e * sl, fr - e * sr, 1e-11) << "x = " << xb;
    EXPECT_NEAR(sl, sr, 1e-4) << "x = " << xb;  // f'' is at most ~1e3 /m²
  }
  // At the reference depth (the meniscus) the arcs are circles: centres (x1, d + C − R1) and (x3, d + R2).
  const double c = funnel_crown(m, m.reference_depth);
  const auto [r1, r2] = funnel_arc_radii(m);
  for (double x = m.inner_flat; x <= m.inflection; x += 0.01) {
    const double y = funnel_wide_face(m, x, m.reference_depth);
    EXPECT_NEAR(std::hypot(x - m.inner_flat, y - (m.narrow_face_thickness + c - r1)), r1, 1e-10);
  }
  for (double x = m.inflection; x <= m.outer_flat; x += 0.01) {
    const double y = funnel_wide_face(m, x, m.reference_depth);
    EXPECT_NEAR(std::hypot(x - m.outer_flat, y - (m.narrow_face_thickness + r2)), r2, 1e-10);
  }
  // The slopes meet at tan θ with tan(θ/2) = C/(x3 − x1).
  double s = 0.0;
  funnel_shape(m, m.inflection, &s);
  EXPECT_NEAR(-c * s, std::tan(2.0 * std::atan(c / (m.outer_flat - m.inner_flat))), 1e-12);
}

TEST(FunnelMold, CentrelineFollowsEquation30AndMovesWithEquation31) {
  const FunnelMold m = funnel();
  const double d_clt = m.narrow_face_thickness + m.crown;
  for (double z : {0.0, 0.1, 0.3, 0.56, 0.849}) {
    // eq. 30: y(Z) = d_NF + (d_CLT − d_NF)(1 − Z/L_f).
    EXPECT_NEAR(funnel_wide_face(m, 0.0, z), m.narrow_face_thickness + (d_clt - m.narrow_face_thickness) *
                                                                          (1.0 - z / m.funnel_length), 1e-15);
    // eq. 31: v_y = V_c (d_CLT − d_NF)/L_f towards the strand, for a point on the centre flat.
    const MoldPoint p = mold_point(m, 0.05, funnel_wide_face(m, 0.05, z) - 1e-3, 0.0, 0.0, z, vc);
    EXPECT_NEAR(p.velocity[1], -vc * (d_clt - m.narrow_face_thickness) / m.funnel_length, 1e-15);
    EXPECT_EQ(p.velocity[0], 0.0);
    EXPECT_NEAR(p.gap, 1e-3, 1e-15);
  }
  // Below the funnel the crown has gone and the wide face stops.
  EXPECT_EQ(funnel_crown(m, 0.9), 0.0);
  EXPECT_EQ(mold_point(m, 0.05, 0.04, 0.0, 0.0, 0.9, vc).velocity[1], 0.0);
  // The narrow face: x_n = w (1 − τ Z), moving with −V_c τ w.
  const MoldPoint n = mold_point(m, 0.64, 0.02, 0.0, 0.0, 0.3, vc);
  EXPECT_NEAR(n.gap, m.half_width * (1.0 - m.taper * 0.3) - 0.64, 1e-15);
  EXPECT_EQ(n.normal[0], -1.0);
  EXPECT_NEAR(n.velocity[0], -vc * m.taper * m.half_width, 1e-15);
}

TEST(FunnelMold, GapIsTheDistanceAlongTheNormalOnTheCurvedFace) {
  const FunnelMold m = funnel();
  const double z = 0.25;
  for (double x : {0.1, 0.2, 0.3025, 0.35, 0.45, 0.5}) {
    double s = 0.0;
    const double y = funnel_wide_face(m, x, z);
    funnel_shape(m, x, &s);
    const double slope = funnel_crown(m, z) * s;
    const double len = std::hypot(1.0, slope);
    const double nx = slope / len, ny = -1.0 / len;  // towards the strand
    for (double delta : {-2e-4, 0.0, 1e-4, 2e-3}) {
      const MoldPoint p = mold_point(m, x + delta * nx, y + delta * ny, 0.0, 0.0, z, vc);
      EXPECT_NEAR(p.gap, delta, 1e-12) << "x = " << x << ", offset " << delta;
      EXPECT_NEAR(p.normal[0], nx, 1e-9);
      EXPECT_NEAR(p.normal[1], ny, 1e-9);
    }
  }
}

TEST(FunnelMold, PrescribedVelocityMovesTheSurfaceOfTheNextDepth) {
  // A fixed strand point: its gap at depth Z(t) = Z_m + V_c t changes at dg/dt = −v·n (central differences), on the
  // flat, the arcs, the outer flat and the narrow face, and the surface reached by integrating v is the profile.
  const FunnelMold m = funnel();
  const double h = 1e-3;  // s
  for (const auto& [x, y] : {std::array<double, 2>{0.05, 0.065}, {0.2, 0.062}, {0.33, 0.05}, {0.42, 0.046},
                             {0.55, 0.044}, {0.64, 0.02}}) {
    for (double t : {0.5, 2.0, 4.8}) {
      const double z = m.reference_depth + vc * t;
      const MoldPoint p = mold_point(m, x, y, 0.0, 0.0, z, vc);
      const double dg = (mold_point(m, x, y, 0.0, 0.0, z + vc * h, vc).gap -
                         mold_point(m, x, y, 0.0, 0.0, z - vc * h, vc).gap) / (2.0 * h);
      const double vn = p.velocity[0] * p.normal[0] + p.velocity[1] * p.normal[1];
      EXPECT_NEAR(dg, -vn, 1e-9 + 1e-6 * std::abs(vn)) << "(" << x << ", " << y << ") at t = " << t;
    }
  }
  // Integrating the velocity of a wide-face point (midpoint rule, 5 s) lands on the profile at the final depth.
  const double x = 0.3;
  double y = funnel_wide_face(m, x, m.reference_depth);
  const int n = 500;
  for (int k = 0; k < n; ++k) {
    const double zm = m.reference_depth + vc * (k + 0.5) * 5.0 / n;
    // The velocity of the surface point above x, at the mid-step depth.
    y += 5.0 / n * mold_point(m, x, funnel_wide_face(m, x, zm), 0.0, 0.0, zm, vc).velocity[1];
  }
  EXPECT_NEAR(y, funnel_wide_face(m, x, m.reference_depth + vc * 5.0), 1e-12);
}

TEST(FunnelMold, CornerTakesTheCloserFace) {
  const FunnelMold m = funnel();
  const double xn = funnel_narrow_face(m, 0.1);
  const MoldPoint a = mold_point(m, xn - 1e-3, m.narrow_face_thickness - 3e-3, 0.0, 0.0, 0.1, vc);
  EXPECT_NEAR(a.gap, 1e-3, 1e-15);
  EXPECT_EQ(a.normal[0], -1.0);
  const MoldPoint b = mold_point(m, xn - 3e-3, m.narrow_face_thickness - 1e-3, 0.0, 0.0, 0.1, vc);
  EXPECT_NEAR(b.gap, 1e-3, 1e-15);
  EXPECT_EQ(b.normal[1], -1.0);
}

TEST(RectangleMold, FacesCornerArcAndTheTaperVelocity) {
  const RectangleMold m{0.06, 0.05, 0.004, 0.01};
  const double z = 0.5, s = 1.0 - 0.01 * z;
  EXPECT_NEAR(mold_point(m, 0.0, 0.04, 0.0, 0.0, z, vc).gap, 0.05 * s - 0.04, 1e-15);
  EXPECT_NEAR(mold_point(m, -0.055, 0.0, 0.0, 0.0, z, vc).gap, 0.06 * s - 0.055, 1e-15);
  EXPECT_EQ(mold_point(m, -0.055, 0.0, 0.0, 0.0, z, vc).normal[0], 1.0);
  // In the corner the gap is r − |p − c| with the arc centre c = (a_x − r, a_y − r), all scaled by s.
  const double cx = (0.06 - 0.004) * s, cy = (0.05 - 0.004) * s;
  const MoldPoint c = mold_point(m, cx + 0.002, cy + 0.001, 0.0, 0.0, z, vc);
  EXPECT_NEAR(c.gap, 0.004 * s - std::hypot(0.002, 0.001), 1e-15);
  // A wall point moves with −V_c τ P / s (the homothety about the axis), and dg/dt = −v·n.
  const double h = 1e-3;
  for (const auto& [x, y] : {std::array<double, 2>{0.01, 0.045}, {0.058, 0.02}, {0.0575, 0.0475}}) {
    const MoldPoint p = mold_point(m, x, y, 0.0, 0.0, z, vc);
    const double dg = (mold_point(m, x, y, 0.0, 0.0, z + vc * h, vc).gap -
                       mold_point(m, x, y, 0.0, 0.0, z - vc * h, vc).gap) / (2.0 * h);
    EXPECT_NEAR(dg, -(p.velocity[0] * p.normal[0] + p.velocity[1] * p.normal[1]), 1e-12);
  }
}

TEST(ProfileMold, InterpolatesBetweenDepthsAndMovesWithTheirSlope) {
  // A wall x = 0.1 at Z = 0 moving to x = 0.09 at Z = 1: v_x = −0.01 V_c; held beyond the last depth.
  ProfileMold m;
  m.depths = {0.0, 1.0};
  m.points = {{{0.1, -1.0}, {0.1, 1.0}}, {{0.09, -1.0}, {0.09, 1.0}}};
  const double side = profile_side(m, {0.0, 0.0});
  const MoldPoint p = mold_point(m, 0.05, 0.0, 0.0, 0.0, 0.4, vc, side);
  EXPECT_NEAR(p.gap, 0.096 - 0.05, 1e-15);
  EXPECT_NEAR(p.normal[0], -1.0, 1e-15);
  EXPECT_NEAR(p.velocity[0], -0.01 * vc, 1e-15);
  EXPECT_NEAR(mold_point(m, 0.05, 0.0, 0.0, 0.0, 2.0, vc, side).gap, 0.04, 1e-15);
  EXPECT_EQ(mold_point(m, 0.05, 0.0, 0.0, 0.0, 2.0, vc, side).velocity[0], 0.0);
  EXPECT_NEAR(profile_at(m, 0.5)[1][0], 0.095, 1e-15);
}

}  // namespace
}  // namespace meniscus
