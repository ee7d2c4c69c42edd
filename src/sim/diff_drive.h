// Differential-drive kinematics with first-order motor lag and optional slip.
//
// Each wheel's angular speed follows its commanded speed (duty · max speed)
// through a first-order lag with time constant tau: over a step dt,
// w += (w_cmd − w) · (1 − exp(−dt / tau)) (tau = 0 means no lag). Slip scales
// each wheel's ground speed by (1 + slip_noise · N(0,1)) for that step. The
// pose is then integrated exactly for constant wheel speeds over the step:
// a straight segment when both wheels turn alike, otherwise an arc of radius
// v / omega about the instantaneous centre of rotation.
// Duties outside [-1, 1] are clamped; non-finite duties are treated as 0.
#pragma once

#include "common/rng.h"
#include "sim/arena.h"
#include "sim/arena_geometry.h"

namespace robocop::sim {

struct WheelState {
  double left_radps = 0.0;
  double right_radps = 0.0;
};

// Body velocity from wheel speeds: v [m/s] forward, omega [rad/s] counter-clockwise.
struct BodyVelocity {
  double v_mps = 0.0;
  double omega_radps = 0.0;
};
BodyVelocity body_velocity(const RobotParams& robot, const WheelState& wheels);

// Wheel angular speeds that realise a body velocity (inverse kinematics).
WheelState wheels_for(const RobotParams& robot, double v_mps, double omega_radps);

// Moves `wheels` toward the commanded duties over dt (lag), then returns the
// pose reached from `pose` after dt. `rng` is used only if slip_noise > 0.
Pose step_diff_drive(const RobotParams& robot, const Pose& pose, WheelState& wheels,
                     double duty_left, double duty_right, double dt_s, Rng* rng);

// Exact integration of constant body velocity over dt.
Pose integrate_pose(const Pose& pose, const BodyVelocity& vel, double dt_s);

}  // namespace robocop::sim
