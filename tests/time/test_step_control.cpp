// SPDX-License-Identifier: MIT
// The step-size policy as a pure function: each branch of time/step_control.hpp against the rule it states, with
// the limits made up so that the expected step is known by hand.
#include <gtest/gtest.h>

#include <cmath>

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

// The automatic step: both audited ratios scale as Δt², so a ratio R at Δt maps to Δt √(G/R) for the goal G (a
// sixteenth of the limit with a shell, the limit itself without); growth and shrinking per window are bounded,
// the result lies on the ladder 2^(k/64), the natural limit is a floor and a tenth of the run a ceiling.
TEST(AutoStep, TheLadderRoundsDownByLessThanARung) {
  for (double dt : {1e-7, 3.3e-5, 1e-4, 0.7e-3, 1.0}) {
    const double r = auto_ladder_step(dt);
    EXPECT_LE(r, dt);
    EXPECT_GT(r, dt * std::exp2(-1.0 / auto_ladder_rungs));
    // A rung is a fixed point, and nearby values fall onto it.
    EXPECT_EQ(auto_ladder_step(r), r);
    EXPECT_EQ(auto_ladder_step(r * (1.0 + 1e-12)), r);
  }
  EXPECT_DOUBLE_EQ(auto_ladder_step(1e-4 * 0.5), 0.5 * auto_ladder_step(1e-4));  // octaves are rungs
}

TEST(AutoStep, AQuietWindowGrowsTheStepByTheBoundedFactor) {
  TimeControl tc = control();
  tc.auto_step = true;
  const AutoStep s = next_auto_step(tc, {1e-4, 1e-8, 1e3, 1e-8});
  EXPECT_EQ(s.reason, AutoStepReason::growth);
  EXPECT_DOUBLE_EQ(s.dt, auto_ladder_step(1e-4 * auto_growth));
  // A window without stored energy has no ratio: growth alone.
  EXPECT_DOUBLE_EQ(next_auto_step(tc, {1e-4, 0.0, 0.0, 1e-8}).dt, auto_ladder_step(1e-4 * auto_growth));
}

TEST(AutoStep, TheKineticEnergyRatioSetsTheStepThatReachesItsGoal) {
  TimeControl tc = control();
  tc.auto_step = true;
  tc.energy_ratio_warning = 0.05;
  // With a shell, R = 0.0125 at 1e-4 s: the goal 0.05/16 needs Δt² four times smaller, Δt halved.
  const AutoStep s = next_auto_step(tc, {1e-4, 0.0125, 1e3, 1e-8, true});
  EXPECT_EQ(s.reason, AutoStepReason::kinetic_energy);
  EXPECT_DOUBLE_EQ(s.dt, auto_ladder_step(0.5e-4));
  // The same ratio without a shell steers to the limit itself: √(0.05/0.0125) = 2, the growth bound.
  EXPECT_DOUBLE_EQ(next_auto_step(tc, {1e-4, 0.0125, 1e3, 1e-8, false}).dt, auto_ladder_step(2e-4));
  // Slightly below the goal: it grows to reach it (√(0.003125/0.0025) = 1.118 < 2).
  EXPECT_DOUBLE_EQ(next_auto_step(tc, {1e-4, 0.0025, 1e3, 1e-8}).dt, auto_ladder_step(1e-4 * std::sqrt(1.25)));
  // Far above: shrinks by at most auto_shrink in one window.
  EXPECT_DOUBLE_EQ(next_auto_step(tc, {1e-4, 100.0, 1e3, 1e-8}).dt, auto_ladder_step(1e-4 * auto_shrink));
}

TEST(AutoStep, TheAddedMassLimitCapsTheStepAndTheFloorAndCeilingHold) {
  TimeControl tc = control();
  tc.auto_step = true;
  tc.end_time = 1.0;
  tc.added_mass_limit = 1e8;
  // 2.5e7 at 1e-4 s: the goal 1e8/16 halves the step, below what the KE/SE ratio asks.
  const AutoStep s = next_auto_step(tc, {1e-4, 0.0001, 2.5e7, 1e-8});
  EXPECT_EQ(s.reason, AutoStepReason::added_mass);
  EXPECT_DOUBLE_EQ(s.dt, auto_ladder_step(0.5e-4));
  // Never below the natural step (nothing is scaled there), never above a tenth of the run.
  const AutoStep floor = next_auto_step(tc, {1e-4, 100.0, 1e3, 0.9e-4});
  EXPECT_EQ(floor.reason, AutoStepReason::natural_limit);
  EXPECT_DOUBLE_EQ(floor.dt, 0.9e-4);
  const AutoStep ceiling = next_auto_step(tc, {0.09, 0.0, 0.0, 1e-8});
  EXPECT_EQ(ceiling.reason, AutoStepReason::ceiling);
  EXPECT_DOUBLE_EQ(ceiling.dt, 0.1);
}

TEST(AutoStep, TheStepChoiceTakesTheGivenTarget) {
  TimeControl tc = control();
  tc.auto_step = true;
  const StepChoice c = choose_step_to(tc, 3e-5, 1e-5, {1e-6, 1e-6, 1.0}, unlimited);
  EXPECT_TRUE(c.rescale_masses);
  EXPECT_DOUBLE_EQ(c.dt, 3e-5);
}

}  // namespace
}  // namespace meniscus
