// A whole mission on the built-in default arena, driven by the ground-truth
// oracle, once through the ideal DirectActuation and once through the real
// firmware under simavr: same outcome (criminals down, hostages harmed,
// rooms, end reason). Durations and the score are printed for the record.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "fil/firmware_actuation.h"
#include "sim/arena_generator.h"
#include "sim/oracle_controller.h"
#include "sim/simulation.h"

namespace {

robocop::sim::RunResult run_mission(robocop::sim::Actuation& actuation) {
  robocop::sim::SimOptions options;
  options.render = false;
  options.seed = 12345;
  robocop::sim::Simulation simulation(robocop::sim::default_arena(), options);
  robocop::sim::OracleController oracle(simulation);
  return simulation.run(oracle, actuation);
}

}  // namespace

TEST(MissionFil, FirmwareInTheLoopReachesTheSameOutcomeAsDirect) {
  robocop::sim::DirectActuation direct;
  const auto a = run_mission(direct);
  auto fw = robocop::fil::make_firmware_actuation(ROBOCOP_FW_ELF_ATMEGA16);
  const auto t0 = std::chrono::steady_clock::now();
  const auto b = run_mission(*fw);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("direct:   %s, %.1f s, score %d, criminals %d/%d, hostages harmed %d, rooms %d/%d, shots %d\n",
              a.end_reason.c_str(), a.outcome.sim_time_s, a.score.total(), a.outcome.criminals_down,
              a.outcome.criminals_total, a.outcome.hostages_harmed, a.rooms_completed, a.rooms_total, a.shots_fired);
  std::printf("firmware: %s, %.1f s, score %d, criminals %d/%d, hostages harmed %d, rooms %d/%d, shots %d "
              "(%.1f s wall)\n",
              b.end_reason.c_str(), b.outcome.sim_time_s, b.score.total(), b.outcome.criminals_down,
              b.outcome.criminals_total, b.outcome.hostages_harmed, b.rooms_completed, b.rooms_total, b.shots_fired,
              wall);
  EXPECT_EQ(b.end_reason, a.end_reason);
  EXPECT_EQ(b.outcome.criminals_down, a.outcome.criminals_down);
  EXPECT_EQ(b.outcome.hostages_harmed, a.outcome.hostages_harmed);
  EXPECT_EQ(b.rooms_completed, a.rooms_completed);
}
