// PID basics: each term alone, derived by hand, plus anti-windup, output clamp,
// no derivative kick after reset, and bad steps ignored.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "control/pid.h"

using robocop::control::Pid;
using robocop::control::PidGains;

TEST(Pid, ProportionalOnly) {
  Pid pid({.kp = 2.0, .ki = 0.0, .kd = 0.0, .integral_limit = 1.0, .output_limit = 10.0});
  EXPECT_DOUBLE_EQ(pid.update(0.5, 0.01), 1.0);   // 2 · 0.5
  EXPECT_DOUBLE_EQ(pid.update(-0.25, 0.01), -0.5);
}

TEST(Pid, IntegralAccumulatesAndIsClamped) {
  Pid pid({.kp = 0.0, .ki = 1.0, .kd = 0.0, .integral_limit = 0.3, .output_limit = 10.0});
  // e = 1 for 0.1 s steps: integral 0.1, 0.2, 0.3, then clamped at 0.3.
  EXPECT_NEAR(pid.update(1.0, 0.1), 0.1, 1e-12);
  EXPECT_NEAR(pid.update(1.0, 0.1), 0.2, 1e-12);
  EXPECT_NEAR(pid.update(1.0, 0.1), 0.3, 1e-12);
  EXPECT_NEAR(pid.update(1.0, 0.1), 0.3, 1e-12);
  // Anti-windup: one step of the opposite sign pulls it down at once.
  EXPECT_NEAR(pid.update(-1.0, 0.1), 0.2, 1e-12);
}

TEST(Pid, DerivativeWithoutKickAfterReset) {
  Pid pid({.kp = 0.0, .ki = 0.0, .kd = 0.5, .integral_limit = 1.0, .output_limit = 10.0});
  EXPECT_DOUBLE_EQ(pid.update(1.0, 0.1), 0.0);          // first step: no kick
  EXPECT_NEAR(pid.update(1.2, 0.1), 0.5 * 2.0, 1e-12);  // de/dt = 0.2 / 0.1 = 2
  pid.reset();
  EXPECT_DOUBLE_EQ(pid.update(-3.0, 0.1), 0.0);
}

TEST(Pid, OutputClamped) {
  Pid pid({.kp = 100.0, .ki = 0.0, .kd = 0.0, .integral_limit = 1.0, .output_limit = 0.7});
  EXPECT_DOUBLE_EQ(pid.update(1.0, 0.01), 0.7);
  EXPECT_DOUBLE_EQ(pid.update(-1.0, 0.01), -0.7);
}

TEST(Pid, FilteredDerivativeApproachesRaw) {
  // tau = dt: each step moves the filtered derivative half-way to the raw one.
  Pid pid({.kp = 0.0, .ki = 0.0, .kd = 1.0, .integral_limit = 1.0, .output_limit = 100.0,
           .derivative_tau_s = 0.1});
  pid.update(0.0, 0.1);
  EXPECT_NEAR(pid.update(1.0, 0.1), 5.0, 1e-12);   // raw 10, half-way from 0
  EXPECT_NEAR(pid.update(2.0, 0.1), 7.5, 1e-12);   // raw 10, half-way from 5
}

TEST(Pid, BadStepsLeaveStateUnchanged) {
  Pid pid({.kp = 1.0, .ki = 1.0, .kd = 0.0, .integral_limit = 10.0, .output_limit = 10.0});
  const double u = pid.update(1.0, 0.1);
  EXPECT_DOUBLE_EQ(pid.update(std::numeric_limits<double>::quiet_NaN(), 0.1), u);
  EXPECT_DOUBLE_EQ(pid.update(5.0, 0.0), u);
  EXPECT_DOUBLE_EQ(pid.update(5.0, -1.0), u);
  EXPECT_NEAR(pid.integral(), 0.1, 1e-12);
}
