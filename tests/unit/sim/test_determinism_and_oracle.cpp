// Same seed, same run bit for bit; and the oracle proves every generated arena
// solvable with the full points (all criminals down, no hostage harmed, no
// collision, finished).
#include <gtest/gtest.h>

#include <string>

#include "sim/arena_generator.h"
#include "sim/arena_validate.h"
#include "sim/oracle_controller.h"
#include "sim/run_json.h"
#include "sim/scoring.h"

namespace robocop::sim {
namespace {

std::string tick_log(const Arena& arena, std::uint64_t noise_seed, int max_ticks) {
  Simulation sim(arena, SimOptions{120, true, noise_seed});
  OracleController oracle(sim);
  DirectActuation act;
  std::string log;
  TickInfo info;
  for (int i = 0; i < max_ticks && sim.tick(oracle, act, info); ++i) {
    log += tick_to_json_line(info);
    log += '\n';
    // The frame is part of the record: fold a checksum of it in.
    if (info.new_frame) log += std::to_string(cv::sum(sim.last_frame())[0]) + "\n";
  }
  return log;
}

TEST(Determinism, SameSeedGivesAnIdenticalTickLog) {
  Arena arena = default_arena();
  arena.robot.slip_noise = 0.02;  // exercise every random stream
  const std::string a = tick_log(arena, 5, 3000), b = tick_log(arena, 5, 3000);
  ASSERT_GT(a.size(), 100000u);
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a == tick_log(arena, 6, 3000));  // and the seed matters
}

TEST(Oracle, ScoresFullPointsOnTheDefaultArena) {
  const Arena arena = default_arena();
  Simulation sim(arena, SimOptions{120, false, 1});
  OracleController oracle(sim);
  DirectActuation act;
  const RunResult r = sim.run(oracle, act);
  EXPECT_TRUE(r.outcome.finished);
  EXPECT_EQ(r.outcome.criminals_down, r.outcome.criminals_total);
  EXPECT_EQ(r.outcome.hostages_harmed, 0);
  EXPECT_EQ(r.outcome.collisions, 0);
  EXPECT_EQ(r.score.total(), full_points(arena, r.outcome.sim_time_s));
}

TEST(Oracle, EveryGeneratedArenaOver200SeedsIsValidAndSolvedWithFullPoints) {
  int failures = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const Arena arena = generate_arena(seed);
    const auto issue = find_arena_issue(arena);
    EXPECT_FALSE(issue.has_value()) << "seed " << seed << ": " << issue->path << ": " << issue->message;
    Simulation sim(arena, SimOptions{120, false, seed + 1});
    OracleController oracle(sim);
    DirectActuation act;
    const RunResult r = sim.run(oracle, act);
    const bool full = r.outcome.finished && r.outcome.criminals_down == r.outcome.criminals_total &&
                      r.outcome.hostages_harmed == 0 && r.outcome.collisions == 0;
    if (!full) ++failures;
    EXPECT_TRUE(full) << "seed " << seed << ": " << r.end_reason << ", criminals " << r.outcome.criminals_down
                      << "/" << r.outcome.criminals_total << ", hostages harmed " << r.outcome.hostages_harmed
                      << ", collisions " << r.outcome.collisions;
    EXPECT_EQ(r.score.total(), full ? full_points(arena, r.outcome.sim_time_s) : r.score.total());
  }
  EXPECT_EQ(failures, 0);
}

}  // namespace
}  // namespace robocop::sim
