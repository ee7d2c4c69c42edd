// The rules' arithmetic: a run's outcome to its score (docs/rules.md).
//
// score = criminal_down · criminals knocked down (shot or tackled)
//       + hostage_safe · hostages unharmed at the end
//       + hostage_harmed · hostages hit or tackled
//       + wall_collision · wall collisions
//       + per_second_left · whole seconds left of the time limit, counted only
//         when the run finished (left the last room's exit door).
#pragma once

#include "sim/arena.h"

namespace robocop::sim {

struct Outcome {
  int criminals_total = 0;
  int criminals_down = 0;
  int hostages_total = 0;
  int hostages_harmed = 0;
  int collisions = 0;
  bool finished = false;
  double sim_time_s = 0.0;
};

struct ScoreBreakdown {
  int criminals = 0, hostages_safe = 0, hostages_harmed = 0, collisions = 0, time_bonus = 0;
  int total() const { return criminals + hostages_safe + hostages_harmed + collisions + time_bonus; }
};

ScoreBreakdown score_run(const Rules& rules, const Outcome& outcome);

// The most a run in this arena can score if it finishes at `sim_time_s`.
int full_points(const Arena& arena, double sim_time_s);

}  // namespace robocop::sim
