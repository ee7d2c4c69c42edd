// Doors remembered in the odometry frame — the door follower's memory.
//
// Each sighting of a door (its centre and, when seen close, the wall's normal,
// both in the camera's frame) is carried into the odometry frame by the pose
// it was seen from, and joins the door within `associate_m`, else starts a new
// one. A door's centre is the mean of its sightings weighted by 1/d⁴ (a near
// sighting's floor depths are much finer); its normal the weighted mean of the
// close sightings' normals (`normal_valid`) — or, before any, the direction
// from the door to where it was first seen from — snapped, when `snap_to_axes`, to the nearest
// of the four directions of the odometry frame: the arena's rooms are
// axis-aligned rectangles and the robot starts square to the entrance wall,
// so every wall is square to the start heading (up to the odometry's drift).
//
// Doors passed through (and the entrance behind the start) are remembered
// too: the goal is the nearest door, seen at least `min_views` times, farther
// than `passed_exclusion_m` from every passed one, whose total weight is at
// least `min_weight_share` of the best-seen such door's (a stray pairing seen
// from afar does not lead the robot into a wall). The normal is oriented
// towards the side the robot is on when asked.
#pragma once

#include <optional>
#include <vector>

#include "common/vec2.h"
#include "robot/pose.h"

namespace robocop::control {

struct DoorMapParams {
  double associate_m = 0.35;       // doors are metres apart; a sighting's error is decimetres
  double passed_exclusion_m = 0.45;
  int min_views = 2;
  double min_weight_share = 0.25;  // of the best-seen unpassed door's weight, to be a goal
  bool snap_to_axes = true;
  double camera_forward_m = 0.08;  // camera ahead of the axle centre
  double weight_min_distance_m = 0.3;  // sightings nearer than this weigh as if this far (1/d⁴ stays bounded)
};

struct MappedDoor {
  Vec2 centre;        // odometry frame [m]
  Vec2 normal;        // unit, from the wall into the robot's side
  int views = 0;
};

class DoorMap {
public:
  explicit DoorMap(DoorMapParams params = {}) : p_(params) {}

  // One sighting from `pose`: centre and normal in the camera frame (x
  // forward, y left); `normal_valid` when close enough to trust it.
  void add_sighting(const robot::Pose& pose, Vec2 centre_cam, Vec2 normal_cam, bool normal_valid);
  void mark_passed(Vec2 centre) { passed_.push_back(centre); }
  bool is_passed(Vec2 centre) const;

  // The door to head for from `robot`, or nullopt.
  std::optional<MappedDoor> goal(Vec2 robot) const;
  size_t size() const { return doors_.size(); }

private:
  struct Door {
    Vec2 centre_sum{0, 0};
    double weight = 0.0;
    Vec2 normal_sum{0, 0};
    Vec2 first_seen_from{0, 0};
    int views = 0;
    Vec2 centre() const { return centre_sum * (1.0 / weight); }
  };
  Vec2 snap(Vec2 n) const;

  DoorMapParams p_;
  std::vector<Door> doors_;
  std::vector<Vec2> passed_;
};

}  // namespace robocop::control
