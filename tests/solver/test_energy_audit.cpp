// SPDX-License-Identifier: MIT
// The energy audit on constructed motions whose answer is known by hand (solver/energy_audit.hpp): a steady
// drift, the motion the load drives, gives KE_w = ½ Σ m v² exactly and fires above the limit; a ringing of a few
// steps' period with the same instantaneous kinetic energy averages out and does not fire; a slice with no solid
// cell has no ratio; the peaks keep where they happened.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "meniscus/solver/energy_audit.hpp"

namespace meniscus {
namespace {

constexpr int window = 1000;
constexpr double dt = 1e-4, stored = 2.0;  // s, J

/// One window of `window` steps of nodes moving as u(t) = motion(t) along x, each of mass 3 kg; the stored
/// energy is `stored` every step. Returns the audit after the window closed.
template <class Motion>
EnergyAudit audit_window(Motion motion, int nodes, bool shell, double* max_instantaneous = nullptr) {
  const std::vector<double> mass(static_cast<std::size_t>(nodes), 3.0);
  std::vector<std::int32_t> owned;
  for (int i = 0; i < nodes; ++i) owned.push_back(i);
  std::vector<double> u0(3 * static_cast<std::size_t>(nodes), 0.0), u = u0;
  EnergyAudit e;
  StepTotals t;
  t.strain_energy = stored;
  double ke_checkpoint = 0.0, peak = 0.0;
  for (int n = 1; n <= window; ++n) {
    const double time = n * dt;
    const double v = (motion(time) - motion(time - dt)) / dt;  // the central-difference velocity at n−½
    t.kinetic_energy = 0.5 * 3.0 * nodes * v * v;
    peak = std::max(peak, t.kinetic_energy / stored);
    for (int i = 0; i < nodes; ++i) u[3 * static_cast<std::size_t>(i)] = motion(time);
    EXPECT_EQ(record_step(e, t, 0.0, 0.0, n, time, window, ke_checkpoint), EnergyAlarm::none);
    EXPECT_EQ(e.window_full, n == window);
  }
  close_window(e, mean_motion_kinetic(mass, u, u0, owned, window * dt).value(), shell, window * dt, window);
  if (max_instantaneous) *max_instantaneous = peak;
  return e;
}

TEST(EnergyAudit, ASteadyDriftCountsItsWholeKineticEnergyAndFiresAboveTheLimit) {
  const double v = 0.4;  // m/s: ½ · 3 kg · 10 nodes · v² = 2.4 J against 2 J stored
  const EnergyAudit e = audit_window([&](double t) { return v * t; }, 10, true);
  EXPECT_NEAR(e.ke_se_ratio, 0.5 * 3.0 * 10 * v * v / stored, 1e-12);
  EXPECT_DOUBLE_EQ(e.ke_se.value, e.ke_se_ratio);
  EXPECT_DOUBLE_EQ(e.ke_se.time, window * dt);
  EXPECT_EQ(e.ke_se.step, window);
  EXPECT_EQ(judge(e, 0.05, 1e9), AuditVerdict::kinetic_energy);
  // Slow enough, 1 mm/s: 1.5e-5 J, under the 5 % of 2 J.
  const EnergyAudit slow = audit_window([](double t) { return 1e-3 * t; }, 10, true);
  EXPECT_NEAR(slow.ke_se_ratio, 0.5 * 3.0 * 10 * 1e-6 / stored, 1e-15);
  EXPECT_EQ(judge(slow, 0.05, 1e9), AuditVerdict::within);
}

TEST(EnergyAudit, RingingOfAFewStepsPeriodAveragesOut) {
  // A freshly born cell rings with a period of a few steps; 4 steps here, whole periods in the window, an
  // amplitude whose instantaneous KE is of the order of the stored energy.
  const double period = 4 * dt, amplitude = 2e-5;
  double instantaneous = 0.0;
  const EnergyAudit e = audit_window(
      [&](double t) { return amplitude * std::sin(2.0 * std::numbers::pi * t / period); }, 10, true, &instantaneous);
  EXPECT_GT(instantaneous, 0.05) << "the per-step ratio a one-step audit would have fired on";
  EXPECT_LT(e.ke_se_ratio, 1e-12);
  EXPECT_EQ(judge(e, 0.05, 1e9), AuditVerdict::within);
}

TEST(EnergyAudit, NoSolidCellNoRatioButTheStepStillSteersOnIt) {
  const double v = 0.4;
  const EnergyAudit e = audit_window([&](double t) { return v * t; }, 10, false);
  EXPECT_EQ(e.ke_se_ratio, 0.0);
  EXPECT_EQ(e.ke_se.value, 0.0);
  EXPECT_EQ(judge(e, 0.05, 1e9), AuditVerdict::within);
  // The automatic step sees the same ratio as with a shell (and the window's lack of one).
  EXPECT_NEAR(e.steering_ratio, 0.5 * 3.0 * 10 * v * v / stored, 1e-12);
  EXPECT_FALSE(e.shell);
}

TEST(EnergyAudit, TheMeanMotionSumIsExactWhateverTheNodeOrder) {
  // Terms of very different size: a plain sum depends on their order (and so on how nodes are split among
  // ranks); the exact one does not, and rounds the exact total once.
  const int n = 1000;
  std::vector<double> mass(n), u(3 * n, 0.0), u0(3 * n, 0.0);
  for (int i = 0; i < n; ++i) mass[i] = i % 7 == 0 ? 1e8 : 1e-6 * (i + 1), u[3 * i] = 1e-3 * std::sin(0.1 * i);
  std::vector<std::int32_t> forward(n), backward(n), odd, even;
  for (int i = 0; i < n; ++i) forward[i] = i, backward[i] = n - 1 - i, (i % 2 ? odd : even).push_back(i);
  const ExactSum a = mean_motion_kinetic(mass, u, u0, forward, 0.1), b = mean_motion_kinetic(mass, u, u0, backward, 0.1);
  ExactSum split = mean_motion_kinetic(mass, u, u0, odd, 0.1);
  split += mean_motion_kinetic(mass, u, u0, even, 0.1);
  EXPECT_EQ(a.value(), b.value());
  EXPECT_EQ(a.value(), split.value());
  long double reference = 0.0L;
  for (int i = 0; i < n; ++i) reference += 0.5L * mass[i] * u[3 * i] * u[3 * i] / 0.01L;
  EXPECT_NEAR(a.value(), static_cast<double>(reference), 1e-13 * a.value());
}

TEST(EnergyAudit, TheAddedMassPeakIsKeptWithItsTimeAndStep) {
  EnergyAudit e;
  StepTotals t;
  double ke_checkpoint = 0.0;
  for (int n = 1; n <= 30; ++n) {
    e.added_mass_ratio = n == 17 ? 5e9 : 1e6;  // one pass far above the limit
    record_step(e, t, 0.0, 0.0, n, n * dt, window, ke_checkpoint);
  }
  EXPECT_DOUBLE_EQ(e.added_mass.value, 5e9);
  EXPECT_EQ(e.added_mass.step, 17);
  EXPECT_DOUBLE_EQ(e.added_mass.time, 17 * dt);
  EXPECT_EQ(judge(e, 0.05, 1e9), AuditVerdict::added_mass);
  EXPECT_STREQ(to_string(judge(e, 0.05, 1e9)), "added-mass ratio");
  EXPECT_EQ(judge(e, 0.05, 1e10), AuditVerdict::within);
}

}  // namespace
}  // namespace meniscus
