#include "sim/arena.h"

namespace robocop::sim {

robot::RobotDescription robot_as_run(const Arena& arena) {
  robot::RobotDescription r = arena.robot;
  r.course.target_diameter_m = arena.target_diameter_m;
  r.course.target_height_m = arena.target_height_m;
  r.course.wall_height_m = arena.wall_height_m;
  return r;
}

const char* to_string(WallSide side) {
  switch (side) {
    case WallSide::West: return "west";
    case WallSide::East: return "east";
    case WallSide::South: return "south";
    case WallSide::North: return "north";
  }
  return "?";
}

const char* to_string(TargetKind kind) {
  return kind == TargetKind::Criminal ? "criminal" : "hostage";
}

const char* to_string(PatchKind kind) {
  switch (kind) {
    case PatchKind::RedPatch: return "red_patch";
    case PatchKind::GreenPatch: return "green_patch";
    case PatchKind::RedLight: return "red_light";
  }
  return "?";
}

}  // namespace robocop::sim
