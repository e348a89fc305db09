// SPDX-License-Identifier: MIT
// The step-size policy as a pure function: each branch of time/step_control.hpp against the rule it states, with
// the limits made up so that the expected step is known by hand.
#include <gtest/gtest.h>

#include "meniscus/model/stable_step.hpp"
#include "meniscus/time/step_control.hpp"

namespace meniscus {
namespace {

TimeControl control() {
  TimeControl tc;
  tc.end_time = 1.0;
  tc.safety_factor = 0.9;
  tc.thermal_subcycling = true;
  return tc;
}

TEST(StepControl, NaturalStepIsTheSafeLimitGrowingAtMostTenPercent) {
  const TimeControl tc = control();
  const StepChoice first = choose_step(tc, 0.0, 0.0, {1e-6, 1e-7, 1.0}, unlimited);
  EXPECT_EQ(first.control, StepControl::mechanical_limit);
  EXPECT_DOUBLE_EQ(first.dt, 0.9e-6);
  const StepChoice grown = choose_step(tc, 0.1, 0.5e-6, {1e-6, 1e-7, 1.0}, unlimited);
  EXPECT_DOUBLE_EQ(grown.dt, 1.1 * 0.5e-6);
  EXPECT_FALSE(grown.rescale_masses);
}

TEST(StepControl, TheInitialLimitStandsInWhileNoCellIsActive) {
  const TimeControl tc = control();
  const StepChoice c = choose_step(tc, 0.0, 0.0, {unlimited, 2e-7, 1.0}, unlimited);
  EXPECT_TRUE(c.from_initial_limit);
  EXPECT_DOUBLE_EQ(c.dt, 0.9 * 2e-7);
}

TEST(StepControl, FixedStepIsTakenBelowTheLimitsAndRefusedAbove) {
  TimeControl tc = control();
  tc.fixed_dt = 1e-6;
  const StepChoice ok = choose_step(tc, 0.0, 0.0, {2e-6, 2e-6, 1.0}, unlimited);
  EXPECT_EQ(ok.control, StepControl::fixed);
  EXPECT_EQ(ok.refusal, StepRefusal::none);
  EXPECT_DOUBLE_EQ(ok.dt, 1e-6);
  const StepChoice mech = choose_step(tc, 0.0, 0.0, {1e-6, 1e-6, 1.0}, unlimited);  // 0.9e-6 < 1e-6
  EXPECT_EQ(mech.refusal, StepRefusal::above_mechanical_limit);
  EXPECT_DOUBLE_EQ(mech.refused_limit, 0.9e-6);
  tc.thermal_subcycling = false;
  const StepChoice th = choose_step(tc, 0.0, 0.0, {1.0, 1.0, 1e-6}, unlimited);
  EXPECT_EQ(th.refusal, StepRefusal::above_thermal_limit);
  EXPECT_DOUBLE_EQ(th.refused_limit, 0.9e-6);
}

TEST(StepControl, TargetAboveTheLimitAsksForAMassRescaleAndIsTaken) {
  TimeControl tc = control();
  tc.target_dt = Table1D(1e-4);
  const StepChoice below = choose_step(tc, 0.0, 0.0, {1e-3, 1e-3, 1.0}, unlimited);
  EXPECT_FALSE(below.rescale_masses);
  EXPECT_DOUBLE_EQ(below.dt, 1e-4);
  const StepChoice above = choose_step(tc, 0.0, 0.0, {1e-5, 1e-5, 1.0}, unlimited);
  EXPECT_TRUE(above.rescale_masses);
  EXPECT_EQ(above.control, StepControl::target);
  EXPECT_DOUBLE_EQ(above.dt, 1e-4);
  // A schedule is read at the current time.
  tc.target_dt = Table1D({0.0, 1.0}, {1e-4, 3e-4});
  EXPECT_DOUBLE_EQ(choose_step(tc, 0.5, 1e-4, {1.0, 1.0, 1.0}, unlimited).dt, 2e-4);
}

TEST(StepControl, WithoutSubcyclingTheThermalLimitCapsTheStep) {
  TimeControl tc = control();
  tc.thermal_subcycling = false;
  tc.target_dt = Table1D(1e-4);
  const StepChoice c = choose_step(tc, 0.0, 0.0, {1.0, 1.0, 5e-5}, unlimited);
  EXPECT_EQ(c.control, StepControl::thermal_limit);
  EXPECT_DOUBLE_EQ(c.dt, 0.9 * 5e-5);
}

TEST(StepControl, LandingCutsTheStepAndKeepsTheNominalOne) {
  TimeControl tc = control();
  tc.target_dt = Table1D(1e-4);
  const StepChoice c = choose_step(tc, 0.0, 0.0, {1.0, 1.0, 1.0}, 3e-5);
  EXPECT_EQ(c.control, StepControl::landing);
  EXPECT_DOUBLE_EQ(c.dt, 3e-5);
  EXPECT_DOUBLE_EQ(c.nominal, 1e-4);
  EXPECT_STREQ(to_string(c.control), "output time");
}

TEST(StepControl, AnOutputWithinTwoStepsIsReachedInTwoEqualSteps) {
  TimeControl tc = control();
  tc.target_dt = Table1D(1e-4);
  // 1e-4 + 1e-14 to go: not a full step and a 1e-14 s sliver, but two steps of half of it.
  const double to_go = 1e-4 + 1e-14;
  const StepChoice first = choose_step(tc, 0.0, 0.0, {1.0, 1.0, 1.0}, to_go);
  EXPECT_EQ(first.control, StepControl::target);
  EXPECT_DOUBLE_EQ(first.dt, 0.5 * to_go);
  const StepChoice second = choose_step(tc, first.dt, first.dt, {1.0, 1.0, 1.0}, to_go - first.dt);
  EXPECT_EQ(second.control, StepControl::landing);
  EXPECT_DOUBLE_EQ(second.dt, to_go - first.dt);
  EXPECT_GT(second.dt, 0.49e-4);
}

}  // namespace
}  // namespace meniscus
