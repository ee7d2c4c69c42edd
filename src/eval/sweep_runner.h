// Runs a sweep (or one shard of it) on a pool of workers.
//
// The caller supplies how one run is done (`RunFn`: from a RunSpec to the
// simulator's RunResult), so this library does not know the controllers; apps/
// binds it to the controller factory. Rows come back in index order and are a
// pure function of (sweep, shard) and the RunFn — never of the job count.
#pragma once

#include <functional>
#include <vector>

#include "eval/run_row.h"
#include "eval/sweep.h"
#include "sim/simulation.h"

namespace robocop::eval {

using RunFn = std::function<sim::RunResult(const RunSpec&)>;
using ProgressFn = std::function<void(std::size_t done, std::size_t total)>;

std::vector<RunRow> run_sweep(const SweepSpec& sweep, const Shard& shard, int jobs, const RunFn& run,
                              const ProgressFn& progress = {});

}  // namespace robocop::eval
