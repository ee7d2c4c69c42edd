#include "eval/sweep_runner.h"

#include <optional>

#include "eval/worker_pool.h"

namespace robocop::eval {

SweepRun run_sweep_indices(const SweepSpec& sweep, const std::vector<int>& indices, int jobs, const RunFn& run,
                           const ProgressFn& progress, const std::atomic<bool>* stop) {
  validate(sweep);
  std::vector<std::optional<RunRow>> slots(indices.size());
  run_indexed(
      indices.size(), jobs,
      [&](std::size_t k) {
        const RunSpec spec = run_spec(sweep, indices[k]);
        slots[k] = make_run_row(spec, run(spec));
      },
      [&](std::size_t done) {
        if (progress) progress(done, indices.size());
      },
      stop);
  SweepRun out;
  for (auto& s : slots) {
    if (s) out.rows.push_back(std::move(*s));
    else out.interrupted = true;
  }
  return out;
}

std::vector<RunRow> run_sweep(const SweepSpec& sweep, const Shard& shard, int jobs, const RunFn& run,
                              const ProgressFn& progress) {
  return run_sweep_indices(sweep, shard_indices(sweep.arenas, shard), jobs, run, progress, nullptr).rows;
}

}  // namespace robocop::eval
