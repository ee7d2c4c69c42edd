// Dead reckoning from the robot's own commands.
//
// The robot has no wheel encoders in this design, so the controller predicts
// its motion from what it commanded: each wheel's duty passes through the same
// first-order motor lag and differential-drive kinematics the robot is built
// with (its published robot::RobotDescription: wheel radius, separation, max speed, time
// constant). Exact when wheels do not slip and nothing blocks the robot;
// otherwise the estimate drifts, which is why aiming closes the loop on the
// camera image, not on this pose. The frame is the robot's start pose: origin
// (0, 0), heading 0.
#pragma once

#include "robot/description.h"
#include "robot/diff_drive.h"

namespace robocop::control {

class Odometry {
public:
  explicit Odometry(const robot::RobotDescription& robot) : robot_(robot) {}

  // Advances to `time_s` with the duties that were commanded since the last call.
  void advance(double time_s, double duty_left, double duty_right);

  const robot::Pose& pose() const { return pose_; }
  double distance_m() const { return distance_m_; }   // path length travelled (|ds| summed)
  double speed_mps() const;
  double turn_rate_radps() const;

private:
  robot::RobotDescription robot_;
  robot::Pose pose_;
  robot::WheelState wheels_;
  double time_s_ = 0.0;
  double distance_m_ = 0.0;
  bool started_ = false;
};

}  // namespace robocop::control
