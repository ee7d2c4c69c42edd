// Ground-truth shot planning: from which point of the line can a criminal be
// shot with nothing else in the shooter's dispersion cone?
//
// Used by the arena generator (every criminal must have such a point) and by
// the `oracle` controller. A plan guarantees, for the documented shooter model
// (aim error normal with sigma dispersion_deg, truncated at 3 sigma), that a
// shot aimed at the criminal's axis from the planned pose hits the criminal and
// nothing else: no standing target other than the aim lies within the cone
// widened by a safety margin, and at the criminal's distance the cone stays
// inside the criminal's radius.
#pragma once

#include <optional>
#include <vector>

#include "sim/arena.h"
#include "sim/arena_geometry.h"
#include "sim/run_record.h"

namespace robocop::sim {

struct ShotPlan {
  size_t line_index = 0;     // index into DenseLine::points
  double s_m = 0.0;          // arc length of that point
  Vec2 robot_position_m;     // where the robot's axle centre stands
  double aim_heading_rad = 0.0;
  double distance_m = 0.0;   // muzzle to the criminal's axis
};

// `standing[i]` tells whether flat target i still stands (fallen ones do not block).
std::optional<ShotPlan> plan_shot(const Arena& arena, const DenseLine& line,
                                  const std::vector<FlatTarget>& targets, int target_index,
                                  const std::vector<bool>& standing);

}  // namespace robocop::sim
