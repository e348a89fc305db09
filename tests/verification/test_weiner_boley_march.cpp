// SPDX-License-Identifier: MIT
// The semi-analytical Weiner–Boley stress against an independent brute-force march of the same history
// (lagrangian_plate.hpp): agreement must be far below 1 % of the peak stress and improve with resolution.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lagrangian_plate.hpp"
#include "meniscus/verification/weiner_boley.hpp"

namespace meniscus {
namespace {

double max_stress_error(const WeinerBoley& wb, const test::LagrangianPlateResult& r, double t) {
  double err = 0.0;
  for (std::size_t i = 0; i < r.x.size(); ++i) err = std::max(err, std::abs(r.stress[i] - wb.stress(r.x[i], t)));
  return err;
}

TEST(WeinerBoleyMarch, AgreesWithSimilaritySolutionAt21s) {
  const WeinerBoley wb;
  const double t = 21.0;
  const auto coarse = test::march_lagrangian_plate(wb, t, 250, 4);
  const auto fine = test::march_lagrangian_plate(wb, t, 1000, 4);
  const double e_coarse = max_stress_error(wb, coarse, t) / wb.peak_tension();
  const double e_fine = max_stress_error(wb, fine, t) / wb.peak_tension();
  std::printf("[ info ] 21 s: max |brute force - reference| / peak = %.3e (250 points), %.3e (1000 points)\n",
              e_coarse, e_fine);
  EXPECT_LT(e_fine, 1e-3);           // far below 1 % of the peak
  EXPECT_LT(e_fine, 0.5 * e_coarse);  // and converging: the difference is discretisation error of the march
}

TEST(WeinerBoleyMarch, AgreesAt5sIncludingSurfaceAndFront) {
  const WeinerBoley wb;
  const double t = 5.0;
  const auto r = test::march_lagrangian_plate(wb, t, 1000, 4);
  const double err = max_stress_error(wb, r, t);
  std::printf("[ info ] 5 s: max |brute force - reference| = %.3e Pa (%.3e of peak), %ld steps, %.2f it/step\n",
              err, err / wb.peak_tension(), r.steps,
              static_cast<double>(r.zero_force_iterations) / static_cast<double>(r.steps));
  EXPECT_LT(err / wb.peak_tension(), 1e-3);
  // The point next to the chill face sits exactly at compressive yield, the last-born one at tensile yield.
  const WeinerBoleyParams& p = wb.params();
  EXPECT_NEAR(r.stress.front(), -wb.yield_stress(wb.temperature(r.x.front(), t)), 1e-9 * p.surface_yield_stress);
  EXPECT_NEAR(r.stress.back(), wb.yield_stress(wb.temperature(r.x.back(), t)), 1e-9 * p.surface_yield_stress);
}

TEST(WeinerBoleyMarch, InPlaneStrainGrowsLogarithmically) {
  // ε(t) = ε_0 + b ln t: the strain change between t/4 and t is b ln 4, whatever the time.
  const WeinerBoley wb;
  const auto r = test::march_lagrangian_plate(wb, 21.0, 1000, 4);
  auto strain_at = [&](double t) {
    const auto it = std::lower_bound(r.strain_history_time.begin(), r.strain_history_time.end(), t);
    const auto j = static_cast<std::size_t>(it - r.strain_history_time.begin());
    const double w = (t - r.strain_history_time[j - 1]) / (r.strain_history_time[j] - r.strain_history_time[j - 1]);
    return (1.0 - w) * r.strain_history[j - 1] + w * r.strain_history[j];
  };
  const double expected = wb.strain_log_coefficient() * std::log(4.0);
  for (double t : {4.0, 10.0, 21.0}) {
    const double measured = strain_at(t) - strain_at(t / 4.0);
    EXPECT_NEAR(measured, expected, 5e-3 * std::abs(expected)) << "t = " << t;
  }
}

}  // namespace
}  // namespace meniscus
