#include "control/odometry.h"

#include <cmath>

namespace robocop::control {

void Odometry::advance(double time_s, double duty_left, double duty_right) {
  if (!started_) {
    started_ = true;
    time_s_ = time_s;
    return;
  }
  const double dt = time_s - time_s_;
  time_s_ = time_s;
  if (!(dt > 0)) return;
  const robot::Pose before = pose_;
  pose_ = robot::step_diff_drive(robot_, pose_, wheels_, duty_left, duty_right, dt);
  distance_m_ += std::hypot(pose_.x_m - before.x_m, pose_.y_m - before.y_m);
}

double Odometry::speed_mps() const { return robot::body_velocity(robot_, wheels_).v_mps; }
double Odometry::turn_rate_radps() const { return robot::body_velocity(robot_, wheels_).omega_radps; }

}  // namespace robocop::control
