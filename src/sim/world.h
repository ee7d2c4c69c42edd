// The static world of one arena, derived once: the arena itself, its dense
// line, wall segments, floor raster and surface materials. Everything the
// renderer, physics and sensors share and that never changes during a run.
#pragma once

#include <vector>

#include "sim/arena.h"
#include "sim/arena_geometry.h"
#include "sim/floor_map.h"
#include "sim/materials.h"
#include "sim/run_record.h"

namespace robocop::sim {

// A patch placed on one wall segment: u along the segment from its end a [m].
struct PlacedPatch {
  int segment = 0;
  float u0_m = 0, u1_m = 0, z0_m = 0, z1_m = 0;
  PatchKind kind = PatchKind::RedPatch;
};

class World {
public:
  explicit World(Arena arena);  // its materials: default_materials() with the arena's paints

  const Arena& arena() const { return arena_; }
  const DenseLine& line() const { return line_; }
  const std::vector<WallSegment>& walls() const { return walls_; }
  const std::vector<PlacedPatch>& patches() const { return patches_; }
  const FloorMap& floor() const { return floor_; }
  const Materials& materials() const { return materials_; }
  const std::vector<FlatTarget>& targets() const { return targets_; }

private:
  Arena arena_;
  Materials materials_;
  DenseLine line_;
  std::vector<WallSegment> walls_;
  std::vector<PlacedPatch> patches_;
  std::vector<FlatTarget> targets_;
  FloorMap floor_;
};

}  // namespace robocop::sim
