#include "robot/diff_drive.h"

#include <algorithm>
#include <cmath>

#include "common/vec2.h"

namespace robocop::robot {

namespace {
// Below this heading change over a step [rad] the arc formula loses precision
// (v / omega blows up); the straight midpoint form is exact to second order.
constexpr double kStraightTurn_rad = 1e-9;
}  // namespace

BodyVelocity body_velocity(const RobotDescription& robot, const WheelState& w) {
  return {robot.wheel_radius_m * (w.right_radps + w.left_radps) / 2.0,
          robot.wheel_radius_m * (w.right_radps - w.left_radps) / robot.wheel_separation_m};
}

WheelState wheels_for(const RobotDescription& robot, double v_mps, double omega_radps) {
  const double half = omega_radps * robot.wheel_separation_m / 2.0;
  return {(v_mps - half) / robot.wheel_radius_m, (v_mps + half) / robot.wheel_radius_m};
}

Pose integrate_pose(const Pose& p, const BodyVelocity& vel, double dt) {
  const double dtheta = vel.omega_radps * dt;
  Pose out = p;
  if (std::fabs(dtheta) < kStraightTurn_rad) {
    const double mid = p.theta_rad + dtheta / 2.0;
    out.x_m += vel.v_mps * dt * std::cos(mid);
    out.y_m += vel.v_mps * dt * std::sin(mid);
  } else {
    const double radius = vel.v_mps / vel.omega_radps;
    out.x_m += radius * (std::sin(p.theta_rad + dtheta) - std::sin(p.theta_rad));
    out.y_m -= radius * (std::cos(p.theta_rad + dtheta) - std::cos(p.theta_rad));
  }
  out.theta_rad = wrap_angle(p.theta_rad + dtheta);
  return out;
}

void step_wheels(const RobotDescription& robot, WheelState& wheels, double duty_left, double duty_right,
                 double dt) {
  const auto sanitize = [](double d) { return std::isfinite(d) ? std::clamp(d, -1.0, 1.0) : 0.0; };
  const double target_l = sanitize(duty_left) * robot.max_wheel_speed_radps;
  const double target_r = sanitize(duty_right) * robot.max_wheel_speed_radps;
  const double k = robot.motor_time_constant_s > 0 ? 1.0 - std::exp(-dt / robot.motor_time_constant_s) : 1.0;
  wheels.left_radps += (target_l - wheels.left_radps) * k;
  wheels.right_radps += (target_r - wheels.right_radps) * k;
}

Pose step_diff_drive(const RobotDescription& robot, const Pose& pose, WheelState& wheels, double duty_left,
                     double duty_right, double dt) {
  step_wheels(robot, wheels, duty_left, duty_right, dt);
  return integrate_pose(pose, body_velocity(robot, wheels), dt);
}

}  // namespace robocop::robot
