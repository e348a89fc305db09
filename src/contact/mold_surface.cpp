// SPDX-License-Identifier: MIT
#include "meniscus/contact/mold_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace meniscus {
namespace {

struct Projection {
  double distance2 = std::numeric_limits<double>::infinity();
  double s = 0.0;  ///< 0..1 along the segment
  int segment = -1;
};

}  // namespace

MoldSurface::MoldSurface(std::vector<std::array<double, 2>> vertices, Table1D velocity_x, Table1D velocity_y,
                         double taper, double casting_speed, std::array<double, 2> taper_center,
                         std::array<double, 2> side)
    : reference_(std::move(vertices)), vx_(std::move(velocity_x)), vy_(std::move(velocity_y)),
      rate_(taper * casting_speed), center_(taper_center) {
  if (reference_.size() < 2) throw std::invalid_argument("a mold polyline needs at least two vertices");
  current_ = reference_;
  // Orientation: the strand-side point must lie on the side of the normal (left normal when sign_ = +1).
  sign_ = 1.0;
  const MoldPoint p = closest(side[0], side[1]);
  sign_ = p.gap < 0.0 ? -1.0 : 1.0;
}

void MoldSurface::update_vertices() {
  const double shrink = 1.0 - rate_ * time_;
  for (std::size_t i = 0; i < reference_.size(); ++i)
    for (int d = 0; d < 2; ++d)
      current_[i][d] = center_[d] + (reference_[i][d] - center_[d]) * shrink + translation_[d];
}

void MoldSurface::advance(double t, double dt) {
  const double tm = t + 0.5 * dt;
  translation_[0] += dt * vx_(tm);
  translation_[1] += dt * vy_(tm);
  time_ = t + dt;
  update_vertices();
}

void MoldSurface::set_time(double t) {
  // Midpoint rule on a fine grid: exact for the piecewise-linear tables up to their kinks.
  translation_ = {0.0, 0.0};
  const int n = 1000;
  for (int k = 0; k < n; ++k) {
    const double tm = (k + 0.5) * t / n;
    translation_[0] += t / n * vx_(tm);
    translation_[1] += t / n * vy_(tm);
  }
  time_ = t;
  update_vertices();
}

void MoldSurface::restore(double t, std::array<double, 2> translation) {
  translation_ = translation;
  time_ = t;
  update_vertices();
}

MoldPoint MoldSurface::closest(double x, double y) const { return closest(x, y, 0.0, 0.0); }

MoldPoint MoldSurface::closest(double X, double Y, double ux, double uy) const {
  const double x = X + ux, y = Y + uy;
  Projection best;
  for (std::size_t i = 0; i + 1 < current_.size(); ++i) {
    const auto& a = current_[i];
    const auto& b = current_[i + 1];
    const double ex = b[0] - a[0], ey = b[1] - a[1];
    const double len2 = ex * ex + ey * ey;
    double s = len2 > 0.0 ? ((x - a[0]) * ex + (y - a[1]) * ey) / len2 : 0.0;
    s = std::clamp(s, 0.0, 1.0);
    const double px = a[0] + s * ex - x, py = a[1] + s * ey - y;
    const double d2 = px * px + py * py;
    if (d2 < best.distance2) best = {d2, s, static_cast<int>(i)};
  }
  const auto& a = current_[best.segment];
  const auto& b = current_[best.segment + 1];
  const double ex = b[0] - a[0], ey = b[1] - a[1];
  const double len = std::hypot(ex, ey);
  // Segment normal (left of the walking direction, flipped to the strand side).
  double nx = -sign_ * ey / len, ny = sign_ * ex / len;
  const double cx = a[0] + best.s * ex, cy = a[1] + best.s * ey;
  // g = (x − a)·n (e ⟂ n), with the reference part and the displacement part kept apart: X + u rounds to the ulp
  // of X (7e-18 m at 60 mm), which a 1e11 N/m² penalty turns into forces far above the round-off of u itself.
  double gap = (nx * (X - a[0]) + ny * (Y - a[1])) + (nx * ux + ny * uy);
  const bool at_vertex = (best.s <= 0.0 && best.segment > 0) ||
                         (best.s >= 1.0 && best.segment + 2 < static_cast<int>(current_.size()));
  const double dist = std::sqrt(best.distance2);
  double curvature = 0.0;
  if (at_vertex && dist > 1e-14) {
    // Closest to an interior vertex: outside a convex corner the normal turns with the position.
    if (gap > 0.0) {
      nx = (x - cx) / dist, ny = (y - cy) / dist;
      gap = dist;
      curvature = 1.0 / dist;
    }
  }
  MoldPoint p;
  p.curvature = curvature;
  p.gap = gap;
  p.normal = {nx, ny};
  // Velocity of the material point of the mold at (cx, cy): taper shrink rate plus translation.
  const double shrink = 1.0 - rate_ * time_;
  const double k = shrink != 0.0 ? -rate_ / shrink : 0.0;
  const double tm = time_;
  p.velocity = {k * (cx - center_[0] - translation_[0]) + vx_(tm), k * (cy - center_[1] - translation_[1]) + vy_(tm)};
  return p;
}

}  // namespace meniscus
