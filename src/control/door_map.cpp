#include "control/door_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace robocop::control {

void DoorMap::add_sighting(const robot::Pose& pose, Vec2 centre_cam, Vec2 normal_cam, bool normal_valid) {
  const Vec2 camera = Vec2{pose.x_m, pose.y_m} + unit(pose.theta_rad) * p_.camera_forward_m;
  const Vec2 centre = camera + rotate(centre_cam, pose.theta_rad);
  const double d = std::max(norm(centre_cam), p_.weight_min_distance_m);
  const double w = 1.0 / (d * d * d * d);  // a near sighting's depths are much finer
  Door* best = nullptr;
  double best_d = p_.associate_m;
  for (Door& door : doors_) {
    const double dd = norm(door.centre() - centre);
    if (dd < best_d) {
      best_d = dd;
      best = &door;
    }
  }
  if (!best) {
    doors_.push_back({});
    best = &doors_.back();
    best->first_seen_from = camera;
  }
  best->centre_sum = best->centre_sum + centre * w;
  best->weight += w;
  // The wall's direction only from close sightings: far ones, measured, led
  // more doors astray than the direction the door was first seen from.
  if (normal_valid) best->normal_sum = best->normal_sum + rotate(normal_cam, pose.theta_rad) * w;
  ++best->views;
}

bool DoorMap::is_passed(Vec2 centre) const {
  for (const Vec2& p : passed_)
    if (norm(p - centre) < p_.passed_exclusion_m) return true;
  return false;
}

Vec2 DoorMap::snap(Vec2 n) const {
  if (!p_.snap_to_axes) return n * (1.0 / std::max(norm(n), 1e-9));
  if (std::fabs(n.x) >= std::fabs(n.y)) return {n.x >= 0 ? 1.0 : -1.0, 0.0};
  return {0.0, n.y >= 0 ? 1.0 : -1.0};
}

std::optional<MappedDoor> DoorMap::goal(Vec2 robot) const {
  std::optional<MappedDoor> out;
  // A door seen well (its weight) beats a stray pairing seen from afar once.
  double best_weight = 0.0;
  for (const Door& door : doors_)
    if (door.views >= p_.min_views && !is_passed(door.centre())) best_weight = std::max(best_weight, door.weight);
  double best = std::numeric_limits<double>::infinity();
  for (const Door& door : doors_) {
    if (door.views < p_.min_views || door.weight < p_.min_weight_share * best_weight) continue;
    const Vec2 c = door.centre();
    if (is_passed(c)) continue;
    const double d = norm(c - robot);
    if (d >= best) continue;
    Vec2 n = norm(door.normal_sum) > 1e-12 ? door.normal_sum : door.first_seen_from - c;
    n = snap(n);
    if (dot(n, robot - c) < 0) n = n * -1.0;  // into the robot's side of the wall
    best = d;
    out = MappedDoor{c, n, door.views};
  }
  return out;
}

}  // namespace robocop::control
