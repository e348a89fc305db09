// SPDX-License-Identifier: MIT
// A rigid mold wall in the x-y plane: a polyline whose vertices move by prescribed velocity (paper §4: mold
// taper and shape changes are imposed through the velocities of the mold surfaces, never as displacements,
// which gave acceleration spikes). In 3D the same polyline is read as a profile extruded along z.
//
// Motion of a vertex P with reference position P₀ (z = V_c t below the meniscus):
//   P(t) = c + (P₀ − c)(1 − τ V_c t) + ∫₀ᵗ v_rigid dt,     Ṗ = −τ V_c (P₀ − c) + v_rigid(t)
// with τ the linear taper (fraction of the width per metre) and c the taper centre. The translation integral is
// accumulated step by step with the mid-step velocity, as the solver integrates the strand's nodes.
//
// Signed gap of a point X: g = (X − Π(X)) · n, Π the closest point of the polyline and n the unit normal of the
// closest segment pointing to the strand side (g < 0: penetration). Near a convex vertex the normal is the
// direction from the vertex to X, so the gap is continuous around corners.
#pragma once
#include <array>
#include <vector>

#include "meniscus/core/table.hpp"

namespace meniscus {

struct MoldPoint {
  double gap = 0.0;                  ///< m, > 0 open, < 0 penetrating
  std::array<double, 2> normal{};    ///< unit, towards the strand
  std::array<double, 2> velocity{};  ///< mold velocity at the closest point, m/s
  double curvature = 0.0;  ///< 1/|x − v| where the normal turns with x (open, outside a convex vertex), else 0, 1/m
};

class MoldSurface {
 public:
  MoldSurface() = default;
  /// `side`: a point on the strand side of the polyline (orients the normals).
  MoldSurface(std::vector<std::array<double, 2>> vertices, Table1D velocity_x, Table1D velocity_y, double taper,
              double casting_speed, std::array<double, 2> taper_center, std::array<double, 2> side);

  /// Moves the mold to time t + dt (translation with the velocity at t + dt/2).
  void advance(double t, double dt);
  /// Sets the mold at time t exactly (integrates the translation tables from 0; used at start/restart).
  void set_time(double t);
  double time() const { return time_; }
  /// Translation accumulated step by step since t = 0, m (set_time recomputes it by quadrature instead).
  const std::array<double, 2>& translation() const { return translation_; }
  /// Restores a saved state exactly (restart): the time and the step-by-step translation.
  void restore(double time, std::array<double, 2> translation);

  MoldPoint closest(double x, double y) const;
  /// The same for the point X + u, with g = (X − a)·n + u·n summed in that order: the gap keeps the last bits of
  /// the displacement (a gap from X + u would only resolve the ulp of X).
  MoldPoint closest(double X, double Y, double ux, double uy) const;
  const std::vector<std::array<double, 2>>& vertices() const { return current_; }

 private:
  void update_vertices();

  std::vector<std::array<double, 2>> reference_, current_;
  Table1D vx_{0.0}, vy_{0.0};
  double rate_ = 0.0;  ///< τ V_c, 1/s
  std::array<double, 2> center_{}, translation_{};
  double sign_ = 1.0;  ///< +1: strand on the left of the walking direction
  double time_ = 0.0;
};

}  // namespace meniscus
