// SPDX-License-Identifier: MIT
// The implicit step-size policy as pure functions (time/implicit_step_control.hpp), each rule against the value
// it states by hand.
#include <gtest/gtest.h>

#include "meniscus/model/stable_step.hpp"
#include "meniscus/time/implicit_step_control.hpp"

namespace meniscus {
namespace {

ImplicitControl control() {
  ImplicitControl c;
  c.initial_dt = 1e-4;
  c.min_dt = 1e-6;
  c.max_dt = 1e-2;
  c.growth = 1.5;
  c.cutback = 0.25;
  c.easy_iterations = 4;
  return c;
}

TEST(ImplicitStepControl, GrowsAfterTwoEasyStepsInARowUpToTheMaximum) {
  const ImplicitControl c = control();
  ImplicitStepState s = first_implicit_step(c);
  EXPECT_DOUBLE_EQ(s.dt, 1e-4);
  accept_implicit_step(c, 3, s);
  EXPECT_DOUBLE_EQ(s.dt, 1e-4);  // one easy step is not enough
  accept_implicit_step(c, 4, s);
  EXPECT_DOUBLE_EQ(s.dt, 1.5e-4);
  accept_implicit_step(c, 2, s);
  accept_implicit_step(c, 7, s);  // a hard step resets the streak
  accept_implicit_step(c, 2, s);
  EXPECT_DOUBLE_EQ(s.dt, 1.5e-4);
  for (int k = 0; k < 40; ++k) accept_implicit_step(c, 1, s);
  EXPECT_DOUBLE_EQ(s.dt, 1e-2);
}

TEST(ImplicitStepControl, CutsBackAndStopsBelowTheMinimum) {
  const ImplicitControl c = control();
  ImplicitStepState s = first_implicit_step(c);
  accept_implicit_step(c, 1, s);
  EXPECT_TRUE(cut_back_implicit_step(c, 1e-4, s));
  EXPECT_DOUBLE_EQ(s.dt, 2.5e-5);
  EXPECT_EQ(s.easy_streak, 0);
  EXPECT_EQ(s.cuts, 1);
  EXPECT_TRUE(cut_back_implicit_step(c, 4e-6, s));  // exactly the minimum is allowed
  EXPECT_EQ(s.cuts, 2);
  EXPECT_FALSE(cut_back_implicit_step(c, 3.9e-6, s));
  accept_implicit_step(c, 1, s);
  EXPECT_EQ(s.cuts, 0);
}

TEST(ImplicitStepControl, LandsOnOutputTimesWithoutChangingTheController) {
  const ImplicitControl c = control();
  ImplicitStepState s{1e-3, 0, 0};
  const StepChoice far = choose_implicit_step(s, unlimited);
  EXPECT_EQ(far.control, StepControl::adaptive);
  EXPECT_DOUBLE_EQ(far.dt, 1e-3);
  const StepChoice one = choose_implicit_step(s, 0.7e-3);
  EXPECT_EQ(one.control, StepControl::landing);
  EXPECT_DOUBLE_EQ(one.dt, 0.7e-3);
  EXPECT_DOUBLE_EQ(one.nominal, 1e-3);
  const StepChoice two = choose_implicit_step(s, 1.6e-3);  // two equal steps, not 1e-3 and a sliver
  EXPECT_EQ(two.control, StepControl::adaptive);
  EXPECT_DOUBLE_EQ(two.dt, 0.8e-3);
  EXPECT_DOUBLE_EQ(s.dt, 1e-3);
  (void)c;
}

}  // namespace
}  // namespace meniscus
