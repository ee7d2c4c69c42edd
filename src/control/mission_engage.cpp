// The mission's engagement states: choose a confirmed criminal, turn to it,
// aim by the image, ask the fire interlock, verify the hit (or tackle it).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "control/line_sensors_follow.h"
#include "control/mission.h"

namespace robocop::control {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;  // [rad] per degree

bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

// "at 0.84 m" (vision's range to the aimed cylinder; "unranged" when unknown).
std::string range_text(double distance_m) {
  if (distance_m <= 0) return "unranged";
  char s[32];
  std::snprintf(s, sizeof s, "at %.2f m", distance_m);
  return s;
}
}  // namespace

Track& MissionController::engaged() { return tracker_.tracks()[static_cast<size_t>(track_)]; }

void MissionController::start_aim() {
  confirmations_ = 0;
  lost_frames_ = 0;
  enter(State::Aim);
}

void MissionController::start_verify() {
  verify_seen_ = verify_absent_ = 0;
  enter(State::Verify);
}

Command MissionController::step_choose() {
  track_ = choose_track();
  if (track_ < 0) {
    enter(State::Realign);
    return drive(0, 0);
  }
  tried_here_.push_back(track_);
  if (p_.trace) trace_choice();
  notify(MissionEventKind::Engage, track_, peek_ ? "peek" : "");
  enter(State::TurnTo);
  return drive(0, 0);
}

Command MissionController::step_turn_to(double in_state_s) {
  const Track& t = engaged();
  const robot::Pose& pose = odometry_.pose();
  const double heading = std::atan2(t.position_m.y - pose.y_m, t.position_m.x - pose.x_m);
  bool done = false;
  const Command cmd = turn_towards(heading, p_.turn_to_tolerance_deg * kDeg, done);
  if (done || in_state_s > p_.turn_to_timeout_s) start_aim();
  return cmd;
}

Command MissionController::step_aim(const Observation& obs, double in_state_s, bool& fire) {
  Track& t = engaged();
  if (t.is_hostage() || in_state_s > p_.aim_timeout_s) {
    if (p_.trace) std::fprintf(p_.trace, "%.3f gave up aiming at track %d\n", now_s_, track_);
    notify(MissionEventKind::GaveUp, track_, t.is_hostage() ? "seen as a hostage" : "aim timeout");
    enter(State::Choose);
    return drive(0, 0);
  }
  if (!new_perception_) return obs.last_command;  // between frames: as before (step() clears its fire)
  const vision::Target* aim = find_aimed(track_);
  if (!aim) return lose_sight();
  lost_frames_ = 0;
  const double box_centre = aim->x + aim->w / 2.0;
  const double err = camera_.bearing(box_centre);  // + = left of the gun's axis
  const bool centred = std::fabs(box_centre - camera_.cx()) <= p_.aim_centre_frac * aim->w &&
                       std::fabs(odometry_.turn_rate_radps()) < p_.aim_still_radps;
  confirmations_ = centred ? confirmations_ + 1 : 0;
  if (confirmations_ >= interlock_.min_confirmations) return ask_interlock(obs, *aim, t, fire);
  return aim_command(err, centred);
}

Command MissionController::lose_sight() {
  confirmations_ = 0;
  if (++lost_frames_ > p_.aim_lost_frames) {
    if (p_.trace) std::fprintf(p_.trace, "%.3f lost track %d from view\n", now_s_, track_);
    notify(MissionEventKind::LostSight, track_);
    enter(State::Choose);
  }
  return drive(0, 0);
}

Command MissionController::aim_command(double err, bool centred) const {
  double duty = std::clamp(p_.aim_gain * err * p_.aim_gain_scale, -p_.aim_max_duty, p_.aim_max_duty);
  if (!centred && std::fabs(duty) < p_.aim_min_duty) duty = std::copysign(p_.aim_min_duty, err);
  if (centred) duty = 0;
  return drive(-duty, duty);
}

Command MissionController::ask_interlock(const Observation& obs, const vision::Target& aim, Track& t, bool& fire) {
  InterlockInput in;
  in.frame_age_s = obs.time_s - frame_time_s_;
  in.aim = &aim;
  in.confirmations = confirmations_;
  in.hostage_blobs = perception_.blobs_of(vision::ColourClass::Hostage);
  in.camera = &camera_;
  const InterlockVerdict v = p_.tackle ? check_tackle(interlock_, in) : check_shot(interlock_, in);
  last_reason_ = v.reason;
  if (!v.allowed) return refused(v.reason);
  if (p_.tackle) {
    tackle_start_m_ = odometry_.distance_m();
    tackle_length_m_ = std::max(0.0, aim.distance_m - p_.tackle_short_m + p_.tackle_push_m);
    notify(MissionEventKind::Tackle, track_, range_text(aim.distance_m));
    enter(State::TackleOut);
    return drive(0, 0);
  }
  fire = true;
  ++shots_;
  ++t.shots;
  notify(MissionEventKind::Fire, track_, range_text(aim.distance_m));
  start_verify();
  return drive(0, 0);
}

Command MissionController::refused(InterlockReason reason) {
  if (p_.trace) std::fprintf(p_.trace, "%.3f interlock refused track %d: %s\n", now_s_, track_, to_string(reason));
  ++refused_;
  ++refusals_[to_string(reason)];
  notify(MissionEventKind::Refused, track_, to_string(reason));
  // Blocked by a hostage: look again from a little further along the line.
  if (reason == InterlockReason::HostageInLineOfFire && !contains(pending_, track_)) pending_.push_back(track_);
  enter(State::Choose);  // not from here; perhaps from a later station
  return drive(0, 0);
}

Command MissionController::step_verify(double in_state_s) {
  if (in_state_s < p_.verify_wait_s || !new_perception_) return drive(0, 0);
  if (find_aimed(track_)) ++verify_seen_;
  else ++verify_absent_;
  if (verify_seen_ + verify_absent_ < p_.verify_frames) return drive(0, 0);
  Track& t = engaged();
  if (verify_absent_ >= p_.verify_frames - 1) {
    t.neutralised = true;
    notify(MissionEventKind::Neutralised, track_);
    pending_.erase(std::remove(pending_.begin(), pending_.end(), track_), pending_.end());
    enter(State::Choose);
  } else if (t.shots < p_.max_shots_per_target) {
    start_aim();
  } else {
    t.abandoned = true;
    if (p_.trace) std::fprintf(p_.trace, "%.3f abandoned track %d after %d shots\n", now_s_, track_, t.shots);
    notify(MissionEventKind::Abandoned, track_, "after " + std::to_string(t.shots) + " shots");
    enter(State::Choose);
  }
  return drive(0, 0);
}

Command MissionController::step_tackle_out(double in_state_s) {
  if (odometry_.distance_m() - tackle_start_m_ >= tackle_length_m_ || in_state_s > p_.tackle_out_timeout_s) {
    tackle_start_m_ = odometry_.distance_m();
    enter(State::TackleBack);
    return drive(0, 0);
  }
  return drive(p_.tackle_duty, p_.tackle_duty);
}

Command MissionController::step_tackle_back(double in_state_s, const Observation& obs) {
  // Back the way it came until the line is under the sensors again: the
  // odometry's length alone comes back short after a push (the wheels'
  // lag differs out and back), and a robot beside the line loses it.
  const double back = odometry_.distance_m() - tackle_start_m_;
  const bool home = back >= p_.tackle_home_min_frac * tackle_length_m_ && sensors_see_line(obs.line_sensors);
  if (home || back >= tackle_length_m_ + p_.tackle_overshoot_m || in_state_s > p_.tackle_back_timeout_s) {
    ++engaged().shots;
    start_verify();
    return drive(0, 0);
  }
  return drive(-p_.tackle_back_duty, -p_.tackle_back_duty);
}

const vision::Target* MissionController::find_aimed(int track) const {
  const Track& tr = tracker_.tracks()[static_cast<size_t>(track)];
  const robot::Pose& pose = odometry_.pose();
  const Vec2 cam = Vec2{pose.x_m, pose.y_m} + unit(pose.theta_rad) * robot_.camera.forward_m;
  const Vec2 rel = tr.position_m - cam;
  const double expected_bearing = wrap_angle(std::atan2(rel.y, rel.x) - pose.theta_rad);
  const double expected_dist = norm(rel);
  const vision::Target* best = nullptr;
  double best_err = p_.aim_match_bearing_deg * kDeg;
  for (const vision::Target& t : perception_.targets()) {
    if (t.kind != vision::ColourClass::Criminal) continue;
    const double err = std::fabs(wrap_angle(t.bearing_rad - expected_bearing));
    if (err >= best_err) continue;
    if (t.distance_m > 0 && std::fabs(t.distance_m - expected_dist) > p_.aim_match_distance_frac * expected_dist)
      continue;
    best = &t;
    best_err = err;
  }
  return best;
}

int MissionController::choose_track() const {
  // Of the criminals in reach, the one needing the smallest turn from the
  // present heading: a station's engagements sweep round instead of swinging
  // back and forth.
  const robot::Pose& pose = odometry_.pose();
  int best = -1;
  double best_turn = std::numeric_limits<double>::infinity();
  const auto& tracks = tracker_.tracks();
  for (size_t i = 0; i < tracks.size(); ++i) {
    const Track& t = tracks[i];
    if (!tracker_.confirmed_criminal(t) || t.neutralised || t.abandoned) continue;
    if (peek_) {
      if (!contains(pending_, static_cast<int>(i))) continue;
    } else if (t.last_seen_s < station_time_s_) {
      continue;  // not seen from this station: hidden, or a ghost
    }
    if (contains(tried_here_, static_cast<int>(i))) continue;
    const Vec2 rel = t.position_m - Vec2{pose.x_m, pose.y_m};
    if (norm(rel) >= p_.engage_range_m) continue;
    const double turn = std::fabs(wrap_angle(std::atan2(rel.y, rel.x) - pose.theta_rad));
    if (turn < best_turn) {
      best_turn = turn;
      best = static_cast<int>(i);
    }
  }
  return best;
}

void MissionController::prune_pending() {
  const robot::Pose& pose = odometry_.pose();
  const auto& tracks = tracker_.tracks();
  pending_.erase(std::remove_if(pending_.begin(), pending_.end(),
                                [&](int i) {
                                  const Track& t = tracks[static_cast<size_t>(i)];
                                  return t.neutralised || t.abandoned ||
                                         norm(t.position_m - Vec2{pose.x_m, pose.y_m}) >
                                             p_.engage_range_m + p_.pending_keep_margin_m;
                                }),
                 pending_.end());
}

void MissionController::trace_tracks() const {
  std::fprintf(p_.trace, "%.3f scanned at (%.3f, %.3f); criminal tracks:", now_s_, odometry_.pose().x_m,
               odometry_.pose().y_m);
  const auto& tracks = tracker_.tracks();
  for (size_t i = 0; i < tracks.size(); ++i) {
    const Track& t = tracks[i];
    if (t.criminal_votes == 0) continue;
    std::fprintf(p_.trace, " [%zu (%.2f, %.2f) %d/%d%s%s]", i, t.position_m.x, t.position_m.y, t.criminal_votes,
                 t.hostage_votes, t.neutralised ? " down" : "", t.abandoned ? " abandoned" : "");
  }
  std::fprintf(p_.trace, "\n");
}

void MissionController::trace_choice() const {
  const Track& t = tracker_.tracks()[static_cast<size_t>(track_)];
  std::fprintf(p_.trace, "%.3f choose track %d at (%.3f, %.3f) votes %d/%d%s from (%.3f, %.3f)\n", now_s_, track_,
               t.position_m.x, t.position_m.y, t.criminal_votes, t.hostage_votes, peek_ ? " peek" : "",
               odometry_.pose().x_m, odometry_.pose().y_m);
}

}  // namespace robocop::control
