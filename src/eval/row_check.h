// Whether a run row read from a file can be what robocop wrote: `--merge` and
// `--resume` trust nothing they read.
//
// A row passes when its counts are non-negative and within the arena's
// totals (1 to 4 criminals and hostages per room, the sweep's room count),
// its end reason is one the simulator gives ("finished", "time limit",
// "controller halted: ..."), `finished` agrees with it, its simulated time is
// finite, non-negative and within the time limit, and its score is what the
// rules of a generated arena (sim::Rules{}) give for its counts.
#pragma once

#include <string>

#include "eval/run_row.h"
#include "eval/sweep.h"

namespace robocop::eval {

// "" when the row passes; otherwise what is wrong, naming the field
// ("criminals_neutralised: 105 is more than criminals_total 9").
std::string row_problem(const RunRow& row, const SweepSpec& sweep);

}  // namespace robocop::eval
