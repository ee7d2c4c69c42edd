// `robocop eval --record DIR --record-worst K`: after a sweep, its K worst
// runs by score (ties: the lower run index first) are run again, recorded,
// into DIR/run-INDEX/ (report.html, video, logs, map: sim_session.h), and
// DIR/index.html lists them with their scores and links to their reports.
// A recorded run is the sweep's run (same arena, seeds, controller); if its
// result ever differed from the sweep's row, a warning says so.
#pragma once

#include <string>
#include <vector>

#include "eval/run_row.h"
#include "eval/sweep.h"

namespace robocop::cli {

// Positions in `rows` of the k lowest scores, worst first.
std::vector<std::size_t> worst_runs(const std::vector<eval::RunRow>& rows, int k);

// Bad input before the sweep starts (InputError): K outside 1..runs, a
// folder without K or K without a folder, an unusable folder.
void check_record_worst(const std::string& dir, int k, std::size_t runs);

// Records the worst runs on `jobs` workers; progress and warnings on stderr.
void record_worst_runs(const eval::SweepSpec& sweep, const std::vector<eval::RunRow>& rows, int k,
                       const std::string& dir, int jobs);

}  // namespace robocop::cli
