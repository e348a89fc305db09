// SPDX-License-Identifier: MIT
// Properties of the Weiner–Boley reference that follow from its governing equations, checked directly:
// heat equation, boundary and Stefan conditions by finite differences of the returned field; zero net force by
// adaptive quadrature (GSL QAGP) of the returned stress; continuity and admissibility |σ| ≤ σ_Y; similarity.
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "meniscus/core/error.hpp"
#include "meniscus/verification/csv.hpp"
#include "meniscus/verification/weiner_boley.hpp"

namespace meniscus {
namespace {

TEST(WeinerBoleyThermal, SatisfiesHeatEquationAndBoundaryConditions) {
  const WeinerBoley wb;
  const WeinerBoleyParams& p = wb.params();
  const double t = 21.0, kappa = wb.thermal_diffusivity();
  EXPECT_DOUBLE_EQ(wb.temperature(0.0, t), p.surface_temperature);
  EXPECT_NEAR(wb.temperature(wb.front_position(t), t), p.melting_temperature, 1e-9);
  EXPECT_NEAR(wb.temperature(1.0, t), p.initial_temperature, 1e-9);
  // T_t = κ T_xx on both sides of the front (central differences).
  const double s = wb.front_position(t);
  for (double x : {0.1 * s, 0.5 * s, 0.9 * s, 1.2 * s, 2.0 * s}) {
    const double h = 2e-3 * s, dt = 1e-3;  // truncation ~1e-7, round-off ~1e-8 relative
    const double t_t = (wb.temperature(x, t + dt) - wb.temperature(x, t - dt)) / (2 * dt);
    const double t_xx =
        (wb.temperature(x + h, t) - 2 * wb.temperature(x, t) + wb.temperature(x - h, t)) / (h * h);
    EXPECT_NEAR(t_t, kappa * t_xx, 1e-5 * std::abs(t_t) + 1e-9) << "x = " << x;
  }
}

TEST(WeinerBoleyThermal, SatisfiesStefanCondition) {
  // k (∂T/∂x|solid − ∂T/∂x|liquid) = ρ L ds/dt at the front, with one-sided second-order differences.
  const WeinerBoley wb;
  const WeinerBoleyParams& p = wb.params();
  for (double t : {5.0, 21.0}) {
    const double s = wb.front_position(t), h = 1e-6 * s;
    auto T = [&](double x) { return wb.temperature(x, t); };
    const double grad_solid = (3 * T(s) - 4 * T(s - h) + T(s - 2 * h)) / (2 * h);
    const double grad_liquid = (-3 * T(s) + 4 * T(s + h) - T(s + 2 * h)) / (2 * h);
    const double ds_dt = (wb.front_position(t * (1 + 1e-6)) - wb.front_position(t * (1 - 1e-6))) / (2e-6 * t);
    const double jump = p.conductivity * (grad_solid - grad_liquid);
    EXPECT_NEAR(jump, p.density * p.latent_heat * ds_dt, 1e-6 * jump) << "t = " << t;
  }
  // Independent value: a separate bisection script (Python, math.erf) gives λ = 0.6651998076160686.
  EXPECT_NEAR(wb.front_constant(), 0.6651998076160686, 1e-12);
}

double integrate_stress(const WeinerBoley& wb, double a, double b, const std::vector<double>& breaks) {
  const double abs_tolerance = 1e-10 * wb.params().surface_yield_stress;  // Pa; the net force is ~0, so absolute
  gsl_function fn;
  fn.function = [](double xi, void* w) { return static_cast<const WeinerBoley*>(w)->stress_at(xi); };
  fn.params = const_cast<WeinerBoley*>(&wb);
  std::vector<double> pts{a};
  pts.insert(pts.end(), breaks.begin(), breaks.end());
  pts.push_back(b);
  gsl_integration_workspace* ws = gsl_integration_workspace_alloc(1000);
  double result = 0.0, abserr = 0.0;
  gsl_error_handler_t* previous = gsl_set_error_handler_off();
  const int status = gsl_integration_qagp(&fn, pts.data(), pts.size(), abs_tolerance, 0.0, 1000, ws, &result, &abserr);
  gsl_set_error_handler(previous);
  gsl_integration_workspace_free(ws);
  EXPECT_EQ(status, GSL_SUCCESS) << "quadrature error estimate " << abserr;
  return result;
}

TEST(WeinerBoleyStress, NetForceVanishes) {
  const WeinerBoley wb;
  const auto& z = wb.zones();
  // ∫₀¹ σ dξ = 0 by quadrature of the returned profile (the solver used a closed form).
  const double net = integrate_stress(wb, 0.0, 1.0, {z.compressive_end, z.tensile_start});
  const double scale = integrate_stress(wb, z.zero_crossing, 1.0, {z.tensile_start});  // tensile force
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(std::abs(net), 1e-8 * scale);
}

TEST(WeinerBoleyStress, ZonesAreContinuousAndAdmissible) {
  const WeinerBoley wb;
  const auto& z = wb.zones();
  const double Y0 = wb.params().surface_yield_stress;
  ASSERT_LT(0.0, z.compressive_end);
  ASSERT_LT(z.compressive_end, z.zero_crossing);
  ASSERT_LT(z.zero_crossing, z.peak_tension);
  ASSERT_LT(z.peak_tension, z.tensile_start);
  ASSERT_LT(z.tensile_start, 1.0);
  for (double xi : {z.compressive_end, z.tensile_start}) {
    EXPECT_NEAR(wb.stress_at(xi * (1 - 1e-12)), wb.stress_at(xi * (1 + 1e-12)), 1e-8 * Y0) << "xi = " << xi;
  }
  EXPECT_NEAR(wb.stress_at(z.zero_crossing), 0.0, 1e-8 * Y0);
  EXPECT_DOUBLE_EQ(wb.surface_stress(21.0), -Y0);
  EXPECT_EQ(wb.stress_at(1.0), 0.0);
  for (int i = 0; i <= 2000; ++i) {
    const double xi = i / 2000.0;
    const double yield = wb.yield_stress(wb.temperature_at(xi));
    EXPECT_LE(std::abs(wb.stress_at(xi)), yield * (1 + 1e-12) + 1e-6) << "xi = " << xi;
    EXPECT_LE(wb.stress_at(xi), wb.peak_tension() * (1 + 1e-12)) << "xi = " << xi;
  }
}

TEST(WeinerBoleyStress, IsSelfSimilarAndZeroInLiquid) {
  const WeinerBoley wb;
  for (double xi : {0.05, 0.25, 0.3, 0.5, 0.9}) {
    EXPECT_NEAR(wb.stress(xi * wb.front_position(5.0), 5.0), wb.stress(xi * wb.front_position(21.0), 21.0),
                1e-9 * wb.peak_tension());
  }
  EXPECT_EQ(wb.stress(1.01 * wb.front_position(21.0), 21.0), 0.0);
  EXPECT_EQ(wb.stress(0.001, 0.0), 0.0);
}

TEST(WeinerBoleyThermal, SemiInfiniteAssumptionAt30mm) {
  // The semi-infinite liquid cools by T_0 − T(30 mm, 21 s); its effect on the shell is bounded by removing the
  // superheat altogether (liquid at T_m carries no heat to the front): the front and stress change by less.
  const WeinerBoley wb;
  WeinerBoleyParams no_superheat;
  no_superheat.initial_temperature = no_superheat.melting_temperature;
  const WeinerBoley bound(no_superheat);
  const double t = 21.0;
  const double dip = wb.params().initial_temperature - wb.temperature(0.030, t);
  const double front_shift = bound.front_position(t) - wb.front_position(t);
  double stress_shift = 0.0;
  for (int i = 0; i <= 300; ++i) {
    const double x = 0.030 * i / 300.0;
    stress_shift = std::max(stress_shift, std::abs(bound.stress(x, t) - wb.stress(x, t)));
  }
  std::printf("[ info ] 21 s: liquid dip at 30 mm %.4f K; no-superheat bound: front +%.3e m, stress %.3e Pa\n",
              dip, front_shift, stress_shift);
  EXPECT_LT(dip, 0.2);
  EXPECT_GT(front_shift, 0.0);
  EXPECT_LT(front_shift, 2e-5);                          // < 0.02 mm on a 15.7 mm shell
  EXPECT_LT(stress_shift, 1e-2 * wb.peak_tension());     // < 1 % of the peak even for the crude bound
}

TEST(WeinerBoleyInput, RejectsBadParametersAndArguments) {
  WeinerBoleyParams p;
  p.surface_temperature = 1500.0;
  EXPECT_THROW(WeinerBoley{p}, InputError);
  p = {};
  p.poisson_ratio = 0.5;
  EXPECT_THROW(WeinerBoley{p}, InputError);
  p = {};
  p.surface_yield_stress = 1e9;  // above the thermal stress scale: not the three-zone regime
  EXPECT_THROW(WeinerBoley{p}, InputError);
  const WeinerBoley wb;
  EXPECT_THROW(wb.temperature(-1e-3, 1.0), InputError);
  EXPECT_THROW(wb.sample_profile(0.0, 0.03, 10), InputError);
  EXPECT_THROW(wb.sample_profile(1.0, 0.03, 1), InputError);
}

TEST(Csv, WritesHeaderAndRowsAndRejectsRaggedColumns) {
  const std::vector<double> a{1.0, 2.5}, b{-3.0, 1e-12};
  const CsvColumn cols[] = {{"x_mm", a}, {"s_MPa", b}};
  std::ostringstream out;
  write_csv(out, cols);
  EXPECT_EQ(out.str(), "x_mm,s_MPa\n1,-3\n2.5,1e-12\n");
  const std::vector<double> c{1.0};
  const CsvColumn ragged[] = {{"x_mm", a}, {"y", c}};
  EXPECT_THROW(write_csv(out, ragged), InputError);
  EXPECT_THROW(write_csv_file("/nonexistent-dir/x.csv", cols), InputError);
}

}  // namespace
}  // namespace meniscus
