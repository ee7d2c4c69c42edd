#include "control/door_follow.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace robocop::control {

namespace {
constexpr double kFullTurnRad = 2 * std::numbers::pi;

// A floor point seen at image column u, at forward distance z [m], in the
// camera's frame (x forward, y left).
Vec2 floor_point(const vision::CameraModel& cam, double u, double z) { return {z, z * std::tan(cam.bearing(u))}; }

// Distance to a blob's foot on the floor: 0 when the foot is below the
// image (nearer than anything seen), nullopt at or above the horizon.
std::optional<double> foot_distance_m(const vision::CameraModel& cam, const vision::Blob& b) {
  if (b.y + b.h >= cam.height_px) return 0.0;
  return cam.distance_from_floor(b.y + b.h);
}

// How far an obstacle's centre is from the robot's square footprint (centred
// on the axle, `half` m each way) at `pose`; negative inside.
double footprint_distance(const robot::Pose& pose, Vec2 obstacle, double half) {
  const Vec2 rel = rotate(obstacle - Vec2{pose.x_m, pose.y_m}, -pose.theta_rad);
  const double dx = std::fabs(rel.x) - half, dy = std::fabs(rel.y) - half;
  if (dx <= 0 && dy <= 0) return std::max(dx, dy);
  return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
}
}  // namespace

bool DoorFollower::corridor_clear(std::span<const vision::Blob> blobs) const {
  const double f = p_.camera.focal_px(), cx = p_.camera.cx();
  for (const vision::Blob& b : blobs) {
    if (b.cls != vision::ColourClass::Hostage || b.area < p_.obstacle_min_area_px / p_.hostage_area_divisor) continue;
    const auto foot = foot_distance_m(p_.camera, b);
    if (!foot || *foot > p_.creep_check_m) continue;
    const double d = *foot;
    const double half_px =
        (p_.robot_half_m + p_.obstacle_radius_m + p_.contact_margin_m) * f / std::max(d, p_.corridor_min_distance_m);
    if (b.x + b.w >= cx - half_px && b.x <= cx + half_px) return false;
  }
  return true;
}

void DoorFollower::keep_believed_obstacles(const robot::Pose& pose, std::span<const Vec2> obstacles,
                                           std::span<const vision::Blob> blobs) {
  // Where the camera sees the floor, it overrides the map: a remembered
  // hostage there is supported only by a hostage blob at its column and not
  // much farther (a track placed from a partial view — through a door, two
  // hostages merged — can be decimetres off). One contradicted in
  // `phantom_frames` frames in a row is not believed, even once out of view
  // (closer than the nearest floor the camera sees), until supported again.
  const double f = p_.camera.focal_px(), half_fov = std::atan(p_.camera.cx() / f);
  const Vec2 cam = Vec2{pose.x_m, pose.y_m} + unit(pose.theta_rad) * p_.map.camera_forward_m;
  next_doubts_.clear();
  believed_.clear();
  for (const Vec2& o : obstacles) {
    int contradicted = 0;
    for (const Doubt& d : doubts_)
      if (norm(d.position - o) < p_.doubt_associate_m) contradicted = std::max(contradicted, d.frames);
    const Vec2 rel = rotate(o - cam, -pose.theta_rad);
    const bool in_view = rel.x > p_.nearest_seen_floor_m &&
                         std::fabs(std::atan2(rel.y, rel.x)) < half_fov - p_.view_edge_margin_rad;
    if (in_view) {
      const double col = p_.camera.cx() - f * rel.y / rel.x;
      const double slack = p_.obstacle_radius_m * f / rel.x + p_.obstacle_column_slack_px;
      bool supported = false;
      for (const vision::Blob& b : blobs) {
        if (b.cls != vision::ColourClass::Hostage || b.area < p_.obstacle_min_area_px / p_.hostage_area_divisor ||
            b.x + b.w < col - slack || b.x > col + slack)
          continue;
        const auto foot = foot_distance_m(p_.camera, b);
        // Another hostage, beyond it:
        if (foot && *foot > p_.support_far_factor * rel.x + p_.support_far_slack_m) continue;
        supported = true;
        break;
      }
      contradicted = supported ? 0 : contradicted + 1;
    }
    if (contradicted > 0) next_doubts_.push_back({o, contradicted});
    if (contradicted == 0 || (!in_view && contradicted < p_.phantom_frames)) believed_.push_back(o);
  }
  doubts_.swap(next_doubts_);
}

bool DoorFollower::safe(const robot::Pose& pose, const Steer& s, std::span<const Vec2> obstacles) const {
  const double v = s.forward * p_.cruise_mps, w = s.turn * p_.turn_rate_radps;
  const double keep = p_.obstacle_radius_m + p_.contact_margin_m;
  for (const Vec2& o : obstacles) {
    const double now = footprint_distance(pose, o, p_.robot_half_m);
    robot::Pose q = pose;
    for (int k = 1; k <= p_.safety_steps; ++k) {
      const double dt = p_.safety_horizon_s / p_.safety_steps;
      q.x_m += v * std::cos(q.theta_rad) * dt;
      q.y_m += v * std::sin(q.theta_rad) * dt;
      q.theta_rad += w * dt;
      const double d = footprint_distance(q, o, p_.robot_half_m);
      if (d < keep && d < now - p_.closing_tol_m) return false;  // closing in on it
    }
  }
  return true;
}

Steer DoorFollower::govern(const robot::Pose& pose, Steer s, std::span<const Vec2> obstacles, double time_s) {
  const Vec2 robot{pose.x_m, pose.y_m};
  Steer back{};
  back.line_seen = s.line_seen;
  back.forward = -p_.back_off_forward;
  // Backing out of a dead end: straight back, committed, then plan afresh.
  if (backing_) {
    if (norm(robot - backing_from_) < p_.back_off_m && safe(pose, back, obstacles)) return back;
    backing_ = false;
    blocked_since_s_ = -1.0;
  }
  if (safe(pose, s, obstacles)) {
    blocked_since_s_ = -1.0;
    return s;
  }
  if (blocked_since_s_ < 0) blocked_since_s_ = time_s;
  if (time_s - blocked_since_s_ > p_.unstick_after_s) {
    // Held up by the map for a while, with the newest frame showing the
    // corridor ahead clear of hostages: creep on, slower than a push knocks
    // anyone over. Else back off a little and plan again from there.
    if (clear_ahead_ && s.forward > 0) {
      s.forward = std::min(s.forward, p_.creep);
      return s;
    }
    if (safe(pose, back, obstacles)) {
      backing_ = true;
      backing_from_ = robot;
      return back;
    }
  }
  Steer turn = s;
  turn.forward = 0.0;
  if (std::fabs(turn.turn) >= p_.min_turn_in_place && safe(pose, turn, obstacles)) return turn;
  Steer stop = s;
  stop.forward = stop.turn = 0.0;
  return stop;
}

std::optional<double> DoorFollower::strip_distance(const vision::Blob& b) const {
  // The foot's row and the top's row each give the strip's distance; a
  // target standing or lying in front hides the foot or the top, and either
  // occlusion makes that edge read farther: the nearer reading is the truth.
  std::optional<double> d;
  if (b.y + b.h < p_.camera.height_px) d = p_.camera.distance_from_floor(b.y + b.h);
  if (b.y > 0) {
    vision::CameraModel wall = p_.camera;
    wall.target_height_m = p_.wall_height_m;
    const auto top = wall.distance_from_top(b.y);
    if (top && (!d || *top < *d)) d = top;
  }
  return d;
}

bool DoorFollower::find_door(std::span<const vision::Blob> blobs, DoorSighting& out) const {
  const double f = p_.camera.focal_px();
  bool found = false;
  double best = 1e9;
  for (size_t i = 0; i < blobs.size(); ++i) {
    const vision::Blob& a = blobs[i];
    if (a.cls != vision::ColourClass::Door || a.area < p_.min_area_px) continue;
    const auto da = strip_distance(a);
    if (!da) continue;
    for (size_t j = 0; j < blobs.size(); ++j) {
      const vision::Blob& b = blobs[j];
      if (j == i || b.cls != vision::ColourClass::Door || b.x <= a.x + a.w || b.area < p_.min_area_px) continue;
      const auto db = strip_distance(b);
      if (!db || std::fabs(std::log(*da / *db)) > p_.pair_log_tol) continue;
      const double d = 0.5 * (*da + *db);
      const double gap_m = (b.x - (a.x + a.w)) * d / f;
      if (gap_m < p_.min_gap_m || gap_m > p_.max_gap_m || d >= best) continue;
      // The inner jambs' feet: a's right edge and b's left edge.
      const Vec2 left_jamb = floor_point(p_.camera, a.x + a.w, *da);
      const Vec2 right_jamb = floor_point(p_.camera, b.x, *db);
      const Vec2 along = right_jamb - left_jamb;
      const double len = norm(along);
      if (len <= 0.0) continue;
      Vec2 n{-along.y / len, along.x / len};
      const Vec2 centre = (left_jamb + right_jamb) * 0.5;
      if (dot(n, centre) > 0) n = n * -1.0;  // towards the camera's side of the wall
      best = d;
      out = {centre, n, d < p_.normal_max_distance_m};
      found = true;
    }
  }
  return found;
}

Steer DoorFollower::avoid(Steer s, std::span<const vision::Blob> blobs) const {
  const double f = p_.camera.focal_px(), cx = p_.camera.cx();
  double nearest = p_.avoid_distance_m;
  double away = 0.0;
  for (const vision::Blob& b : blobs) {
    if ((b.cls != vision::ColourClass::Criminal && b.cls != vision::ColourClass::Hostage) ||
        b.area < p_.obstacle_min_area_px)
      continue;
    const auto foot = foot_distance_m(p_.camera, b);
    if (!foot || *foot >= nearest) continue;
    const double d = *foot;
    // The corridor in columns at that distance (at least the nearest floor row's).
    const double at = std::max(d, p_.avoid_min_distance_m);
    const double half_px = p_.avoid_halfwidth_m * f / at;
    if (b.x + b.w < cx - half_px || b.x > cx + half_px) continue;
    nearest = d;
    away = (b.x + b.w / 2.0 > cx) ? 1.0 : -1.0;  // it is right of the path: turn left
  }
  if (away == 0.0) return s;
  s.turn = away * (nearest < p_.stop_distance_m ? p_.avoid_stop_turn : p_.avoid_turn);
  s.forward = nearest < p_.stop_distance_m ? 0.0 : p_.avoid_forward;
  return s;
}

void DoorFollower::observe(const LineInput& in) {
  if (!in.pose) return;
  keep_believed_obstacles(*in.pose, in.obstacles, in.blobs);
  clear_ahead_ = corridor_clear(in.blobs);
  DoorSighting seen;
  if (!find_door(in.blobs, seen) || norm(seen.centre) > p_.max_sighting_m) return;
  map_.add_sighting(*in.pose, seen.centre, seen.normal, seen.normal_valid);
}

Steer DoorFollower::drive_to(const robot::Pose& pose, Vec2 target, double speed_cap) const {
  const Vec2 rel = target - Vec2{pose.x_m, pose.y_m};
  const double bearing = wrap_angle(std::atan2(rel.y, rel.x) - pose.theta_rad);
  Steer s;
  s.line_seen = true;
  s.error = bearing;
  s.turn = std::clamp(p_.turn_gain * bearing, -1.0, 1.0);
  if (std::fabs(bearing) > p_.turn_in_place_rad) {
    if (std::fabs(s.turn) < p_.min_turn) s.turn = std::copysign(p_.min_turn, bearing);
    return s;
  }
  s.forward = std::min(speed_cap, p_.approach_forward + p_.approach_forward_per_m * norm(rel));
  return s;
}

Vec2 DoorFollower::detour(Vec2 robot, Vec2 target, std::span<const Vec2> obstacles) const {
  const Vec2 leg = target - robot;
  const double len = norm(leg);
  if (len < 1e-6) return target;
  const Vec2 u = leg * (1.0 / len), side_dir{-u.y, u.x};
  const Vec2* first = nullptr;
  double first_t = 2.0;
  for (const Vec2& o : obstacles) {
    double t = 0.0;
    if (distance_to_segment(o, robot, target, &t) >= p_.clearance_m) continue;
    if (norm(o - target) < p_.clearance_m) continue;  // standing at the goal: the frame's override handles it
    if (t < first_t) {
      first_t = t;
      first = &o;
    }
  }
  if (!first) return target;
  // Pass on the side away from it; the other side if that one is blocked too.
  const double away = cross(u, *first - robot) > 0 ? -1.0 : 1.0;
  for (double side : {away, -away}) {
    const Vec2 d = *first + side_dir * (side * (p_.clearance_m + p_.detour_extra_m));
    bool free = true;
    for (const Vec2& o : obstacles)
      if (&o != first && norm(o - d) < p_.clearance_m) free = false;
    if (free) return d;
  }
  return *first + side_dir * (away * (p_.clearance_m + p_.detour_extra_m));
}

Steer DoorFollower::through(const robot::Pose& pose, double time_s) {
  station_ok_ = false;
  const Vec2 robot{pose.x_m, pose.y_m};
  // A passage that takes far longer than it should is against a jamb or a
  // wall (odometry cannot tell): back to the approach, a bounded number of times.
  if (time_s - through_since_s_ > p_.through_timeout_s) {
    if (++through_retries_ > p_.through_retries) gave_up_ = true;
    mode_ = Mode::Approach;
    Steer s;
    s.line_seen = !gave_up_;
    return s;
  }
  // Later sightings of the same door refine it; its side stays the one it was approached from.
  if (const auto g = map_.goal(robot); g && norm(g->centre - door_.centre) < p_.same_door_m) {
    door_.centre = g->centre;
    door_.normal = dot(g->normal, door_.normal) < 0 ? g->normal * -1.0 : g->normal;
  }
  const double along = dot(robot - door_.centre, door_.normal);
  if (along < -p_.through_extra_m) {
    map_.mark_passed(door_.centre);
    through_retries_ = 0;
    mode_ = Mode::Explore;
    explore_from_ = robot;
    room_heading_ = std::atan2(-door_.normal.y, -door_.normal.x);
    searches_ = 0;
    station_ok_ = true;
    Steer s;
    s.line_seen = true;
    s.forward = p_.enter_room_forward;
    return s;
  }
  const Vec2 target = door_.centre + door_.normal * (along - p_.lookahead_m);
  return drive_to(pose, target, 1.0);
}

Steer DoorFollower::update(const LineInput& in) {
  static const robot::Pose unknown{};
  const robot::Pose& pose = in.pose ? *in.pose : unknown;
  const Steer s = govern(pose, plan(in, pose), believed_, in.time_s);
  // A station turns in place: not with a hostage within reach of the corners.
  for (const Vec2& o : believed_)
    if (norm(o - Vec2{pose.x_m, pose.y_m}) < p_.turn_clearance_m) station_ok_ = false;
  return s;
}

Steer DoorFollower::plan(const LineInput& in, const robot::Pose& pose) {
  const Vec2 robot{pose.x_m, pose.y_m};
  if (!started_) {
    started_ = true;
    map_.mark_passed(robot - unit(pose.theta_rad) * p_.entrance_behind_m);  // the entrance behind the start
    explore_from_ = robot;
    room_heading_ = pose.theta_rad;
  }
  station_ok_ = true;
  if (gave_up_) {
    Steer none;
    return none;  // line_seen false: the mission stops
  }
  if (mode_ == Mode::Through) return through(pose, in.time_s);

  const auto goal = map_.goal(robot);
  if (goal) {
    mode_ = Mode::Approach;
    door_ = *goal;
    const Vec2 waypoint = door_.centre + door_.normal * p_.approach_m;
    const Vec2 rel = robot - door_.centre;
    const double along = dot(rel, door_.normal);
    const double lateral = cross(door_.normal, rel);
    const bool on_axis =
        along > 0.0 && along < p_.approach_m + p_.on_axis_slack_m && std::fabs(lateral) < p_.on_axis_lateral_m;
    if (norm(waypoint - robot) < p_.waypoint_tol_m || on_axis) {
      mode_ = Mode::Through;
      through_since_s_ = in.time_s;
      return through(pose, in.time_s);
    }
    station_ok_ = norm(waypoint - robot) > p_.no_station_within_m;
    return avoid(drive_to(pose, detour(robot, waypoint, in.obstacles), 1.0), in.blobs);
  }
  if (mode_ == Mode::Approach) mode_ = Mode::Explore;  // the goal was lost: look again from here
  Steer s;
  s.line_seen = true;
  // No door known: first straight on into the room, looking…
  if (mode_ == Mode::Explore) {
    if (norm(robot - explore_from_) < p_.explore_m) {
      const Vec2 ahead = explore_from_ + unit(room_heading_) * p_.explore_m;
      return avoid(drive_to(pose, detour(robot, ahead, in.obstacles), p_.explore_forward), in.blobs);
    }
    mode_ = Mode::Search;
    search_turned_ = 0.0;
    search_last_heading_ = pose.theta_rad;
  }
  // …then one full turn in place; if that found nothing, a little farther on
  // (along the heading it entered the room with) and again.
  if (mode_ == Mode::Reposition) {
    if (norm(reposition_to_ - robot) > p_.waypoint_tol_m &&
        norm(robot - explore_from_) < p_.reposition_m + p_.reposition_slack_m)
      return avoid(drive_to(pose, detour(robot, reposition_to_, in.obstacles), p_.explore_forward), in.blobs);
    mode_ = Mode::Search;
    search_turned_ = 0.0;
    search_last_heading_ = pose.theta_rad;
  }
  search_turned_ += std::fabs(wrap_angle(pose.theta_rad - search_last_heading_));
  search_last_heading_ = pose.theta_rad;
  if (search_turned_ >= kFullTurnRad) {
    if (searches_ < p_.search_rounds) {
      ++searches_;
      mode_ = Mode::Reposition;
      explore_from_ = robot;
      reposition_to_ = robot + unit(room_heading_) * p_.reposition_m;
      return s;
    }
    s.line_seen = false;  // no door anywhere
    return s;
  }
  s.turn = p_.search_turn;
  return s;
}

}  // namespace robocop::control
