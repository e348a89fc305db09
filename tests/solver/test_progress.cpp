// SPDX-License-Identifier: MIT
// The progress line's steps to go (solver/progress.hpp) against a direct count: the step sequence the schedule
// prescribes, stepped one by one (t += Δt(t)), for the billet's 35 → 400 µs schedule and for constant steps.
#include <gtest/gtest.h>

#include "meniscus/solver/progress.hpp"

namespace meniscus {
namespace {

double counted_steps(const Table1D& schedule, double t, double end) {
  double n = 0.0;
  while (t < end) {
    const double dt = schedule(t);
    n += std::min(1.0, (end - t) / dt);
    t += dt;
  }
  return n;
}

TEST(Progress, RemainingStepsFollowTheSchedule) {
  TimeControl tc;
  tc.target_dt = Table1D({0.0, 1.0, 2.0, 3.0, 4.0}, {3.5e-5, 3.5e-5, 1.0e-4, 2.0e-4, 4.0e-4});
  for (double t : {0.0, 0.5, 1.5, 3.2, 10.0}) {
    const double n = remaining_steps(tc, t, 17.0, 1e-3), counted = counted_steps(tc.target_dt, t, 17.0);
    // The integral counts fractional steps; stepping lags it by at most one step per kink of the schedule.
    EXPECT_NEAR(n, counted, 5.0) << t;
  }
  // At the start most of the work lies in the first seconds: the simulated-time fraction would say 1/17 done
  // after 1 s, while 28 600 of the 87 600 steps are.
  EXPECT_NEAR(remaining_steps(tc, 0.0, 17.0, 0.0) - remaining_steps(tc, 1.0, 17.0, 0.0), 1.0 / 3.5e-5, 1e-6);
  // Without mass scaling the current step is the rate.
  TimeControl fixed;
  EXPECT_DOUBLE_EQ(remaining_steps(fixed, 2.0, 7.0, 1e-3), 5000.0);
  EXPECT_EQ(remaining_steps(fixed, 7.0, 7.0, 1e-3), 0.0);
  // Nor is there a schedule to follow with the automatic step.
  TimeControl automatic;
  automatic.auto_step = true;
  EXPECT_DOUBLE_EQ(remaining_steps(automatic, 2.0, 7.0, 1e-3), 5000.0);
}

}  // namespace
}  // namespace meniscus
