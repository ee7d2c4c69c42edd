// The robot's own differential-drive kinematics (no noise), expected values
// derived by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "robot/diff_drive.h"

namespace robocop::robot {
namespace {

constexpr double kPi = std::numbers::pi;

RobotDescription ideal_robot() {
  RobotDescription r;           // wheel radius 0.035 m, separation 0.16 m, max 12 rad/s
  r.motor_time_constant_s = 0.0;  // no lag: wheels reach the command at once
  r.slip_noise = 0.0;
  return r;
}

TEST(Kinematics, StraightLineAtFullSpeed) {
  // Both wheels at 12 rad/s: v = 0.035 * 12 = 0.42 m/s; in 1 s (120 steps)
  // the robot moves 0.42 m along its heading (30 degrees) and keeps it.
  const RobotDescription r = ideal_robot();
  Pose p{1.0, 2.0, kPi / 6};
  WheelState w;
  for (int i = 0; i < 120; ++i) p = step_diff_drive(r, p, w, 1.0, 1.0, 1.0 / 120);
  EXPECT_NEAR(p.x_m, 1.0 + 0.42 * std::cos(kPi / 6), 1e-9);
  EXPECT_NEAR(p.y_m, 2.0 + 0.42 * std::sin(kPi / 6), 1e-9);
  EXPECT_NEAR(p.theta_rad, kPi / 6, 1e-12);
}

TEST(Kinematics, SpinInPlace) {
  // Left -6 rad/s, right +6 rad/s: v = 0, omega = 0.035 * 12 / 0.16 = 2.625 rad/s.
  // After 0.5 s the heading has turned 1.3125 rad and the axle has not moved.
  const RobotDescription r = ideal_robot();
  Pose p{0.5, 0.5, 0.0};
  WheelState w;
  for (int i = 0; i < 60; ++i) p = step_diff_drive(r, p, w, -0.5, 0.5, 1.0 / 120);
  EXPECT_NEAR(p.x_m, 0.5, 1e-12);
  EXPECT_NEAR(p.y_m, 0.5, 1e-12);
  EXPECT_NEAR(p.theta_rad, 1.3125, 1e-9);
}

TEST(Kinematics, ExactArc) {
  // Left 4 rad/s, right 8 rad/s: v = 0.035 * 6 = 0.21 m/s,
  // omega = 0.035 * 4 / 0.16 = 0.875 rad/s, radius v / omega = 0.24 m.
  // Starting at the origin facing +x, the centre of rotation is (0, 0.24);
  // after t the pose is (R sin(wt), R (1 - cos(wt)), wt). A quarter turn takes
  // (pi/2) / 0.875 s, ending at (0.24, 0.24) facing +y. The integration is
  // exact for constant wheel speeds, so any step size gives the same point.
  const RobotDescription r = ideal_robot();
  const double t_quarter = (kPi / 2) / 0.875;
  for (int steps : {1, 7, 240}) {
    Pose p{0, 0, 0};
    WheelState w;
    for (int i = 0; i < steps; ++i)
      p = step_diff_drive(r, p, w, 4.0 / 12, 8.0 / 12, t_quarter / steps);
    EXPECT_NEAR(p.x_m, 0.24, 1e-9) << steps;
    EXPECT_NEAR(p.y_m, 0.24, 1e-9) << steps;
    EXPECT_NEAR(p.theta_rad, kPi / 2, 1e-9) << steps;
  }
}

TEST(Kinematics, FirstOrderMotorLag) {
  // tau = 0.08 s: after one time constant of full command from rest the wheel
  // speed is 12 (1 - e^-1) = 7.5854 rad/s, whatever the step size.
  RobotDescription r = ideal_robot();
  r.motor_time_constant_s = 0.08;
  for (int steps : {1, 8, 80}) {
    Pose p;
    WheelState w;
    for (int i = 0; i < steps; ++i) p = step_diff_drive(r, p, w, 1.0, 1.0, 0.08 / steps);
    EXPECT_NEAR(w.left_radps, 12.0 * (1.0 - std::exp(-1.0)), 1e-9);
    EXPECT_NEAR(w.right_radps, w.left_radps, 1e-12);
  }
}

TEST(Kinematics, CommandsAreClampedAndNonFiniteIsZero) {
  const RobotDescription r = ideal_robot();
  Pose p;
  WheelState w;
  step_diff_drive(r, p, w, 5.0, -5.0, 0.01);
  EXPECT_DOUBLE_EQ(w.left_radps, 12.0);
  EXPECT_DOUBLE_EQ(w.right_radps, -12.0);
  step_diff_drive(r, p, w, std::nan(""), INFINITY, 0.01);
  EXPECT_DOUBLE_EQ(w.left_radps, 0.0);
  EXPECT_DOUBLE_EQ(w.right_radps, 0.0);
}

TEST(Kinematics, InverseKinematicsRoundTrips) {
  const RobotDescription r = ideal_robot();
  const WheelState w = wheels_for(r, 0.3, -1.2);
  const BodyVelocity v = body_velocity(r, w);
  EXPECT_NEAR(v.v_mps, 0.3, 1e-12);
  EXPECT_NEAR(v.omega_radps, -1.2, 1e-12);
}

}  // namespace
}  // namespace robocop::robot
