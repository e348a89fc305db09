// SPDX-License-Identifier: MIT
#include "meniscus/contact/mold_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "polyline.hpp"

namespace meniscus {
namespace {

/// The crown whose arcs are circles: the one at the reference depth, or C0 when that is zero.
double reference_crown(const FunnelMold& m) {
  const double c = funnel_crown(m, m.reference_depth);
  return c > 0.0 ? c : m.crown;
}

/// tan(θ/2) = C_r/(x3 − x1): the tangent angle θ where the two arcs meet.
double meeting_angle(const FunnelMold& m) { return 2.0 * std::atan(reference_crown(m) / (m.outer_flat - m.inner_flat)); }

struct Graph {
  double y, slope, curvature;  ///< y_w, ∂y_w/∂x, ∂²y_w/∂x² at one x
};

Graph wide_face(const FunnelMold& m, double x, double crown) {
  double fs = 0.0, fc = 0.0;
  const double f = funnel_shape(m, x, &fs, &fc);
  return {m.narrow_face_thickness + crown * f, crown * fs, crown * fc};
}

}  // namespace

double funnel_crown(const FunnelMold& m, double depth) {
  return m.crown * std::max(0.0, 1.0 - depth / m.funnel_length);
}

std::array<double, 2> funnel_arc_radii(const FunnelMold& m) {
  if (!(m.crown > 0.0)) return {0.0, 0.0};
  const double s = std::sin(meeting_angle(m));
  return {(m.inflection - m.inner_flat) / s, (m.outer_flat - m.inflection) / s};
}

double funnel_shape(const FunnelMold& m, double x, double* slope, double* curvature) {
  // f is even in x (x = 0 is the mirror plane): evaluate at |x| and turn the slope's sign back.
  const double sx = x < 0.0 ? -1.0 : 1.0;
  const double ax = std::abs(x);
  double f = 0.0, fs = 0.0, fc = 0.0;
  const double cr = reference_crown(m);
  if (cr > 0.0 && ax < m.outer_flat) {
    if (ax <= m.inner_flat) {
      f = 1.0;
    } else {
      const auto [r1, r2] = funnel_arc_radii(m);
      if (ax <= m.inflection) {
        // Concave arc: centre (x1, C_r − R1) above d_NF, height C_r − R1 + √(R1² − (x − x1)²).
        const double u = ax - m.inner_flat, w = std::sqrt(r1 * r1 - u * u);
        f = (cr - r1 + w) / cr;
        fs = -u / (cr * w);
        fc = -r1 * r1 / (cr * w * w * w);
      } else {
        // Convex arc: centre (x3, R2), height R2 − √(R2² − (x3 − x)²).
        const double u = m.outer_flat - ax, w = std::sqrt(r2 * r2 - u * u);
        f = (r2 - w) / cr;
        fs = -u / (cr * w);
        fc = r2 * r2 / (cr * w * w * w);
      }
    }
  }
  if (slope) *slope = sx * fs;
  if (curvature) *curvature = fc;
  return f;
}

double funnel_wide_face(const FunnelMold& m, double x, double depth) {
  return m.narrow_face_thickness + funnel_crown(m, depth) * funnel_shape(m, x);
}

double funnel_narrow_face(const FunnelMold& m, double depth) { return m.half_width * (1.0 - m.taper * depth); }

MoldPoint mold_point(const FunnelMold& m, double X, double Y, double ux, double uy, double depth, double vc) {
  const double x = X + ux, y = Y + uy;
  const double crown = funnel_crown(m, depth);
  const double dcrown = depth < m.funnel_length ? -m.crown / m.funnel_length : 0.0;  // ∂C/∂Z
  // Wide face: the foot point ξ of (x, y) on the graph y_w, by Newton on (ξ − x) + (y_w(ξ) − y) y_w'(ξ) = 0
  // (the gaps are mm, the radii over a metre: two or three iterations).
  double xi = x;
  Graph g = wide_face(m, xi, crown);
  for (int it = 0; it < 8; ++it) {
    const double phi = (xi - x) + (g.y - y) * g.slope;
    const double dphi = 1.0 + g.slope * g.slope + (g.y - y) * g.curvature;
    const double step = phi / dphi;
    xi -= step;
    g = wide_face(m, xi, crown);
    if (std::abs(step) < 1e-12) break;  // m: the gap errs by step² × curvature
  }
  const double len = std::sqrt(1.0 + g.slope * g.slope);
  const double nx = g.slope / len, ny = -1.0 / len;  // towards the strand (−y), normal to (1, y_w')
  MoldPoint wide;
  wide.gap = (nx * (X - xi) + ny * (Y - g.y)) + (nx * ux + ny * uy);
  wide.normal = {nx, ny};
  wide.velocity = {0.0, vc * dcrown * funnel_shape(m, xi)};
  // Narrow face x = x_n(Z), strand at x < x_n.
  MoldPoint narrow;
  narrow.gap = (funnel_narrow_face(m, depth) - X) - ux;
  narrow.normal = {-1.0, 0.0};
  narrow.velocity = {-vc * m.taper * m.half_width, 0.0};
  return narrow.gap < wide.gap ? narrow : wide;
}

MoldPoint mold_point(const RectangleMold& m, double X, double Y, double ux, double uy, double depth, double vc) {
  // Work in the first quadrant (|x|, |y|) and mirror the normal and velocity back.
  const double sx = X + ux < 0.0 ? -1.0 : 1.0, sy = Y + uy < 0.0 ? -1.0 : 1.0;
  X *= sx, ux *= sx, Y *= sy, uy *= sy;
  const double s = rectangle_scale(m, depth);
  const double ax = m.half_width_x * s, ay = m.half_width_y * s, r = m.corner_radius * s;
  const double x = X + ux, y = Y + uy;
  MoldPoint p;
  double wx, wy;  // the wall point
  if (r > 0.0 && x > ax - r && y > ay - r) {
    // Corner arc, centre c: g = r − |p − c|, n = −(p − c)/|p − c|.
    const double cx = ax - r, cy = ay - r;
    const double d = std::hypot(x - cx, y - cy);
    const double nx = d > 0.0 ? -(x - cx) / d : -std::numbers::sqrt2 / 2.0, ny = d > 0.0 ? -(y - cy) / d : -std::numbers::sqrt2 / 2.0;
    p.gap = (nx * (X - cx) + ny * (Y - cy) + r) + (nx * ux + ny * uy);
    p.normal = {nx, ny};
    wx = cx - r * nx, wy = cy - r * ny;
  } else if (ax - x <= ay - y) {
    p.gap = (ax - X) - ux;
    p.normal = {-1.0, 0.0};
    wx = ax, wy = y;
  } else {
    p.gap = (ay - Y) - uy;
    p.normal = {0.0, -1.0};
    wx = x, wy = ay;
  }
  // The section shrinks about the axis: a wall point P = s P₀ moves with V_c ds/dZ P₀ = −V_c τ P / s.
  const double k = s != 0.0 ? -vc * m.taper / s : 0.0;
  p.velocity = {sx * k * wx, sy * k * wy};
  p.normal[0] *= sx, p.normal[1] *= sy;
  return p;
}

namespace {

/// Which two depths bracket Z, the weight of the second and ∂w/∂Z (0 outside the range: the profile is held).
struct Bracket {
  std::size_t k = 0;
  double w = 0.0, dw = 0.0;
};

Bracket bracket(const ProfileMold& m, double depth) {
  const std::vector<double>& z = m.depths;
  if (z.size() < 2 || depth <= z.front()) return {0, 0.0, 0.0};
  if (depth >= z.back()) return {z.size() - 2, 1.0, 0.0};
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(z.begin(), z.end(), depth) - z.begin()) - 1;
  const double h = z[k + 1] - z[k];
  return {k, (depth - z[k]) / h, 1.0 / h};
}

}  // namespace

std::vector<std::array<double, 2>> profile_at(const ProfileMold& m, double depth) {
  const Bracket b = bracket(m, depth);
  const auto& p = m.points[b.k];
  const auto& q = m.points.size() > 1 ? m.points[b.k + 1] : p;
  std::vector<std::array<double, 2>> out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < 2; ++d) out[i][d] = p[i][d] + b.w * (q[i][d] - p[i][d]);
  return out;
}

double profile_side(const ProfileMold& m, std::array<double, 2> strand) {
  const auto& v = m.points.front();
  const auto vertex = [&v](int i) { return v[static_cast<std::size_t>(i)]; };
  const auto foot = contact_detail::closest_on_polyline(static_cast<int>(v.size()), vertex, 1.0, strand[0], strand[1],
                                                        0.0, 0.0);
  return foot.gap < 0.0 ? -1.0 : 1.0;
}

MoldPoint mold_point(const ProfileMold& m, double X, double Y, double ux, double uy, double depth, double vc,
                     double side) {
  // The vertices at depth Z are formed on the fly (no storage: in 3D every node has its own depth).
  const Bracket b = bracket(m, depth);
  const auto& p = m.points[b.k];
  const auto& q = m.points.size() > 1 ? m.points[b.k + 1] : p;
  const auto vertex = [&](int i) {
    const auto& a = p[static_cast<std::size_t>(i)];
    const auto& c = q[static_cast<std::size_t>(i)];
    return std::array<double, 2>{a[0] + b.w * (c[0] - a[0]), a[1] + b.w * (c[1] - a[1])};
  };
  const auto foot = contact_detail::closest_on_polyline(static_cast<int>(p.size()), vertex, side, X, Y, ux, uy);
  MoldPoint out;
  out.gap = foot.gap;
  out.normal = foot.normal;
  out.curvature = foot.curvature;
  // Vertex velocities V_c (P^{k+1} − P^k) ∂w/∂Z, interpolated along the closest segment.
  const std::size_t i = static_cast<std::size_t>(foot.segment);
  for (int d = 0; d < 2; ++d) {
    const double va = (q[i][d] - p[i][d]) * b.dw * vc, vb = (q[i + 1][d] - p[i + 1][d]) * b.dw * vc;
    out.velocity[d] = va + foot.s * (vb - va);
  }
  return out;
}

}  // namespace meniscus
