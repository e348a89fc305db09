// SPDX-License-Identifier: MIT
// Lagrangian-point march of the solidifying plate (see the header for the equations).
#include "lagrangian_plate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace meniscus::test {
namespace {

/// Root u of f(u) = Σ clamp(a_i + E' u, −Y_i, Y_i): monotone and piecewise linear, so a Newton step on the
/// current active set is exact once the set is right; bisection on the bracket guards against cycling.
double solve_zero_force(const std::vector<double>& a, const std::vector<double>& yield, std::size_t n,
                        double modulus, long& iterations) {
  double lo = 0.0, hi = 0.0, yield_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    lo = std::min(lo, (-yield[i] - a[i]) / modulus);
    hi = std::max(hi, (yield[i] - a[i]) / modulus);
    yield_sum += yield[i];
  }
  if (yield_sum == 0.0) return 0.0;  // only newborn points at T_m: every strain gives zero stress
  const double tolerance = 1e-14 * yield_sum;
  double u = 0.0;
  for (int iter = 0; iter < 200; ++iter) {
    ++iterations;
    double f = 0.0;
    std::size_t elastic = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double trial = a[i] + modulus * u;
      if (trial >= yield[i]) {
        f += yield[i];
      } else if (trial <= -yield[i]) {
        f -= yield[i];
      } else {
        f += trial;
        ++elastic;
      }
    }
    if (std::abs(f) <= tolerance) return u;
    (f > 0.0 ? hi : lo) = u;
    const double newton = elastic > 0 ? u - f / (modulus * static_cast<double>(elastic)) : 0.5 * (lo + hi);
    u = (newton > lo && newton < hi) ? newton : 0.5 * (lo + hi);
    if (hi - lo <= 1e-16 * std::max(std::abs(lo), std::abs(hi))) return u;
  }
  throw std::runtime_error("march_lagrangian_plate: zero-force iteration did not converge");
}

}  // namespace

LagrangianPlateResult march_lagrangian_plate(const WeinerBoley& reference, double end_time, int points,
                                             int substeps) {
  const WeinerBoleyParams& p = reference.params();
  const double modulus = p.youngs_modulus / (1.0 - p.poisson_ratio);
  const double shell = reference.front_position(end_time);
  const double dx = shell / points;
  const auto n_points = static_cast<std::size_t>(points);

  LagrangianPlateResult r;
  std::vector<double> birth(n_points), sigma(n_points, 0.0), temp(n_points, p.melting_temperature);
  std::vector<double> a(n_points), yield(n_points);
  r.x.resize(n_points);
  for (std::size_t i = 0; i < n_points; ++i) {
    r.x[i] = (static_cast<double>(i) + 0.5) * dx;
    // s(t_b) = x: the front passes the point at t_b = (x / s(1 s))² seconds.
    const double s1 = reference.front_position(1.0);
    birth[i] = (r.x[i] / s1) * (r.x[i] / s1);
  }

  double strain = 0.0;  // ε_n; its origin is arbitrary, only differences enter
  std::size_t born = 0;
  double t_prev = 0.0;
  for (std::size_t interval = 0; interval <= n_points; ++interval) {
    const double t_next = interval < n_points ? birth[interval] : end_time;
    for (int k = 1; k <= substeps; ++k) {
      const double t = t_prev + (t_next - t_prev) * k / substeps;
      // Points whose birth time is reached join stress-free at T_m with the current strain as reference.
      while (born < n_points && birth[born] <= t * (1.0 + 1e-14)) {
        sigma[born] = 0.0;
        temp[born] = p.melting_temperature;
        ++born;
      }
      for (std::size_t i = 0; i < born; ++i) {
        const double temperature = std::min(reference.temperature(r.x[i], t), p.melting_temperature);
        yield[i] = reference.yield_stress(temperature);
        a[i] = sigma[i] - modulus * p.expansion * (temperature - temp[i]);
        temp[i] = temperature;
      }
      const double du = solve_zero_force(a, yield, born, modulus, r.zero_force_iterations);
      for (std::size_t i = 0; i < born; ++i) sigma[i] = std::clamp(a[i] + modulus * du, -yield[i], yield[i]);
      strain += du;
      r.strain_history_time.push_back(t);
      r.strain_history.push_back(strain);
      ++r.steps;
    }
    t_prev = t_next;
  }
  r.stress = sigma;
  return r;
}

}  // namespace meniscus::test
