// Runs a sweep (or one shard of it) on a pool of workers.
//
// The caller supplies how one run is done (`RunFn`: from a RunSpec to the
// simulator's RunResult), so this library does not know the controllers; apps/
// binds it to the controller factory. Rows come back in index order and are a
// pure function of (sweep, shard) and the RunFn — never of the job count.
#pragma once

#include <atomic>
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

// The runs `indices` (ascending) of a sweep; once `*stop` is true no new run
// starts (the ones running finish), and `rows` holds the finished runs only,
// in index order, with `interrupted` set.
struct SweepRun {
  std::vector<RunRow> rows;
  bool interrupted = false;
};
SweepRun run_sweep_indices(const SweepSpec& sweep, const std::vector<int>& indices, int jobs, const RunFn& run,
                           const ProgressFn& progress, const std::atomic<bool>* stop);

}  // namespace robocop::eval
