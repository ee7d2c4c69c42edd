// The simulated robot's body: the robot's own noiseless differential-drive
// kinematics (robot/diff_drive.h) with wheel slip on top.
//
// Slip scales each wheel's ground speed by (1 + slip_noise · N(0,1)) for the
// step; the wheels' own speeds (what the motors turn) are not changed by it.
#pragma once

#include "common/rng.h"
#include "robot/description.h"
#include "robot/diff_drive.h"
#include "robot/pose.h"

namespace robocop::sim {

using robot::BodyVelocity;
using robot::body_velocity;
using robot::integrate_pose;
using robot::Pose;
using robot::WheelState;
using robot::wheels_for;

// Moves `wheels` toward the commanded duties over dt (lag), then returns the
// pose reached from `pose` after dt. `rng` is used only if slip_noise > 0.
Pose step_diff_drive(const robot::RobotDescription& robot, const Pose& pose, WheelState& wheels,
                     double duty_left, double duty_right, double dt_s, Rng* rng);

}  // namespace robocop::sim
