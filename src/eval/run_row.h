// One run of a sweep, reduced to what evaluation needs: the run's identity
// (index, seeds, darkness) and its outcome. Rows are plain values; a sweep's
// rows in index order are the whole input of aggregation, of the JSON output
// and of a merge, so equal rows give byte-identical reports.
// Wall-clock time is deliberately not part of a row (it differs run to run).
#pragma once

#include <cstdint>
#include <string>

#include "eval/sweep.h"
#include "sim/simulation.h"

namespace robocop::eval {

struct RunRow {
  int index = 0;
  std::uint64_t arena_seed = 0;
  std::uint64_t noise_seed = 0;
  double darkness = 0.0;
  bool finished = false;
  int criminals_total = 0;
  int criminals_neutralised = 0;
  int hostages_total = 0;
  int hostages_harmed = 0;
  int shots_fired = 0;
  int collisions = 0;
  int rooms_completed = 0;
  int rooms_total = 0;
  int score = 0;
  double sim_time_s = 0.0;
  std::string end_reason;  // "finished", "time limit", "controller halted: ..."
  bool operator==(const RunRow&) const = default;
};

RunRow make_run_row(const RunSpec& spec, const sim::RunResult& result);

}  // namespace robocop::eval
