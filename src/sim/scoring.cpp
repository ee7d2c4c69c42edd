#include "sim/scoring.h"

#include <algorithm>
#include <cmath>

namespace robocop::sim {

ScoreBreakdown score_run(const Rules& rules, const Outcome& o) {
  ScoreBreakdown s;
  s.criminals = rules.criminal_down * o.criminals_down;
  s.hostages_safe = rules.hostage_safe * (o.hostages_total - o.hostages_harmed);
  s.hostages_harmed = rules.hostage_harmed * o.hostages_harmed;
  s.collisions = rules.wall_collision * o.collisions;
  if (o.finished) {
    const double left = std::max(0.0, rules.time_limit_s - o.sim_time_s);
    s.time_bonus = rules.per_second_left * static_cast<int>(std::floor(left));
  }
  return s;
}

int full_points(const Arena& arena, double sim_time_s) {
  Outcome o;
  for (const Room& r : arena.rooms)
    for (const Target& t : r.targets) {
      if (t.kind == TargetKind::Criminal) ++o.criminals_total;
      else ++o.hostages_total;
    }
  o.criminals_down = o.criminals_total;
  o.finished = true;
  o.sim_time_s = sim_time_s;
  return score_run(arena.rules, o).total();
}

}  // namespace robocop::sim
