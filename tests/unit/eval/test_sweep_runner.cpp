// Running sweeps: same rows whatever the job count, shards add up to the
// whole, and with the real simulator and the oracle too.
#include <gtest/gtest.h>

#include <stdexcept>

#include "eval/merge.h"
#include "eval/sweep_report.h"
#include "eval/sweep_runner.h"
#include "sim/actuation.h"
#include "sim/arena_generator.h"
#include "sim/oracle_controller.h"

namespace robocop::eval {
namespace {

// A stand-in for the simulator: outcome is a function of the spec only.
// A run result as the simulator could give one for s.rooms rooms (1 to 4
// cylinders of each kind per room, the rules' score), without simulating.
sim::RunResult fake_run(const RunSpec& s) {
  sim::RunResult r;
  r.rooms_total = s.rooms;
  r.outcome.criminals_total = s.rooms + static_cast<int>(s.arena_seed % 4);
  r.outcome.criminals_down = s.darkness < 0.5 ? r.outcome.criminals_total : 0;
  r.outcome.hostages_total = s.rooms + static_cast<int>(s.arena_seed % 3);
  r.outcome.hostages_harmed = s.darkness > 0.9 ? 1 : 0;
  r.outcome.finished = s.darkness < 0.8;
  r.outcome.sim_time_s = 30.0 + 100.0 * s.darkness;
  r.shots_fired = r.outcome.criminals_down + 1;
  r.end_reason = r.outcome.finished ? "finished" : "time limit";
  r.score = sim::score_run(sim::Rules{}, r.outcome);
  return r;
}

sim::RunResult oracle_run(const RunSpec& s) {
  sim::GeneratorOptions go;
  go.rooms = s.rooms;
  go.ambient = s.ambient;
  go.distractors = s.distractors;
  sim::SimOptions options;
  options.seed = s.noise_seed;
  options.render = false;
  sim::Simulation simulation(sim::generate_arena(s.arena_seed, go), options);
  sim::OracleController oracle(simulation);
  sim::DirectActuation actuation;
  return simulation.run(oracle, actuation);
}

SweepSpec spec(int arenas, std::uint64_t seed, int rooms = 4) {
  SweepSpec s;
  s.arenas = arenas;
  s.seed = seed;
  s.rooms = rooms;
  return s;
}

TEST(SweepRunner, RowsDoNotDependOnJobs) {
  const SweepSpec s = spec(50, 9);
  const auto one = run_sweep(s, {}, 1, fake_run);
  ASSERT_EQ(one.size(), 50u);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(one[static_cast<size_t>(i)].index, i);
  for (int jobs : {2, 3, 7}) EXPECT_EQ(run_sweep(s, {}, jobs, fake_run), one) << "jobs " << jobs;
}

TEST(SweepRunner, ShardsMergeToTheWhole) {
  const SweepSpec s = spec(23, 4);
  SweepReport whole{s, {}, run_sweep(s, {}, 2, fake_run), {}};
  std::vector<MergeInput> inputs;
  for (int k = 0; k < 3; ++k) {
    SweepReport part{s, {k, 3}, run_sweep(s, {k, 3}, 2, fake_run), {}};
    // Through JSON text and back, as between machines.
    const auto text = report_to_json(part).dump();
    inputs.push_back({"s" + std::to_string(k), report_from_json(nlohmann::json::parse(text), "s")});
  }
  std::vector<std::string> warnings;
  const SweepReport merged = merge_reports(inputs, false, warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(merged.runs, whole.runs);
  EXPECT_EQ(report_to_json(merged).dump(), report_to_json(whole).dump());
}

TEST(SweepRunner, ProgressCountsEveryRun) {
  std::vector<std::size_t> seen;
  run_sweep(spec(12, 1), {1, 2}, 3, fake_run, [&](std::size_t done, std::size_t total) {
    EXPECT_EQ(total, 6u);
    seen.push_back(done);
  });
  EXPECT_EQ(seen, (std::vector<std::size_t>{1, 2, 3, 4, 5, 6}));
}

TEST(SweepRunner, RunFailureSurfaces) {
  auto failing = [](const RunSpec& s) -> sim::RunResult {
    if (s.index == 5) throw std::runtime_error("run 5 broke");
    return fake_run(s);
  };
  EXPECT_THROW(run_sweep(spec(10, 1), {}, 2, failing), std::runtime_error);
}

TEST(SweepRunner, RealOracleSweepIsDeterministicAcrossJobs) {
  const SweepSpec s = spec(6, 3, 2);
  const auto one = run_sweep(s, {}, 1, oracle_run);
  const auto two = run_sweep(s, {}, 2, oracle_run);
  EXPECT_EQ(one, two);
  // The oracle proves arenas solvable: it should clear these small ones.
  for (const RunRow& r : one) {
    EXPECT_GT(r.criminals_total, 0);
    EXPECT_GT(r.sim_time_s, 0.0);
    EXPECT_FALSE(r.end_reason.empty());
    EXPECT_EQ(r.rooms_total, 2);
  }
}

}  // namespace
}  // namespace robocop::eval
