// Differential-drive kinematics without noise: what the robot's own model of
// itself predicts (odometry) and what the simulator builds its body on.
//
// Each wheel's angular speed follows its commanded speed (duty · max speed)
// through a first-order lag with time constant tau: over a step dt,
// w += (w_cmd − w) · (1 − exp(−dt / tau)) (tau = 0 means no lag). The pose is
// integrated exactly for constant wheel speeds over the step: a straight
// segment when both wheels turn alike, otherwise an arc of radius v / omega
// about the instantaneous centre of rotation. Duties outside [-1, 1] are
// clamped; non-finite duties are treated as 0. The simulator adds slip on top
// (sim/diff_drive.h).
#pragma once

#include "robot/description.h"
#include "robot/pose.h"

namespace robocop::robot {

struct WheelState {
  double left_radps = 0.0;
  double right_radps = 0.0;
};

// Body velocity from wheel speeds: v [m/s] forward, omega [rad/s] counter-clockwise.
struct BodyVelocity {
  double v_mps = 0.0;
  double omega_radps = 0.0;
};
BodyVelocity body_velocity(const RobotDescription& robot, const WheelState& wheels);

// Wheel angular speeds that realise a body velocity (inverse kinematics).
WheelState wheels_for(const RobotDescription& robot, double v_mps, double omega_radps);

// Moves `wheels` toward the commanded duties over dt (the motors' lag).
void step_wheels(const RobotDescription& robot, WheelState& wheels, double duty_left, double duty_right,
                 double dt_s);

// step_wheels(), then the pose reached from `pose` after dt at the new speeds.
Pose step_diff_drive(const RobotDescription& robot, const Pose& pose, WheelState& wheels, double duty_left,
                     double duty_right, double dt_s);

// Exact integration of constant body velocity over dt.
Pose integrate_pose(const Pose& pose, const BodyVelocity& vel, double dt_s);

}  // namespace robocop::robot
