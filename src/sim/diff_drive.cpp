#include "sim/diff_drive.h"

namespace robocop::sim {

Pose step_diff_drive(const robot::RobotDescription& robot, const Pose& pose, WheelState& wheels,
                     double duty_left, double duty_right, double dt, Rng* rng) {
  robot::step_wheels(robot, wheels, duty_left, duty_right, dt);
  WheelState ground = wheels;
  if (robot.slip_noise > 0 && rng) {
    ground.left_radps *= 1.0 + robot.slip_noise * rng->normal();
    ground.right_radps *= 1.0 + robot.slip_noise * rng->normal();
  }
  return integrate_pose(pose, body_velocity(robot, ground), dt);
}

}  // namespace robocop::sim
