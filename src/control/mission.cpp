#include "control/mission.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace robocop::control {

namespace {
constexpr double kTwoPi = 6.283185307179586;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::uint64_t frame_hash(const cv::Mat& m) {
  std::uint64_t h = 1469598103934665603ull;
  for (int y = 0; y < m.rows; y += 7) {
    const std::uint8_t* row = m.ptr<std::uint8_t>(y);
    const int n = m.cols * m.channels();
    for (int i = y % 13; i < n; i += 13) h = (h ^ row[i]) * 1099511628211ull;
  }
  return h;
}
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

MissionController::MissionController(const vision::ColourSet& colours, const vision::CameraModel& camera,
                                     const robot::RobotDescription& robot, std::unique_ptr<LineFollower> follower,
                                     MissionParams params, InterlockParams interlock)
    : perception_(colours, camera),
      camera_(camera),
      robot_(robot),
      follower_(std::move(follower)),
      p_(params),
      interlock_(interlock),
      odometry_(robot) {
  if (!follower_) throw std::invalid_argument("MissionController: a line follower is required");
  transitions_.emplace_back(0.0, state_);
}

void MissionController::enter(State s) {
  if (p_.trace) std::fprintf(p_.trace, "%.3f state %s\n", now_s_, state_name(s));
  state_ = s;
  state_since_s_ = now_s_;
  transitions_.emplace_back(now_s_, s);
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
  }
  Command c;
  c.halt = true;
  c.halt_reason = halt_reason_;
  return c;
}

bool MissionController::check_frames(const Observation& obs, std::string& fault) {
  if (!obs.frame) {
    if (obs.time_s > p_.frame_timeout_s) {
      fault = "no camera frames";
      return false;
    }
    return true;
  }
  if (obs.time_s - obs.frame_time_s > p_.frame_timeout_s) {
    fault = "camera frames stopped arriving";
    return false;
  }
  if (obs.new_frame) {
    const std::uint64_t h = frame_hash(*obs.frame);
    same_hash_ = (have_frame_ && h == last_hash_) ? same_hash_ + 1 : 0;
    last_hash_ = h;
    have_frame_ = true;
    if (same_hash_ >= p_.frozen_frames) {
      fault = "camera frames frozen";
      return false;
    }
  }
  return true;
}

void MissionController::perceive(const Observation& obs) {
  new_perception_ = false;
  if (!obs.new_frame || !obs.frame) return;
  const auto targets = perception_.process(*obs.frame);
  perception_.mask(vision::ColourClass::Line, line_mask_);
  new_perception_ = true;
  frame_time_s_ = obs.frame_time_s;
  tracker_.observe(odometry_.pose(), targets, obs.time_s);
  obstacles_.clear();
  for (const Track& t : tracker_.tracks())
    if (t.hostage_votes > 0 && t.views >= 2) obstacles_.push_back(t.position_m);
  follower_->observe(line_input(obs));
  const int min_area = std::max(8, camera_.width_px * camera_.height_px / 3000);
  for (const vision::Blob& b : perception_.blobs_of(vision::ColourClass::Door)) {
    if (b.area < min_area) continue;
    const auto d = camera_.distance_from_floor(b.y + b.h);
    if (d && *d < p_.door_near_m) last_door_near_m_ = odometry_.distance_m();
  }
}

LineInput MissionController::line_input(const Observation& obs) const {
  LineInput in;
  in.time_s = obs.time_s;
  in.line_mask = new_perception_ ? &line_mask_ : nullptr;
  in.sensors = obs.line_sensors;
  if (new_perception_) in.blobs = perception_.blobs();
  in.pose = &odometry_.pose();
  in.obstacles = obstacles_;
  return in;
}

Command MissionController::follow_line(const Observation& obs) {
  const Steer s = follower_->update(line_input(obs));
  if (!s.line_seen) {
    if (line_lost_since_s_ < 0) {
      line_lost_since_s_ = now_s_;
      coast_from_m_ = odometry_.distance_m();
    }
    // The line ends at each exit door's centre: first carry straight on
    // through the door; only then let the follower search.
    if (state_ == State::Follow && follower_->line_ends_at_doors() && odometry_.distance_m() - coast_from_m_ < p_.coast_m)
      return drive(p_.cruise_duty * 0.7, p_.cruise_duty * 0.7);
  } else {
    line_lost_since_s_ = -1.0;
  }
  const double fwd = s.forward * p_.cruise_duty, turn = s.turn * p_.turn_duty;
  return drive(fwd - turn, fwd + turn);
}

Command MissionController::turn_towards(double heading, double tolerance, bool& done) const {
  const double err = wrap_angle(heading - odometry_.pose().theta_rad);
  done = std::fabs(err) < tolerance && std::fabs(odometry_.turn_rate_radps()) < 0.1;
  if (done) return drive(0, 0);
  double duty = std::clamp(p_.turn_gain * err, -p_.turn_max_duty, p_.turn_max_duty);
  if (std::fabs(duty) < 0.03) duty = std::copysign(0.03, err);
  return drive(-duty, duty);
}

const vision::Target* MissionController::find_aimed(int track) const {
  const Track& tr = tracker_.tracks()[static_cast<size_t>(track)];
  const robot::Pose& pose = odometry_.pose();
  const Vec2 cam = Vec2{pose.x_m, pose.y_m} + unit(pose.theta_rad) * 0.08;
  const Vec2 rel = tr.position_m - cam;
  const double expected_bearing = wrap_angle(std::atan2(rel.y, rel.x) - pose.theta_rad);
  const double expected_dist = norm(rel);
  const vision::Target* best = nullptr;
  double best_err = 9 * kDeg;
  for (const vision::Target& t : perception_.targets()) {
    if (t.kind != vision::ColourClass::Criminal) continue;
    const double err = std::fabs(wrap_angle(t.bearing_rad - expected_bearing));
    if (err >= best_err) continue;
    if (t.distance_m > 0 && std::fabs(t.distance_m - expected_dist) > 0.4 * expected_dist) continue;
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
  double best_turn = 1e9;
  const auto& tracks = tracker_.tracks();
  for (size_t i = 0; i < tracks.size(); ++i) {
    const Track& t = tracks[i];
    if (!tracker_.confirmed_criminal(t) || t.neutralised || t.abandoned) continue;
    if (peek_) {
      if (std::find(pending_.begin(), pending_.end(), static_cast<int>(i)) == pending_.end()) continue;
    } else if (t.last_seen_s < station_time_s_) {
      continue;  // not seen from this station: hidden, or a ghost
    }
    if (std::find(tried_here_.begin(), tried_here_.end(), static_cast<int>(i)) != tried_here_.end()) continue;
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
                                         norm(t.position_m - Vec2{pose.x_m, pose.y_m}) > p_.engage_range_m + 0.3;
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

  const double in_state = now_s_ - state_since_s_;
  const auto sensors_see_line = [&] {
    return std::any_of(obs.line_sensors.begin(), obs.line_sensors.end(), [](std::uint16_t v) { return v > 500; });
  };

  bool want_fire = false;
  Command cmd;
  switch (state_) {
    case State::Start: {
      // The robot is put down on the line: its sensors must see it (a camera
      // alone can take a lit wall for the line).
      if (in_state < 0.2) return drive(0, 0);
      if (sensors_see_line()) {
        follower_->reset();
        line_lost_since_s_ = -1.0;
        enter(State::Follow);
        return drive(0, 0);
      }
      search_turned_ = 0.0;
      scan_last_heading_ = odometry_.pose().theta_rad;
      enter(State::Search);
      return drive(0, 0);
    }
    case State::Search: {
      line_lost_since_s_ = -1.0;  // searching is not "lost"
      if (sensors_see_line()) {
        follower_->reset();
        enter(State::Follow);
        return drive(0, 0);
      }
      search_turned_ += std::fabs(wrap_angle(odometry_.pose().theta_rad - scan_last_heading_));
      scan_last_heading_ = odometry_.pose().theta_rad;
      if (search_turned_ >= kTwoPi || in_state > p_.search_timeout_s) return halt("no line visible at the start");
      return drive(-p_.scan_duty, p_.scan_duty);
    }
    case State::Follow: {
      cmd = follow_line(obs);
      const double travelled = odometry_.distance_m();
      prune_pending();
      const double spacing = pending_.empty() ? p_.station_spacing_m : p_.peek_spacing_m;
      if (travelled >= p_.first_station_m && travelled - last_station_m_ >= spacing &&
          travelled - last_door_near_m_ >= p_.door_clearance_m && line_lost_since_s_ < 0 &&
          follower_->station_allowed()) {
        peek_ = travelled - last_scan_m_ < p_.station_spacing_m && !pending_.empty();
        enter(State::Settle);
        return drive(0, 0);
      }
      break;
    }
    case State::Settle:
      if (std::fabs(odometry_.speed_mps()) < 0.01 && std::fabs(odometry_.turn_rate_radps()) < 0.05) {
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
      return drive(0, 0);
    case State::Scan:
      scan_turned_ += wrap_angle(odometry_.pose().theta_rad - scan_last_heading_);
      scan_last_heading_ = odometry_.pose().theta_rad;
      if (scan_turned_ >= kTwoPi - 2 * kDeg) {
        if (p_.trace) trace_tracks();
        enter(State::Choose);
        return drive(0, 0);
      }
      return drive(-p_.scan_duty, p_.scan_duty);
    case State::Choose: {
      track_ = choose_track();
      if (track_ < 0) {
        enter(State::Realign);
        return drive(0, 0);
      }
      tried_here_.push_back(track_);
      if (p_.trace) {
        const Track& t = tracker_.tracks()[static_cast<size_t>(track_)];
        std::fprintf(p_.trace, "%.3f choose track %d at (%.3f, %.3f) votes %d/%d%s from (%.3f, %.3f)\n", now_s_, track_,
                     t.position_m.x, t.position_m.y, t.criminal_votes, t.hostage_votes, peek_ ? " peek" : "",
                     odometry_.pose().x_m, odometry_.pose().y_m);
      }
      enter(State::TurnTo);
      return drive(0, 0);
    }
    case State::TurnTo: {
      const Track& t = tracker_.tracks()[static_cast<size_t>(track_)];
      const robot::Pose& pose = odometry_.pose();
      const double heading = std::atan2(t.position_m.y - pose.y_m, t.position_m.x - pose.x_m);
      bool done = false;
      cmd = turn_towards(heading, 2.5 * kDeg, done);
      if (done || in_state > 3.0) {
        confirmations_ = 0;
        lost_frames_ = 0;
        enter(State::Aim);
      }
      break;
    }
    case State::Aim: {
      Track& t = tracker_.tracks()[static_cast<size_t>(track_)];
      if (t.is_hostage() || in_state > p_.aim_timeout_s) {
        if (p_.trace) std::fprintf(p_.trace, "%.3f gave up aiming at track %d\n", now_s_, track_);
        enter(State::Choose);
        return drive(0, 0);
      }
      if (!new_perception_) {
        cmd = obs.last_command;
        cmd.fire = false;
        break;
      }
      const vision::Target* aim = find_aimed(track_);
      if (!aim) {
        confirmations_ = 0;
        if (++lost_frames_ > 12) {
          if (p_.trace) std::fprintf(p_.trace, "%.3f lost track %d from view\n", now_s_, track_);
          enter(State::Choose);
        }
        return drive(0, 0);
      }
      lost_frames_ = 0;
      const double box_centre = aim->x + aim->w / 2.0;
      const double err = camera_.bearing(box_centre);  // + = left of the gun's axis
      const bool centred = std::fabs(box_centre - camera_.cx()) <= 0.12 * aim->w &&
                           std::fabs(odometry_.turn_rate_radps()) < 0.05;
      confirmations_ = centred ? confirmations_ + 1 : 0;
      if (confirmations_ >= interlock_.min_confirmations) {
        InterlockInput in;
        in.frame_age_s = obs.time_s - frame_time_s_;
        in.aim = aim;
        in.confirmations = confirmations_;
        in.hostage_blobs = perception_.blobs_of(vision::ColourClass::Hostage);
        in.camera = &camera_;
        const InterlockVerdict v = p_.tackle ? check_tackle(interlock_, in) : check_shot(interlock_, in);
        last_reason_ = v.reason;
        if (!v.allowed) {
          if (p_.trace) std::fprintf(p_.trace, "%.3f interlock refused track %d: %s\n", now_s_, track_,
                                  to_string(v.reason));
          ++refused_;
          ++refusals_[to_string(v.reason)];
          // Blocked by a hostage: look again from a little further along the line.
          if (v.reason == InterlockReason::HostageInLineOfFire &&
              std::find(pending_.begin(), pending_.end(), track_) == pending_.end())
            pending_.push_back(track_);
          enter(State::Choose);  // not from here; perhaps from a later station
          return drive(0, 0);
        }
        if (p_.tackle) {
          tackle_start_m_ = odometry_.distance_m();
          tackle_length_m_ = std::max(0.0, aim->distance_m - 0.05 + 0.03);
          enter(State::TackleOut);
          return drive(0, 0);
        }
        want_fire = true;
        ++shots_;
        ++t.shots;
        verify_seen_ = verify_absent_ = 0;
        enter(State::Verify);
        cmd = drive(0, 0);
        break;
      }
      double duty = std::clamp(p_.aim_gain * err * 0.1, -0.12, 0.12);
      if (!centred && std::fabs(duty) < 0.02) duty = std::copysign(0.02, err);
      if (centred) duty = 0;
      cmd = drive(-duty, duty);
      break;
    }
    case State::Verify: {
      Track& t = tracker_.tracks()[static_cast<size_t>(track_)];
      if (in_state < p_.verify_wait_s || !new_perception_) return drive(0, 0);
      if (find_aimed(track_)) ++verify_seen_;
      else ++verify_absent_;
      if (verify_seen_ + verify_absent_ < p_.verify_frames) return drive(0, 0);
      if (verify_absent_ >= p_.verify_frames - 1) {
        t.neutralised = true;
        pending_.erase(std::remove(pending_.begin(), pending_.end(), track_), pending_.end());
        enter(State::Choose);
      } else if (t.shots < p_.max_shots_per_target) {
        confirmations_ = 0;
        lost_frames_ = 0;
        enter(State::Aim);
      } else {
        t.abandoned = true;
        if (p_.trace) std::fprintf(p_.trace, "%.3f abandoned track %d after %d shots\n", now_s_, track_, t.shots);
        enter(State::Choose);
      }
      return drive(0, 0);
    }
    case State::TackleOut:
      if (odometry_.distance_m() - tackle_start_m_ >= tackle_length_m_ || in_state > 4.0) {
        tackle_start_m_ = odometry_.distance_m();
        enter(State::TackleBack);
        return drive(0, 0);
      }
      return drive(p_.tackle_duty, p_.tackle_duty);
    case State::TackleBack: {
      // Back the way it came until the line is under the sensors again: the
      // odometry's length alone comes back short after a push (the wheels'
      // lag differs out and back), and a robot beside the line loses it.
      const double back = odometry_.distance_m() - tackle_start_m_;
      const bool home = back >= 0.6 * tackle_length_m_ && sensors_see_line();
      if (home || back >= tackle_length_m_ + p_.tackle_overshoot_m || in_state > 6.0) {
        Track& t = tracker_.tracks()[static_cast<size_t>(track_)];
        ++t.shots;
        verify_seen_ = verify_absent_ = 0;
        enter(State::Verify);
        return drive(0, 0);
      }
      return drive(-0.5, -0.5);
    }
    case State::Realign: {
      bool done = false;
      cmd = turn_towards(station_heading_, 1.5 * kDeg, done);
      if (done || in_state > 4.0) {
        follower_->reset();
        line_lost_since_s_ = -1.0;
        enter(State::Follow);
      }
      break;
    }
    case State::Halted:
      return halt(halt_reason_);
  }
  // The one place a trigger pull is decided: the interlock verdict above, now.
  cmd.fire = want_fire;
  return cmd;
}

}  // namespace robocop::control
