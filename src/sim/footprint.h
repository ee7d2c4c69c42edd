// The robot's footprint and what it touches: an oriented rectangle
// (length_m × width_m, centred on the axle) against wall segments and the
// targets' circular bases.
//
// Used by the physics to stop the robot at walls and to detect tackles. Exact
// for the rectangle: a wall touches when the segment intersects or lies inside
// the rectangle; a cylinder touches when its circle overlaps the rectangle.
#pragma once

#include <vector>

#include "sim/arena.h"
#include "sim/arena_geometry.h"

namespace robocop::sim {

struct Footprint {
  Vec2 centre;
  double theta_rad = 0.0;
  double half_length_m = 0.10;  // along the heading
  double half_width_m = 0.10;
};

Footprint footprint_at(const robot::RobotDescription& robot, const Pose& pose);

// True if the segment [a, b] intersects the footprint (boundary included).
bool touches_segment(const Footprint& fp, Vec2 a, Vec2 b);
// True if a circle of radius r at c overlaps the footprint.
bool touches_circle(const Footprint& fp, Vec2 c, double r);

// Index of the first wall segment the footprint touches, or -1.
int first_wall_touched(const Footprint& fp, const std::vector<WallSegment>& walls);

}  // namespace robocop::sim
