#include "eval/run_row.h"

namespace robocop::eval {

RunRow make_run_row(const RunSpec& spec, const sim::RunResult& r) {
  RunRow row;
  row.index = spec.index;
  row.arena_seed = spec.arena_seed;
  row.noise_seed = spec.noise_seed;
  row.darkness = spec.darkness;
  row.finished = r.outcome.finished;
  row.criminals_total = r.outcome.criminals_total;
  row.criminals_neutralised = r.outcome.criminals_down;
  row.hostages_total = r.outcome.hostages_total;
  row.hostages_harmed = r.outcome.hostages_harmed;
  row.shots_fired = r.shots_fired;
  row.collisions = r.outcome.collisions;
  row.rooms_completed = r.rooms_completed;
  row.rooms_total = r.rooms_total;
  row.score = r.score.total();
  row.sim_time_s = r.outcome.sim_time_s;
  row.end_reason = r.end_reason;
  return row;
}

}  // namespace robocop::eval
