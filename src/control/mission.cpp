#include "control/mission.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "control/line_sensors_follow.h"

namespace robocop::control {

namespace {
constexpr double kFullTurnRad = 2 * std::numbers::pi;
constexpr double kDeg = std::numbers::pi / 180.0;  // [rad] per degree
}  // namespace

const char* MissionController::state_name(State s) {
  switch (s) {
    case State::Start: return "start";
    case State::Search: return "search";
    case State::Follow: return "follow";
    case State::Settle: return "settle";
    case State::Scan: return "scan";
    case State::Choose: return "choose";
    case State::TurnTo: return "turn-to";
    case State::Aim: return "aim";
    case State::Verify: return "verify";
    case State::TackleOut: return "tackle-out";
    case State::TackleBack: return "tackle-back";
    case State::Realign: return "realign";
    case State::Halted: return "halted";
  }
  return "?";
}

const char* to_string(MissionEventKind kind) {
  switch (kind) {
    case MissionEventKind::State: return "state";
    case MissionEventKind::Engage: return "engage";
    case MissionEventKind::Fire: return "fire";
    case MissionEventKind::Tackle: return "tackle";
    case MissionEventKind::Refused: return "refused";
    case MissionEventKind::LostSight: return "lost_sight";
    case MissionEventKind::GaveUp: return "gave_up";
    case MissionEventKind::Neutralised: return "neutralised";
    case MissionEventKind::Abandoned: return "abandoned";
    case MissionEventKind::Halt: return "halt";
  }
  return "?";
}

MissionController::MissionController(const vision::ColourSet& colours, const vision::CameraModel& camera,
                                     const robot::RobotDescription& robot, std::unique_ptr<LineFollower> follower,
                                     MissionParams params, InterlockParams interlock)
    : perception_(colours, camera),
      camera_(camera),
      robot_(robot),
      follower_(std::move(follower)),
      p_(params),
      interlock_(interlock),
      odometry_(robot),
      tracker_(TrackerParams{.camera_forward_m = robot.camera.forward_m}) {
  if (!follower_) throw std::invalid_argument("MissionController: a line follower is required");
  transitions_.emplace_back(0.0, state_);
}

void MissionController::enter(State s) {
  if (p_.trace) std::fprintf(p_.trace, "%.3f state %s\n", now_s_, state_name(s));
  state_ = s;
  state_since_s_ = now_s_;
  transitions_.emplace_back(now_s_, s);
  notify(MissionEventKind::State);
}

void MissionController::notify(MissionEventKind kind, int track, std::string detail) const {
  if (!observer_) return;
  observer_->on_event(MissionEvent{kind, now_s_, state_name(state_), track, std::move(detail)});
}

void MissionController::notify_frame(std::span<const vision::Target> targets) const {
  if (!observer_) return;
  const bool engaging = (state_ == State::Aim || state_ == State::Verify) && track_ >= 0;
  observer_->on_frame(MissionFrame{now_s_, targets, &line_mask_, engaging ? find_aimed(track_) : nullptr,
                                   state_name(state_)});
}

Command MissionController::drive(double left, double right) const {
  Command c;
  c.left = std::clamp(left, -1.0, 1.0);
  c.right = std::clamp(right, -1.0, 1.0);
  return c;
}

Command MissionController::halt(const std::string& why) {
  if (state_ != State::Halted) {
    halt_reason_ = why;
    enter(State::Halted);
    notify(MissionEventKind::Halt, -1, why);
  }
  Command c;
  c.halt = true;
  c.halt_reason = halt_reason_;
  return c;
}

Command MissionController::step(const Observation& obs) {
  now_s_ = obs.time_s;
  odometry_.advance(obs.time_s, obs.last_command.left, obs.last_command.right);
  if (state_ == State::Halted) return halt(halt_reason_);

  std::string fault;
  if (!check_frames(obs, fault)) return halt(fault);
  try {
    perceive(obs);
  } catch (const std::exception& e) {
    return halt(std::string("vision failed: ") + e.what());
  }
  if (line_lost_since_s_ >= 0 && now_s_ - line_lost_since_s_ > p_.line_lost_timeout_s) return halt("line lost");

  bool fire = false;
  Command cmd = step_state(obs, now_s_ - state_since_s_, fire);
  // The one place a trigger pull is decided: the interlock verdict in aim, now.
  cmd.fire = fire;
  return cmd;
}

Command MissionController::step_state(const Observation& obs, double in_state_s, bool& fire) {
  switch (state_) {
    case State::Start: return step_start(in_state_s, obs);
    case State::Search: return step_search(in_state_s, obs);
    case State::Follow: return step_follow(obs);
    case State::Settle: return step_settle();
    case State::Scan: return step_scan();
    case State::Choose: return step_choose();
    case State::TurnTo: return step_turn_to(in_state_s);
    case State::Aim: return step_aim(obs, in_state_s, fire);
    case State::Verify: return step_verify(in_state_s);
    case State::TackleOut: return step_tackle_out(in_state_s);
    case State::TackleBack: return step_tackle_back(in_state_s, obs);
    case State::Realign: return step_realign(in_state_s);
    case State::Halted: break;
  }
  return halt(halt_reason_);
}

void MissionController::follow_from_here() {
  follower_->reset();
  line_lost_since_s_ = -1.0;
  enter(State::Follow);
}

Command MissionController::step_start(double in_state_s, const Observation& obs) {
  // The robot is put down on the line: its sensors must see it (a camera
  // alone can take a lit wall for the line).
  if (in_state_s < p_.start_wait_s) return drive(0, 0);
  if (sensors_see_line(obs.line_sensors)) {
    follow_from_here();
    return drive(0, 0);
  }
  search_turned_ = 0.0;
  scan_last_heading_ = odometry_.pose().theta_rad;
  enter(State::Search);
  return drive(0, 0);
}

Command MissionController::step_search(double in_state_s, const Observation& obs) {
  line_lost_since_s_ = -1.0;  // searching is not "lost"
  if (sensors_see_line(obs.line_sensors)) {
    follow_from_here();
    return drive(0, 0);
  }
  search_turned_ += std::fabs(wrap_angle(odometry_.pose().theta_rad - scan_last_heading_));
  scan_last_heading_ = odometry_.pose().theta_rad;
  if (search_turned_ >= kFullTurnRad || in_state_s > p_.search_timeout_s) return halt("no line visible at the start");
  return drive(-p_.scan_duty, p_.scan_duty);
}

Command MissionController::step_follow(const Observation& obs) {
  const Command cmd = follow_line(obs);
  if (!station_due()) return cmd;
  peek_ = odometry_.distance_m() - last_scan_m_ < p_.station_spacing_m && !pending_.empty();
  enter(State::Settle);
  return drive(0, 0);
}

bool MissionController::station_due() {
  const double travelled = odometry_.distance_m();
  prune_pending();
  const double spacing = pending_.empty() ? p_.station_spacing_m : p_.peek_spacing_m;
  return travelled >= p_.first_station_m && travelled - last_station_m_ >= spacing &&
         travelled - last_door_near_m_ >= p_.door_clearance_m && line_lost_since_s_ < 0 &&
         follower_->station_allowed();
}

Command MissionController::step_settle() {
  if (std::fabs(odometry_.speed_mps()) < p_.settled_mps && std::fabs(odometry_.turn_rate_radps()) < p_.settled_radps)
    begin_station();
  return drive(0, 0);
}

void MissionController::begin_station() {
  station_heading_ = odometry_.pose().theta_rad;
  scan_last_heading_ = station_heading_;
  scan_turned_ = 0.0;
  tried_here_.clear();
  last_station_m_ = odometry_.distance_m();
  station_time_s_ = now_s_;
  if (peek_) {
    enter(State::Choose);  // a peek: only the pending criminals, no full turn
  } else {
    last_scan_m_ = last_station_m_;
    enter(State::Scan);
  }
}

Command MissionController::step_scan() {
  scan_turned_ += wrap_angle(odometry_.pose().theta_rad - scan_last_heading_);
  scan_last_heading_ = odometry_.pose().theta_rad;
  if (scan_turned_ >= kFullTurnRad - p_.scan_short_deg * kDeg) {
    if (p_.trace) trace_tracks();
    enter(State::Choose);
    return drive(0, 0);
  }
  return drive(-p_.scan_duty, p_.scan_duty);
}

Command MissionController::step_realign(double in_state_s) {
  bool done = false;
  const Command cmd = turn_towards(station_heading_, p_.realign_tolerance_deg * kDeg, done);
  if (done || in_state_s > p_.realign_timeout_s) follow_from_here();
  return cmd;
}

Command MissionController::follow_line(const Observation& obs) {
  const Steer s = follower_->update(line_input(obs));
  if (observer_) observer_->on_steer(now_s_, s);
  if (!s.line_seen) {
    if (line_lost_since_s_ < 0) {
      line_lost_since_s_ = now_s_;
      coast_from_m_ = odometry_.distance_m();
    }
    // The line ends at each exit door's centre: first carry straight on
    // through the door; only then let the follower search.
    if (state_ == State::Follow && follower_->line_ends_at_doors() && odometry_.distance_m() - coast_from_m_ < p_.coast_m)
      return drive(p_.cruise_duty * p_.coast_duty_frac, p_.cruise_duty * p_.coast_duty_frac);
  } else {
    line_lost_since_s_ = -1.0;
  }
  const double fwd = s.forward * p_.cruise_duty, turn = s.turn * p_.turn_duty;
  return drive(fwd - turn, fwd + turn);
}

Command MissionController::turn_towards(double heading, double tolerance, bool& done) const {
  const double err = wrap_angle(heading - odometry_.pose().theta_rad);
  done = std::fabs(err) < tolerance && std::fabs(odometry_.turn_rate_radps()) < p_.turn_done_radps;
  if (done) return drive(0, 0);
  double duty = std::clamp(p_.turn_gain * err, -p_.turn_max_duty, p_.turn_max_duty);
  if (std::fabs(duty) < p_.turn_min_duty) duty = std::copysign(p_.turn_min_duty, err);
  return drive(-duty, duty);
}

}  // namespace robocop::control
