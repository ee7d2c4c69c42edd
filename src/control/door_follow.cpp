#include "control/door_follow.h"

#include <algorithm>
#include <cmath>

namespace robocop::control {

namespace {
// A floor point seen at image column u, at forward distance z [m], in the
// camera's frame (x forward, y left).
Vec2 floor_point(const vision::CameraModel& cam, double u, double z) { return {z, z * std::tan(cam.bearing(u))}; }
}  // namespace

bool DoorFollower::find_door(std::span<const vision::Blob> blobs, DoorSighting& out) const {
  const double f = p_.camera.focal_px();
  bool found = false;
  double best = 1e9;
  for (size_t i = 0; i < blobs.size(); ++i) {
    const vision::Blob& a = blobs[i];
    if (a.cls != vision::ColourClass::Door || a.area < p_.min_area_px || a.y + a.h >= p_.camera.height_px) continue;
    const auto da = p_.camera.distance_from_floor(a.y + a.h);
    if (!da) continue;
    for (size_t j = 0; j < blobs.size(); ++j) {
      const vision::Blob& b = blobs[j];
      if (j == i || b.cls != vision::ColourClass::Door || b.x <= a.x + a.w || b.area < p_.min_area_px || b.y + b.h >= p_.camera.height_px) continue;
      const auto db = p_.camera.distance_from_floor(b.y + b.h);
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

void DoorFollower::dead_reckon(double dt) {
  if (!have_door_ || dt <= 0) return;
  // The robot moved forward v·dt and turned ω·dt: the door moves the other way.
  const double v = last_.forward * p_.cruise_mps, w = last_.turn * p_.turn_rate_radps;
  const Vec2 moved = door_.centre - Vec2{v * dt, 0.0};
  door_.centre = rotate(moved, -w * dt);
  door_.normal = rotate(door_.normal, -w * dt);
}

Steer DoorFollower::avoid(Steer s, std::span<const vision::Blob> blobs) const {
  const double f = p_.camera.focal_px(), cx = p_.camera.cx();
  double nearest = p_.avoid_distance_m;
  double away = 0.0;
  for (const vision::Blob& b : blobs) {
    if ((b.cls != vision::ColourClass::Criminal && b.cls != vision::ColourClass::Hostage) ||
        b.area < p_.obstacle_min_area_px)
      continue;
    // Its foot's distance; a foot below the image is nearer than anything seen.
    double d = 0.0;
    if (b.y + b.h < p_.camera.height_px) {
      const auto foot = p_.camera.distance_from_floor(b.y + b.h);
      if (!foot) continue;
      d = *foot;
    }
    if (d >= nearest) continue;
    // The corridor in columns at that distance (at least the nearest floor row's).
    const double at = std::max(d, 0.25);
    const double half_px = p_.avoid_halfwidth_m * f / at;
    if (b.x + b.w < cx - half_px || b.x > cx + half_px) continue;
    nearest = d;
    away = (b.x + b.w / 2.0 > cx) ? 1.0 : -1.0;  // it is right of the path: turn left
  }
  if (away == 0.0) return s;
  s.turn = away * (nearest < p_.stop_distance_m ? 0.6 : 0.45);
  s.forward = nearest < p_.stop_distance_m ? 0.0 : 0.35;
  return s;
}

Steer DoorFollower::update(const LineInput& in) {
  const double dt = last_time_s_ < 0 ? 0.0 : in.time_s - last_time_s_;
  last_time_s_ = in.time_s;
  dead_reckon(dt);
  Steer s;
  s.line_seen = true;
  if (mode_ == Mode::Through) {
    if (in.time_s < through_until_s_) {
      s.forward = 1.0;
      return last_ = s;
    }
    mode_ = Mode::Explore;
    explore_until_s_ = -1.0;
    have_door_ = have_normal_ = false;
  }
  if (mode_ == Mode::Search) search_angle_ += last_.turn * p_.turn_rate_radps * dt;
  if (in.line_mask != nullptr && mode_ != Mode::Face) {
    DoorSighting seen;
    if (find_door(in.blobs, seen)) {
      const double bearing = std::atan2(seen.centre.y, seen.centre.x);
      // While searching, a door beyond the sweep lies behind: the entrance.
      if (mode_ != Mode::Search || std::fabs(search_angle_ + bearing) < p_.search_sweep_rad) {
        const Vec2 towards_robot = seen.centre * (-1.0 / std::max(norm(seen.centre), 1e-6));
        Vec2 n = have_normal_ ? door_.normal : towards_robot;
        if (seen.normal_valid) {
          // Smooth the wall's direction over sightings.
          n = have_normal_ ? n * 0.7 + seen.normal * 0.3 : seen.normal;
          n = n * (1.0 / std::max(norm(n), 1e-6));
          have_normal_ = true;
        } else if (!have_normal_) {
          n = towards_robot;  // head-on until the wall's direction is known
        }
        door_ = {seen.centre, n, have_normal_};
        have_door_ = true;
        last_pair_s_ = in.time_s;
        if (mode_ == Mode::Search || mode_ == Mode::Explore) mode_ = Mode::Approach;
      }
    }
  }
  if (have_door_ && mode_ == Mode::Approach && in.time_s - last_pair_s_ > 4.0) have_door_ = false;
  if (have_door_ && (mode_ == Mode::Approach || mode_ == Mode::Face)) {
    const Vec2 waypoint = door_.centre + door_.normal * p_.approach_m;
    if (mode_ == Mode::Approach && norm(waypoint) > p_.waypoint_tol_m && dot(waypoint, Vec2{1, 0}) > -0.05) {
      const double bearing = std::atan2(waypoint.y, waypoint.x);
      s.turn = std::clamp(p_.turn_gain * bearing, -1.0, 1.0);
      s.forward = std::fabs(bearing) < 0.35 ? std::min(1.0, 0.3 + 2.0 * norm(waypoint)) : 0.0;
      s.error = bearing;
      return last_ = avoid(s, in.blobs);
    }
    // At the waypoint (or past it): face the door's centre, then through.
    mode_ = Mode::Face;
    const double bearing = std::atan2(door_.centre.y, door_.centre.x);
    if (std::fabs(bearing) > p_.face_tol_rad) {
      s.turn = std::clamp(p_.turn_gain * bearing, -0.5, 0.5);
      if (std::fabs(s.turn) < 0.08) s.turn = std::copysign(0.08, bearing);
      return last_ = s;
    }
    mode_ = Mode::Through;
    through_until_s_ = in.time_s + (norm(door_.centre) + p_.through_extra_m) / p_.cruise_mps;
    s.forward = 1.0;
    return last_ = s;
  }
  // No door known: first straight on into the room, looking…
  if (mode_ == Mode::Explore) {
    if (explore_until_s_ < 0) explore_until_s_ = in.time_s + p_.explore_m / p_.cruise_mps;
    if (in.time_s < explore_until_s_) {
      s.forward = 0.6;
      return last_ = avoid(s, in.blobs);
    }
  }
  // …then sweep left, then right, from the heading at the last door.
  if (mode_ != Mode::Search) {
    mode_ = Mode::Search;
    search_angle_ = 0.0;
    search_dir_ = 1;
  }
  if (search_dir_ > 0 && search_angle_ > p_.search_sweep_rad) search_dir_ = -1;
  if (search_dir_ < 0 && search_angle_ < -p_.search_sweep_rad) {
    s.line_seen = false;  // no door anywhere ahead
    return last_ = s;
  }
  s.turn = search_dir_ * p_.search_turn;
  return last_ = s;
}

}  // namespace robocop::control
