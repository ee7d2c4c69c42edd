#include "eval/sweep_runner.h"

#include "eval/worker_pool.h"

namespace robocop::eval {

std::vector<RunRow> run_sweep(const SweepSpec& sweep, const Shard& shard, int jobs, const RunFn& run,
                              const ProgressFn& progress) {
  validate(sweep);
  const std::vector<int> indices = shard_indices(sweep.arenas, shard);
  std::vector<RunRow> rows(indices.size());
  run_indexed(
      indices.size(), jobs,
      [&](std::size_t k) {
        const RunSpec spec = run_spec(sweep, indices[k]);
        rows[k] = make_run_row(spec, run(spec));
      },
      [&](std::size_t done) {
        if (progress) progress(done, indices.size());
      });
  return rows;
}

}  // namespace robocop::eval
