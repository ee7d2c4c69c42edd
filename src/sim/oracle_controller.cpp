#include "sim/oracle_controller.h"

#include <algorithm>
#include <numbers>
#include <cmath>

namespace robocop::sim {

namespace {
constexpr double kCruise_mps = 0.32;
constexpr double kLookahead_m = 0.14;
constexpr double kAimTolerance_rad = 0.15 * std::numbers::pi / 180.0;
constexpr double kRealignTolerance_rad = 1.5 * std::numbers::pi / 180.0;
constexpr double kTurnGain = 6.0;          // [1/s]
constexpr double kMaxTurn_radps = 3.0;
}  // namespace

OracleController::OracleController(const Simulation& sim)
    : sim_(sim),
      shots_at_(sim.targets().size(), 0),
      given_up_(sim.targets().size(), false),
      min_s_(sim.targets().size(), 0.0) {
  choose_next_stop();
}

robot::Command OracleController::drive(double v, double omega) const {
  const robot::RobotDescription& robot = sim_.world().arena().robot;
  const WheelState w = wheels_for(robot, v, omega);
  double l = w.left_radps / robot.max_wheel_speed_radps, r = w.right_radps / robot.max_wheel_speed_radps;
  const double m = std::max(std::fabs(l), std::fabs(r));
  if (m > 1.0) { l /= m; r /= m; }
  robot::Command c;
  c.left = l;
  c.right = r;
  return c;
}

double OracleController::line_heading(size_t i) const {
  const auto& pts = sim_.world().line().points;
  const size_t a = std::min(i, pts.size() - 2);
  const Vec2 d = pts[a + 1] - pts[a];
  return std::atan2(d.y, d.x);
}

size_t OracleController::advance_progress() {
  const auto& pts = sim_.world().line().points;
  const Vec2 p{sim_.pose().x_m, sim_.pose().y_m};
  size_t best = progress_;
  double best_d = norm(pts[progress_] - p);
  const size_t end = std::min(pts.size(), progress_ + 80);  // search 0.4 m ahead
  for (size_t i = progress_; i < end; ++i) {
    const double d = norm(pts[i] - p);
    if (d < best_d) { best_d = d; best = i; }
  }
  progress_ = best;
  return best;
}

void OracleController::choose_next_stop() {
  const auto& targets = sim_.world().targets();
  std::vector<bool> standing(targets.size());
  for (size_t i = 0; i < targets.size(); ++i) standing[i] = !sim_.targets()[i].fallen;
  stop_.reset();
  stop_target_.reset();
  const double s_now = sim_.world().line().s_m[progress_];
  for (size_t i = 0; i < targets.size(); ++i) {
    if (targets[i].target.kind != TargetKind::Criminal || !standing[i] || given_up_[i]) continue;
    auto plan = plan_shot(sim_.world().arena(), sim_.world().line(), targets, static_cast<int>(i), standing,
                          std::max(s_now - 0.01, min_s_[i]));
    if (!plan) continue;
    if (!stop_ || plan->s_m < stop_->s_m) {
      stop_ = plan;
      stop_target_ = static_cast<int>(i);
    }
  }
}

robot::Command OracleController::follow(double speed_cap) {
  const auto& line = sim_.world().line();
  const Pose& pose = sim_.pose();
  const size_t i = advance_progress();
  const size_t ahead = static_cast<size_t>(kLookahead_m / kLineStep_m);
  Vec2 goal;
  if (i + ahead < line.points.size()) {
    goal = line.points[i + ahead];
  } else {  // past the end: keep going straight out of the last door
    const size_t n = line.points.size();
    const Vec2 d = line.points[n - 1] - line.points[n - 2];
    goal = line.points[n - 1] + d * (1.0 / norm(d)) * (kLookahead_m + 0.3);
  }
  const Vec2 rel = rotate(goal - Vec2{pose.x_m, pose.y_m}, -pose.theta_rad);
  const double l2 = dot(rel, rel);
  const double curvature = l2 > 1e-9 ? 2.0 * rel.y / l2 : 0.0;
  double v = std::min(speed_cap, kCruise_mps / (1.0 + 0.12 * std::fabs(curvature)));
  if (rel.x < 0) v = 0.05;  // goal behind: turn round slowly
  return drive(v, v * curvature);
}

robot::Command OracleController::step(const robot::Observation& obs) {
  now_s_ = obs.time_s;
  const auto set_phase = [&](Phase p) { phase_ = p; phase_since_s_ = now_s_; };
  const Pose& pose = sim_.pose();
  const double speed = std::fabs(body_velocity(sim_.world().arena().robot, sim_.wheels()).v_mps);
  const double spin = std::fabs(body_velocity(sim_.world().arena().robot, sim_.wheels()).omega_radps);

  switch (phase_) {
    case Phase::Follow: {
      if (!stop_) return follow(kCruise_mps);
      const double to_go = stop_->s_m - sim_.world().line().s_m[progress_];
      if (to_go <= 0.003) {
        set_phase(Phase::Settle);
        return drive(0, 0);
      }
      // Approach the stop slowly enough to halt on it.
      return follow(std::clamp(to_go * 2.5, 0.04, kCruise_mps));
    }
    case Phase::Settle:
      if (speed < 0.005 && spin < 0.02) set_phase(Phase::Aim);
      return drive(0, 0);
    case Phase::Aim: {
      const Vec2 c = sim_.world().targets()[static_cast<size_t>(*stop_target_)].target.position_m;
      const double aim = std::atan2(c.y - pose.y_m, c.x - pose.x_m);
      const double err = wrap_angle(aim - pose.theta_rad);
      if (std::fabs(err) < kAimTolerance_rad && spin < 0.01) {
        std::vector<bool> standing(sim_.targets().size());
        for (size_t i = 0; i < standing.size(); ++i) standing[i] = !sim_.targets()[i].fallen;
        const bool clear = line_of_fire_clear(sim_.world().arena(), sim_.world().targets(), *stop_target_,
                                              standing, {pose.x_m, pose.y_m});
        if (!clear || sim_.rounds_left() == 0) {
          // Not clear from where it actually stopped: try further along the line.
          if (clear) given_up_[static_cast<size_t>(*stop_target_)] = true;
          min_s_[static_cast<size_t>(*stop_target_)] = sim_.world().line().s_m[progress_] + 0.01;
          set_phase(Phase::Realign);
          return drive(0, 0);
        }
        ++shots_at_[static_cast<size_t>(*stop_target_)];
        set_phase(Phase::AwaitHit);
        robot::Command shoot = drive(0, 0);
        shoot.fire = true;
        return shoot;
      }
      const double omega = std::clamp(kTurnGain * err, -kMaxTurn_radps, kMaxTurn_radps);
      // Small errors: a floor on the turn rate beats the motors' dead time.
      return drive(0, std::fabs(omega) < 0.05 ? std::copysign(0.05, err) : omega);
    }
    case Phase::AwaitHit: {
      const auto idx = static_cast<size_t>(*stop_target_);
      const double cooldown = sim_.world().arena().robot.shooter.cooldown_s;
      if (now_s_ - phase_since_s_ < cooldown + 0.02) return drive(0, 0);
      if (!sim_.targets()[idx].fallen) {
        if (shots_at_[idx] < kMaxShotsPerTarget) {
          set_phase(Phase::Aim);
          return drive(0, 0);
        }
        given_up_[idx] = true;
      }
      set_phase(Phase::Realign);
      return drive(0, 0);
    }
    case Phase::Realign: {
      const double err = wrap_angle(line_heading(progress_ + 4) - pose.theta_rad);
      if (std::fabs(err) < kRealignTolerance_rad) {
        choose_next_stop();
        set_phase(Phase::Follow);
        return follow(0.05);
      }
      return drive(0, std::clamp(kTurnGain * err, -kMaxTurn_radps, kMaxTurn_radps));
    }
    case Phase::Exit:
      return follow(kCruise_mps);
  }
  return drive(0, 0);
}

}  // namespace robocop::sim
