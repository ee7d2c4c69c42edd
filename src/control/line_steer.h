// From a line follower's Steer to wheel duties, shared by the mission and tests.
//
// Model: differential drive. forward ∈ [-1, 1] scales the cruise duty, turn ∈
// [-1, 1] (+ = left, counter-clockwise) adds a differential duty:
//   left  = forward · cruise_duty − turn · turn_duty
//   right = forward · cruise_duty + turn · turn_duty
// Both wheels are clamped to [-1, 1]; non-finite inputs give a stop (0, 0).
// Guarantees: pure, no allocation; a positive turn never makes the left wheel
// faster than the right one.
#pragma once

#include <algorithm>
#include <cmath>

#include "robot/controller.h"
#include "control/line_following.h"

namespace robocop::control {

inline robot::Command steer_to_command(const Steer& s, double cruise_duty, double turn_duty) {
  robot::Command c;
  if (!std::isfinite(s.forward) || !std::isfinite(s.turn) || !std::isfinite(cruise_duty) ||
      !std::isfinite(turn_duty))
    return c;
  const double f = std::clamp(s.forward, -1.0, 1.0) * cruise_duty;
  const double t = std::clamp(s.turn, -1.0, 1.0) * turn_duty;
  c.left = std::clamp(f - t, -1.0, 1.0);
  c.right = std::clamp(f + t, -1.0, 1.0);
  return c;
}

}  // namespace robocop::control
