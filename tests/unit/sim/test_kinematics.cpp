// The simulated body: the robot's kinematics with seeded wheel slip on top
// (the noiseless kinematics are tested in tests/unit/robot).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/diff_drive.h"

namespace robocop::sim {
namespace {

robot::RobotDescription ideal_robot() {
  robot::RobotDescription r;           // wheel radius 0.035 m, separation 0.16 m, max 12 rad/s
  r.motor_time_constant_s = 0.0;  // no lag: wheels reach the command at once
  return r;
}

TEST(SimBody, SlipNoiseIsSeededAndBounded) {
  robot::RobotDescription r = ideal_robot();
  r.slip_noise = 0.05;
  Rng a(3), b(3);
  Pose pa, pb;
  WheelState wa, wb;
  for (int i = 0; i < 120; ++i) {
    pa = step_diff_drive(r, pa, wa, 1, 1, 1.0 / 120, &a);
    pb = step_diff_drive(r, pb, wb, 1, 1, 1.0 / 120, &b);
  }
  EXPECT_EQ(pa.x_m, pb.x_m);
  EXPECT_EQ(pa.theta_rad, pb.theta_rad);
  EXPECT_NE(pa.theta_rad, 0.0);          // slip turned it a little
  EXPECT_NEAR(pa.x_m, 0.42, 0.42 * 0.05);  // mean speed unchanged within 5 %
}

TEST(SimBody, WithoutSlipItIsTheRobotsOwnModelBitForBit) {
  robot::RobotDescription r;  // default lag, no slip
  Rng rng(5);
  Pose ps, pr;
  WheelState ws, wr;
  for (int i = 0; i < 240; ++i) {
    const double left = 0.3 + 0.5 * std::sin(0.05 * i), right = 0.8 - 0.4 * std::cos(0.03 * i);
    ps = step_diff_drive(r, ps, ws, left, right, 1.0 / 120, &rng);
    pr = robot::step_diff_drive(r, pr, wr, left, right, 1.0 / 120);
  }
  EXPECT_EQ(ps.x_m, pr.x_m);
  EXPECT_EQ(ps.y_m, pr.y_m);
  EXPECT_EQ(ps.theta_rad, pr.theta_rad);
  EXPECT_EQ(ws.left_radps, wr.left_radps);
}

}  // namespace
}  // namespace robocop::sim
