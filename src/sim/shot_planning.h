// Ground-truth shot planning: from which point of the line can a criminal be
// shot with nothing else in the shooter's dispersion cone?
//
// Used by the arena generator (every criminal must have such a point) and by
// the `oracle` controller. A plan guarantees, for the documented shooter model
// (aim error normal with sigma dispersion_deg, truncated at 3 sigma), that a
// shot aimed at the criminal's axis from the planned pose hits the criminal and
// nothing else: no standing target other than the aim lies within the cone
// widened by a safety margin, and at the criminal's distance the cone stays
// inside the criminal's radius — from the planned point and from 1.5 cm around
// it (ahead, behind, left, right), since a robot stops only that precisely.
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

// Whether a shot from a robot whose axle stands at `axle_m`, aimed at the
// target's axis, is safe and sure: range within [0.30, range − 0.4] m, the 3σ
// cone inside the target's radius, and every other standing target clear of
// the cone by a margin (4 cm for hostages). `distance_m` gets muzzle-to-axis.
bool line_of_fire_clear(const Arena& arena, const std::vector<FlatTarget>& targets, int target_index,
                        const std::vector<bool>& standing, Vec2 axle_m, double* distance_m = nullptr);

// `standing[i]` tells whether flat target i still stands (fallen ones do not
// block). Only line points at arc length >= min_s_m are considered.
std::optional<ShotPlan> plan_shot(const Arena& arena, const DenseLine& line,
                                  const std::vector<FlatTarget>& targets, int target_index,
                                  const std::vector<bool>& standing, double min_s_m = 0.0);

}  // namespace robocop::sim
