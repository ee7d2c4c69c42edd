#include "sim/simulation.h"

#include <chrono>
#include <cmath>

#include "sim/footprint.h"
#include "sim/line_sensor_model.h"
#include "sim/shooter.h"

namespace robocop::sim {

namespace {
std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t stream) {
  return seed * 0x9E3779B97F4A7C15ull + stream * 0xD1B54A32D192ED03ull + 1;
}

constexpr double kContactRelease_m = 0.01;

bool segments_cross(Vec2 p0, Vec2 p1, Vec2 q0, Vec2 q1) {
  const Vec2 r = p1 - p0, s = q1 - q0;
  const double den = cross(r, s);
  if (std::fabs(den) < 1e-15) return false;
  const double t = cross(q0 - p0, s) / den, u = cross(q0 - p0, r) / den;
  return t >= 0 && t <= 1 && u >= 0 && u <= 1;
}
}  // namespace

Simulation::Simulation(Arena arena, SimOptions options)
    : world_(std::move(arena)),
      options_(options),
      dt_s_(1.0 / options.physics_hz),
      camera_rng_(stream_seed(options.seed, 1)),
      sensor_rng_(stream_seed(options.seed, 2)),
      slip_rng_(stream_seed(options.seed, 3)),
      aim_rng_(stream_seed(options.seed, 4)) {
  const Arena& a = world_.arena();
  if (options_.render) {
    const double eye = a.robot.camera.stereo ? a.robot.camera.baseline_m / 2 : 0.0;
    left_eye_ = std::make_unique<CameraRenderer>(world_, a.robot.camera, eye);
    if (a.robot.camera.stereo) right_eye_ = std::make_unique<CameraRenderer>(world_, a.robot.camera, -eye);
  }
  pose_ = start_pose(a, world_.line());
  for (const FlatTarget& t : world_.targets())
    targets_.push_back({t.target.position_m, t.target.kind, false, t.target.glossy});
  record_.target_states.assign(targets_.size(), TargetState::Standing);
  rounds_left_ = a.robot.shooter.magazine;
}

int Simulation::fire_now() {
  const robot::ShooterParams& gun = world_.arena().robot.shooter;
  const double t = time_s();
  if (rounds_left_ <= 0 || t - last_shot_s_ < gun.cooldown_s) return -1;
  --rounds_left_;
  ++shots_fired_;
  last_shot_s_ = t;
  ShotRecord shot = fly_projectile(world_, targets_, pose_, draw_aim_error_rad(gun, aim_rng_), t);
  if (shot.hit_target >= 0 && !targets_[static_cast<size_t>(shot.hit_target)].fallen) {  // a fallen one only stops it
    targets_[static_cast<size_t>(shot.hit_target)].fallen = true;
    record_.target_states[static_cast<size_t>(shot.hit_target)] = TargetState::Shot;
  }
  record_.shots.push_back(shot);
  return static_cast<int>(record_.shots.size()) - 1;
}

void Simulation::move_body(const ActuatorOutputs& out, TickInfo& info) {
  const robot::RobotDescription& robot = world_.arena().robot;
  WheelState wheels = wheels_;
  const Pose next = step_diff_drive(robot, pose_, wheels, out.left, out.right, dt_s_,
                                    robot.slip_noise > 0 ? &slip_rng_ : nullptr);
  const Footprint fp = footprint_at(robot, next);
  if (first_wall_touched(fp, world_.walls()) >= 0) {
    if (!in_contact_) {
      ++collisions_;
      record_.collisions_m.push_back({next.x_m, next.y_m});
      info.collision = true;
    }
    in_contact_ = true;
    // Advance as far as the wall allows (bisection on the fraction of the step).
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 8; ++i) {
      const double mid = (lo + hi) / 2;
      const Pose p{pose_.x_m + (next.x_m - pose_.x_m) * mid, pose_.y_m + (next.y_m - pose_.y_m) * mid,
                   wrap_angle(pose_.theta_rad + wrap_angle(next.theta_rad - pose_.theta_rad) * mid)};
      if (first_wall_touched(footprint_at(robot, p), world_.walls()) >= 0) hi = mid;
      else lo = mid;
    }
    if (lo > 0) {
      pose_ = {pose_.x_m + (next.x_m - pose_.x_m) * lo, pose_.y_m + (next.y_m - pose_.y_m) * lo,
               wrap_angle(pose_.theta_rad + wrap_angle(next.theta_rad - pose_.theta_rad) * lo)};
    }
    wheels_ = {};  // the motors stall against the wall
    return;
  }
  // A contact episode ends once the robot is clear of every wall by kContactRelease_m.
  if (in_contact_) {
    Footprint grown = fp;
    grown.half_length_m += kContactRelease_m;
    grown.half_width_m += kContactRelease_m;
    in_contact_ = first_wall_touched(grown, world_.walls()) >= 0;
  }
  const double speed = std::fabs(body_velocity(robot, wheels).v_mps);
  const double r = world_.arena().target_diameter_m / 2;
  bool blocked = false;
  for (size_t i = 0; i < targets_.size(); ++i) {
    if (targets_[i].fallen || !touches_circle(fp, targets_[i].position_m, r)) continue;
    if (speed > robot.tackle_speed_mps) {
      targets_[i].fallen = true;
      record_.target_states[i] = TargetState::Tackled;
      info.tackled = static_cast<int>(i);
    } else {
      blocked = true;
    }
  }
  if (blocked) {
    wheels_ = {};
    return;
  }
  wheels_ = wheels;
  pose_ = next;
}

void Simulation::check_doors(const Pose& before, TickInfo& info) {
  const Arena& a = world_.arena();
  if (rooms_completed_ >= static_cast<int>(a.rooms.size())) return;
  const Room& room = a.rooms[static_cast<size_t>(rooms_completed_)];
  const Vec2 c = door_centre(room, room.exit);
  const Vec2 n = inward_normal(room.exit.wall);
  const Vec2 along{-n.y, n.x};
  const Vec2 half = along * (room.exit.width_m / 2);
  if (segments_cross({before.x_m, before.y_m}, {pose_.x_m, pose_.y_m}, c - half, c + half) &&
      dot(Vec2{pose_.x_m, pose_.y_m} - c, n) < 0) {
    info.room_completed = rooms_completed_;
    ++rooms_completed_;
    if (rooms_completed_ == static_cast<int>(a.rooms.size())) {
      finished_ = true;
      ended_ = true;
      end_reason_ = "finished";
    }
  }
}

// Frame k of the camera is due at the first tick at or after k / rate_hz
// (ticks rounded to nearest): at 30 Hz and 120 Hz physics, every 4th tick
// from tick 0; a camera faster than the physics renders every tick.
bool Simulation::frame_due() const {
  const double ticks_per_frame = options_.physics_hz / world_.arena().robot.camera.rate_hz;
  return tick_ >= std::llround(static_cast<double>(frames_) * ticks_per_frame);
}

bool Simulation::tick(robot::Controller& controller, Actuation& actuation, TickInfo& info) {
  if (ended_) return false;
  info = TickInfo{};
  info.tick = tick_;
  const double t = time_s();
  info.time_s = t;

  robot::Observation obs;
  obs.time_s = t;
  const bool stopped = options_.camera_stops_at_s >= 0 && t >= options_.camera_stops_at_s;
  const bool frozen = options_.camera_freezes_at_s >= 0 && t >= options_.camera_freezes_at_s && !frame_.empty();
  if (options_.render && !stopped && frame_due()) {
    if (!frozen) {
      const double yaw_rate = robot::body_velocity(world_.arena().robot, wheels_).omega_radps;
      left_eye_->render(pose_, targets_, camera_rng_, frame_, nullptr, yaw_rate);
      if (right_eye_) right_eye_->render(pose_, targets_, camera_rng_, frame_right_, nullptr, yaw_rate);
    }
    frame_time_s_ = t;
    ++frames_;
    obs.new_frame = true;
    info.new_frame = true;
  }
  if (!frame_.empty()) {
    obs.frame = &frame_;
    obs.frame_time_s = frame_time_s_;
    if (right_eye_) obs.frame_right = &frame_right_;
  }
  const LineSensorReadings analog = read_line_sensors(world_, pose_, sensor_rng_);
  const ActuatorOutputs out = actuation.advance(t, analog);
  obs.line_sensors = actuation.reported_sensors();
  obs.last_command = last_command_;
  info.line_sensors = obs.line_sensors;
  info.actuators = out;

  const robot::Command cmd = controller.step(obs);
  actuation.command(cmd, t);
  last_command_ = cmd;
  info.command = cmd;

  if (out.fire) info.shot = fire_now();
  const Pose before = pose_;
  move_body(out, info);
  check_doors(before, info);
  record_.trajectory.push_back(pose_);
  info.pose = pose_;
  info.wheels = wheels_;
  ++tick_;
  if (!ended_ && cmd.halt) {
    ended_ = true;
    end_reason_ = "controller halted: " + (cmd.halt_reason.empty() ? std::string("no reason given") : cmd.halt_reason);
  }
  if (!ended_ && time_s() >= world_.arena().rules.time_limit_s) {
    ended_ = true;
    end_reason_ = "time limit";
  }
  return true;
}

RunResult Simulation::run(robot::Controller& controller, Actuation& actuation, const TickCallback& on_tick) {
  const auto start = std::chrono::steady_clock::now();
  TickInfo info;
  while (tick(controller, actuation, info))
    if (on_tick) on_tick(info, *this);
  RunResult r = result();
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

RunResult Simulation::result() const {
  RunResult r;
  Outcome& o = r.outcome;
  for (size_t i = 0; i < targets_.size(); ++i) {
    const bool down = record_.target_states[i] != TargetState::Standing;
    if (targets_[i].kind == TargetKind::Criminal) {
      ++o.criminals_total;
      if (down) ++o.criminals_down;
    } else {
      ++o.hostages_total;
      if (down) ++o.hostages_harmed;
    }
  }
  o.collisions = collisions_;
  o.finished = finished_;
  o.sim_time_s = time_s();
  r.score = score_run(world_.arena().rules, o);
  r.shots_fired = shots_fired_;
  r.rooms_completed = rooms_completed_;
  r.rooms_total = static_cast<int>(world_.arena().rooms.size());
  r.end_reason = ended_ ? end_reason_ : "running";
  r.ticks = tick_;
  r.frames = frames_;
  r.record = record_;
  return r;
}

}  // namespace robocop::sim
