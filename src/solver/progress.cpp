// SPDX-License-Identifier: MIT
// Remaining steps of a run (see progress.hpp): the integral of 1/Δt over the rest of the schedule, exact on each
// linear piece of the target_dt table, ∫ ds / (a + b s) = ln(Δt₁/Δt₀) (s₁ − s₀)/(Δt₁ − Δt₀).
#include "meniscus/solver/progress.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace meniscus {
namespace {

double steps_on_piece(double s0, double s1, double dt0, double dt1) {
  if (s1 <= s0) return 0.0;
  if (std::abs(dt1 - dt0) <= 1e-12 * std::max(dt0, dt1)) return (s1 - s0) / dt0;
  return std::log(dt1 / dt0) * (s1 - s0) / (dt1 - dt0);
}

}  // namespace

double remaining_steps(const TimeControl& tc, double t, double end, double dt_now) {
  if (end <= t) return 0.0;
  if (!tc.mass_scaling() || tc.target_dt.is_constant()) {
    const double dt = tc.mass_scaling() && !tc.auto_step ? tc.target_dt(t) : dt_now;
    return dt > 0.0 ? (end - t) / dt : 0.0;
  }
  // Break points of the schedule inside (t, end), then the exact integral on every linear piece.
  std::vector<double> s{t};
  for (double x : tc.target_dt.x())
    if (x > t && x < end) s.push_back(x);
  s.push_back(end);
  double n = 0.0;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) n += steps_on_piece(s[i], s[i + 1], tc.target_dt(s[i]), tc.target_dt(s[i + 1]));
  return n;
}

}  // namespace meniscus
