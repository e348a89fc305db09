// SPDX-License-Identifier: MIT
// The signed gap of a point to a polyline (private to meniscus_contact): the closest segment, its normal turned
// to the strand side, and near a convex vertex the direction from the vertex, so that the gap is continuous
// around corners. Shared by the plain polyline (mold_surface.cpp) and the depth-interpolated profiles
// (mold_profile.cpp); `vertex(i)` returns vertex i as std::array<double, 2>.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace meniscus::contact_detail {

struct PolylineFoot {
  double gap = 0.0;
  std::array<double, 2> normal{};
  int segment = 0;  ///< the closest segment
  double s = 0.0;   ///< 0..1 along it
  double curvature = 0.0;  ///< 1/|x − v| where the normal turns with x (open, outside a convex vertex), else 0
};

/// `sign`: +1 when the strand lies on the left of the walking direction. The gap is (X − a)·n + u·n, the
/// reference part and the displacement part summed apart: X + u rounds to the ulp of X (7e-18 m at 60 mm), which
/// a 1e11 N/m² penalty turns into forces far above the round-off of u itself.
template <class Vertex>
PolylineFoot closest_on_polyline(int count, const Vertex& vertex, double sign, double X, double Y, double ux,
                                 double uy) {
  const double x = X + ux, y = Y + uy;
  double best_d2 = std::numeric_limits<double>::infinity(), best_s = 0.0;
  int best = -1;
  for (int i = 0; i + 1 < count; ++i) {
    const std::array<double, 2> a = vertex(i), b = vertex(i + 1);
    const double ex = b[0] - a[0], ey = b[1] - a[1];
    const double len2 = ex * ex + ey * ey;
    double s = len2 > 0.0 ? ((x - a[0]) * ex + (y - a[1]) * ey) / len2 : 0.0;
    s = std::clamp(s, 0.0, 1.0);
    const double px = a[0] + s * ex - x, py = a[1] + s * ey - y;
    const double d2 = px * px + py * py;
    if (d2 < best_d2) best_d2 = d2, best_s = s, best = i;
  }
  const std::array<double, 2> a = vertex(best), b = vertex(best + 1);
  const double ex = b[0] - a[0], ey = b[1] - a[1];
  const double len = std::hypot(ex, ey);
  // Segment normal (left of the walking direction, flipped to the strand side).
  double nx = -sign * ey / len, ny = sign * ex / len;
  const double cx = a[0] + best_s * ex, cy = a[1] + best_s * ey;
  double gap = (nx * (X - a[0]) + ny * (Y - a[1])) + (nx * ux + ny * uy);
  const bool at_vertex = (best_s <= 0.0 && best > 0) || (best_s >= 1.0 && best + 2 < count);
  const double dist = std::sqrt(best_d2);
  double curvature = 0.0;
  if (at_vertex && dist > 1e-14 && gap > 0.0) {
    // Closest to an interior vertex: outside a convex corner the normal turns with the position.
    nx = (x - cx) / dist, ny = (y - cy) / dist;
    gap = dist;
    curvature = 1.0 / dist;
  }
  return {gap, {nx, ny}, best, best_s, curvature};
}

}  // namespace meniscus::contact_detail
