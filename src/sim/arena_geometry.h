// Geometry derived from an Arena: wall segments with their door openings,
// the door frames, door centres, and the dense line through all rooms.
//
// Guarantees: wall segments never cross a door opening; a door's frame is
// `door_frame_m` of wall on each side of its opening, tagged DoorFrame; the
// dense line is the rooms' control polylines joined end to end with every
// corner rounded to `line_corner_radius_m` (a circular fillet tangent to both
// legs) and sampled every `kLineStep_m` along its length, so it is continuous
// through every door.
#pragma once

#include <optional>
#include <vector>

#include "robot/pose.h"
#include "sim/arena.h"

namespace robocop::sim {

inline constexpr double kLineStep_m = 0.005;

enum class WallMaterial { Wall, DoorFrame };

struct WallSegment {
  Vec2 a, b;                  // end points; walls are vertical, 0..wall_height
  WallMaterial material = WallMaterial::Wall;
  int room = 0;
  WallSide side = WallSide::West;
  double offset_a_m = 0.0;    // position of `a` along its room wall (as Door::offset_m)
};

// End points of the full side of a room, lower-left end first.
struct SideExtent {
  Vec2 start, end;
};
SideExtent side_extent(const Room& room, WallSide side);

// Point at `offset_m` along a side, and the unit normal pointing into the room.
Vec2 point_on_side(const Room& room, WallSide side, double offset_m);
Vec2 inward_normal(WallSide side);
Vec2 door_centre(const Room& room, const Door& door);

std::vector<WallSegment> build_walls(const Arena& arena);

struct DenseLine {
  std::vector<Vec2> points;       // every kLineStep_m (last step may be shorter)
  std::vector<double> s_m;        // arc length at each point
  std::vector<int> room;          // room index of each point
  double length_m() const { return s_m.empty() ? 0.0 : s_m.back(); }
};

// Rounds the corners of a polyline with circular fillets of `radius_m` and
// samples it every `step_m`. Throws std::invalid_argument if a corner's fillet
// does not fit in its legs (each leg must hold the tangent lengths of both ends).
std::vector<Vec2> round_and_sample(const std::vector<Vec2>& polyline, double radius_m,
                                   double step_m);

DenseLine build_dense_line(const Arena& arena);

// Largest change of heading at a control-polyline vertex, in degrees.
double max_corner_turn_deg(const std::vector<Vec2>& polyline);

// Shortest distance from p to the dense line (brute force; for checks, not per tick).
double distance_to_line(const DenseLine& line, Vec2 p);

using robot::Pose;

// Where the robot starts: on the line, just inside room 0's entrance, facing along it.
Pose start_pose(const Arena& arena, const DenseLine& line);

// Index of the room containing p, if any (interior, boundary included).
std::optional<int> room_containing(const Arena& arena, Vec2 p);

}  // namespace robocop::sim
