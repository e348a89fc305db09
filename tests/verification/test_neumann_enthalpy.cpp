// SPDX-License-Identifier: MIT
// The Neumann temperature of the Weiner–Boley reference against an independent explicit enthalpy finite-difference
// solution of the same 1-D Stefan problem,
//   ρ ∂H/∂t = k ∂²T/∂x²,  H(T) = c_p T (T < T_m),  c_p T_m + L f_l (T = T_m),  c_p T + L (T > T_m),
// with T(0, t) = T_s and an insulated back face. A 60 mm domain stands in for the semi-infinite body; a 30 mm one
// is the FE plate, and the difference between the two measures the finite-thickness effect at 21 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "meniscus/verification/weiner_boley.hpp"

namespace meniscus {
namespace {

struct EnthalpySlab {
  double dx = 0.0;                  ///< node spacing, m
  std::vector<double> temperature;  ///< °C at x_j = j dx
  double solid_thickness = 0.0;     ///< ∫ (1 − f_l) dx, m
};

EnthalpySlab solve_enthalpy_slab(const WeinerBoleyParams& p, double depth, int cells, double end_time) {
  const double cp = p.specific_heat, latent = p.latent_heat, tm = p.melting_temperature;
  const double kappa = p.conductivity / (p.density * cp);
  const double dx = depth / cells;
  const long steps = static_cast<long>(std::ceil(end_time / (0.25 * dx * dx / kappa)));
  const double dt = end_time / static_cast<double>(steps);
  const double r = p.conductivity * dt / (p.density * dx * dx);  // J/kg per K of Laplacian
  const auto n = static_cast<std::size_t>(cells) + 1;
  auto enthalpy_of = [&](double T) { return T < tm ? cp * T : cp * T + latent; };
  auto temperature_of = [&](double H) {
    if (H <= cp * tm) return H / cp;
    if (H >= cp * tm + latent) return (H - latent) / cp;
    return tm;
  };
  std::vector<double> H(n, enthalpy_of(p.initial_temperature)), T(n, p.initial_temperature), dH(n);
  T[0] = p.surface_temperature;
  for (long s = 0; s < steps; ++s) {
    for (std::size_t j = 1; j + 1 < n; ++j) dH[j] = r * (T[j + 1] - 2 * T[j] + T[j - 1]);
    dH[n - 1] = r * 2 * (T[n - 2] - T[n - 1]);  // insulated: mirror node, half cell
    for (std::size_t j = 1; j < n; ++j) {
      H[j] += dH[j];
      T[j] = temperature_of(H[j]);
    }
  }
  EnthalpySlab slab;
  slab.dx = dx;
  slab.temperature = T;
  slab.solid_thickness = 0.5 * dx;  // node 0 is held at T_s
  for (std::size_t j = 1; j < n; ++j) {
    const double liquid = std::clamp((H[j] - cp * tm) / latent, 0.0, 1.0);
    slab.solid_thickness += (1.0 - liquid) * (j + 1 < n ? dx : 0.5 * dx);
  }
  return slab;
}

/// max |T_fd − T_ref| in the bulk (x ≤ 0.6 s or x ≥ 1.2 s, where the FD error is smooth and second order) and over
/// the whole domain (dominated by the sharp-front enthalpy method's staircase in the last few cells behind the front).
std::pair<double, double> temperature_errors(const WeinerBoley& wb, const EnthalpySlab& slab, double t) {
  double away = 0.0, all = 0.0;
  const double s = wb.front_position(t);
  for (std::size_t j = 0; j < slab.temperature.size(); ++j) {
    const double x = slab.dx * static_cast<double>(j);
    const double e = std::abs(slab.temperature[j] - wb.temperature(x, t));
    all = std::max(all, e);
    if (x <= 0.6 * s || x >= 1.2 * s) away = std::max(away, e);
  }
  return {away, all};
}

TEST(NeumannEnthalpy, FiniteDifferenceConvergesToNeumannSolution) {
  const WeinerBoley wb;
  const double t = 21.0;
  const auto coarse = solve_enthalpy_slab(wb.params(), 0.060, 300, t);
  const auto fine = solve_enthalpy_slab(wb.params(), 0.060, 600, t);
  const auto [c_away, c_all] = temperature_errors(wb, coarse, t);
  const auto [f_away, f_all] = temperature_errors(wb, fine, t);
  const double s = wb.front_position(t);
  std::printf("[ info ] enthalpy FD vs Neumann at 21 s: |dT| bulk %.3e / %.3e K, everywhere %.3e / %.3e K,"
              " front %.3e / %.3e m (dx = 0.2 / 0.1 mm)\n",
              c_away, f_away, c_all, f_all, coarse.solid_thickness - s, fine.solid_thickness - s);
  // 0.1 mm cells: the front within a small fraction of a cell; bulk temperatures converge at second order
  // (ratio 1/4 per halving) to within 1e-5 of the 495 K range; the staircase behind the front stays below 1 K.
  EXPECT_LT(std::abs(fine.solid_thickness - s), 0.1 * fine.dx);
  EXPECT_LT(f_away, 5e-3);
  EXPECT_LT(f_away, 0.35 * c_away);
  EXPECT_LT(f_all, 1.0);
}

TEST(NeumannEnthalpy, ThirtyMillimetrePlateMatchesSemiInfiniteBodyAt21s) {
  // Same discretisation for both, so the difference is the finite-thickness effect alone.
  const WeinerBoley wb;
  const double t = 21.0;
  const auto plate = solve_enthalpy_slab(wb.params(), 0.030, 300, t);
  const auto deep = solve_enthalpy_slab(wb.params(), 0.060, 600, t);
  double solid_shift = 0.0, all_shift = 0.0;
  for (std::size_t j = 0; j < plate.temperature.size(); ++j) {
    const double d = std::abs(plate.temperature[j] - deep.temperature[j]);
    all_shift = std::max(all_shift, d);
    if (plate.dx * static_cast<double>(j) < wb.front_position(t)) solid_shift = std::max(solid_shift, d);
  }
  const double front_shift = plate.solid_thickness - deep.solid_thickness;
  std::printf("[ info ] 30 mm insulated plate vs semi-infinite at 21 s: |dT| solid %.3e K, anywhere %.3e K, "
              "front %.3e m\n", solid_shift, all_shift, front_shift);
  EXPECT_LT(solid_shift, 0.01);           // 1e-5 of the solid temperature range
  EXPECT_LT(std::abs(front_shift), 1e-6);  // < 1 µm of a 15.7 mm shell
  EXPECT_LT(all_shift, 0.6);               // the liquid never departs by more than its superheat
}

}  // namespace
}  // namespace meniscus
