// SPDX-License-Identifier: MIT
#include "meniscus/contact/mold_surface.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "polyline.hpp"

namespace meniscus {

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
  const auto vertex = [this](int i) { return current_[static_cast<std::size_t>(i)]; };
  const contact_detail::PolylineFoot foot = contact_detail::closest_on_polyline(
      static_cast<int>(current_.size()), vertex, sign_, X, Y, ux, uy);
  const auto& a = current_[foot.segment];
  const auto& b = current_[foot.segment + 1];
  const double cx = a[0] + foot.s * (b[0] - a[0]), cy = a[1] + foot.s * (b[1] - a[1]);
  MoldPoint p;
  p.gap = foot.gap;
  p.normal = foot.normal;
  p.curvature = foot.curvature;
  // Velocity of the material point of the mold at (cx, cy): taper shrink rate plus translation.
  const double shrink = 1.0 - rate_ * time_;
  const double k = shrink != 0.0 ? -rate_ / shrink : 0.0;
  const double tm = time_;
  p.velocity = {k * (cx - center_[0] - translation_[0]) + vx_(tm), k * (cy - center_[1] - translation_[1]) + vy_(tm)};
  return p;
}

}  // namespace meniscus
