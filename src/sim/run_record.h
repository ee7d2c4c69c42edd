// What a simulated run leaves behind for the map and the report: the robot's
// trajectory, every shot with where it ended, and each target's outcome.
// Targets are indexed in "flat order": room 0's targets first, in file order,
// then room 1's, and so on (see flat_targets()).
#pragma once

#include <vector>

#include "sim/arena.h"
#include "sim/arena_geometry.h"

namespace robocop::sim {

enum class TargetState { Standing, Shot, Tackled };

struct ShotRecord {
  double time_s = 0.0;
  Vec2 from_m;
  Vec2 to_m;              // where the projectile stopped (hit point or end of range)
  int hit_target = -1;    // flat target index, or -1
  bool hit_wall = false;
};

struct RunRecord {
  std::vector<Pose> trajectory;         // one pose per tick
  std::vector<ShotRecord> shots;
  std::vector<TargetState> target_states;  // flat order
  std::vector<Vec2> collisions_m;       // where each wall collision began
};

struct FlatTarget {
  Target target;
  int room = 0;
};
std::vector<FlatTarget> flat_targets(const Arena& arena);

}  // namespace robocop::sim
