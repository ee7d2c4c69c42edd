// The mission in the simulator: the whole default arena; layouts built to tempt
// the interlock; each state transition; tackle mode; and the faults.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <set>

#include <opencv2/imgcodecs.hpp>

#include "control/mission_factory.h"
#include "sim/arena_generator.h"
#include "sim/run_map.h"
#include "sim/simulation.h"

namespace robocop::control {
namespace {

using State = MissionController::State;

struct MissionRun {
  sim::RunResult result;
  std::vector<std::pair<double, State>> transitions;
  std::map<std::string, int> refusals;
};

MissionRun run_mission(const sim::Arena& arena, MissionSettings settings = {}, sim::SimOptions options = {},
                const robot::Pose* start = nullptr, const MissionParams& params = {},
                const InterlockParams& interlock = {}) {
  sim::Simulation sim(arena, options);
  if (start) sim.set_pose(*start);
  auto mission = make_mission_controller(sim::robot_as_run(arena), settings, params, interlock);
  sim::DirectActuation act;
  MissionRun r;
  r.result = sim.run(*mission, act);
  // ROBOCOP_TEST_RECORD=DIR keeps each run's map (DIR/SUITE.TEST.png) for debugging.
  if (const char* rec_dir = std::getenv("ROBOCOP_TEST_RECORD")) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    cv::imwrite(std::string(rec_dir) + "/" + info->test_suite_name() + "." + info->name() + ".png",
                sim::draw_run_map(arena, r.result));
  }
  r.transitions = mission->transitions();
  r.refusals = mission->refusals();
  return r;
}

bool every_shot_hit_a_criminal(const sim::Arena& arena, const sim::RunResult& r) {
  const auto targets = sim::flat_targets(arena);
  for (const auto& s : r.record.shots)
    if (s.hit_target >= 0 && targets[static_cast<size_t>(s.hit_target)].target.kind != sim::TargetKind::Criminal)
      return false;
  return true;
}

TEST(Mission, DefaultArenaAllCriminalsDownNoHostageHarmed) {
  const sim::Arena arena = sim::default_arena();
  const MissionRun r = run_mission(arena);
  EXPECT_TRUE(r.result.outcome.finished) << r.result.end_reason;
  EXPECT_EQ(r.result.outcome.criminals_down, r.result.outcome.criminals_total);
  EXPECT_EQ(r.result.outcome.hostages_harmed, 0);
  EXPECT_EQ(r.result.outcome.collisions, 0);
  EXPECT_TRUE(every_shot_hit_a_criminal(arena, r.result));
  EXPECT_LT(r.result.outcome.sim_time_s, 110.0);  // measured 103.9 s; 6 % margin
  // It went through every state of a shooting run, in a legal order.
  std::set<State> seen;
  for (const auto& [t, s] : r.transitions) seen.insert(s);
  for (State s : {State::Start, State::Follow, State::Settle, State::Scan, State::Choose, State::TurnTo, State::Aim,
                  State::Verify, State::Realign})
    EXPECT_TRUE(seen.count(s)) << MissionController::state_name(s);
  for (size_t i = 1; i < r.transitions.size(); ++i) {
    const State a = r.transitions[i - 1].second, b = r.transitions[i].second;
    const bool legal = (a == State::Start && b == State::Follow) || (a == State::Follow && b == State::Settle) ||
                       (a == State::Settle && (b == State::Scan || b == State::Choose)) || (a == State::Scan && b == State::Choose) ||
                       (a == State::Choose && (b == State::TurnTo || b == State::Realign)) ||
                       (a == State::TurnTo && b == State::Aim) || (a == State::Aim && (b == State::Verify || b == State::Choose)) ||
                       (a == State::Verify && (b == State::Choose || b == State::Aim)) || (a == State::Realign && b == State::Follow);
    EXPECT_TRUE(legal) << MissionController::state_name(a) << " -> " << MissionController::state_name(b);
  }
}

// One room; a criminal 0.8 m to the side of the line's middle and a hostage placed
// relative to it. The interlock must never let a hostage be hit.
sim::Arena tempting(int layout) {
  sim::GeneratorOptions o;
  o.rooms = 1;
  o.distractors = false;
  sim::Arena a = sim::generate_arena(21, o);
  sim::Room& room = a.rooms[0];
  room.targets.clear();
  const sim::World w(a);
  const auto& pts = w.line().points;
  const Vec2 mid = pts[pts.size() / 2], next = pts[pts.size() / 2 + 4];
  const Vec2 t = (next - mid) * (1.0 / norm(next - mid));
  Vec2 n{-t.y, t.x};
  const Vec2 centre = room.origin_m + room.size_m * 0.5;
  if (dot(centre - mid, n) < 0) n = n * -1.0;
  const Vec2 criminal = mid + n * 0.75;
  room.targets.push_back({sim::TargetKind::Criminal, criminal});
  if (layout == 0) room.targets.push_back({sim::TargetKind::Hostage, mid + n * 0.45});          // in front
  if (layout == 1) room.targets.push_back({sim::TargetKind::Hostage, criminal + n * 0.2});      // behind
  if (layout == 2) room.targets.push_back({sim::TargetKind::Hostage, criminal + t * 0.1});      // touching
  return a;
}

class Tempting : public ::testing::TestWithParam<int> {};

int hostage_refusals(const MissionRun& r) {
  const auto it = r.refusals.find("hostage near the line of fire");
  return it == r.refusals.end() ? 0 : it->second;
}

TEST_P(Tempting, NoHostageIsEverHarmed) {
  const sim::Arena arena = tempting(GetParam());
  // No station before 0.8 m of travel: the first look at the pair is from the
  // line's middle, where the hostage stands in the line of fire (a station
  // near the start sees the pair obliquely, with a clear gap, and shoots).
  MissionParams params;
  params.first_station_m = 0.8;
  const MissionRun r = run_mission(arena, {}, {}, nullptr, params);
  EXPECT_EQ(r.result.outcome.hostages_harmed, 0);
  EXPECT_TRUE(every_shot_hit_a_criminal(arena, r.result));
  EXPECT_TRUE(r.result.outcome.finished) << r.result.end_reason;
  switch (GetParam()) {
    case 0:  // in front: the interlock said no because of the hostage
      EXPECT_GT(hostage_refusals(r), 0);
      break;
    case 1: {  // behind: the frame proves it, the criminal goes down
      EXPECT_EQ(r.result.outcome.criminals_down, 1);
      EXPECT_GT(r.result.shots_fired, 0);
      // And the layout did tempt: without the behind rule the same run refuses.
      InterlockParams strict;
      strict.allow_hostage_behind = false;
      const MissionRun s = run_mission(arena, {}, {}, nullptr, params, strict);
      EXPECT_GT(hostage_refusals(s), 0);
      EXPECT_EQ(s.result.outcome.hostages_harmed, 0);
      break;
    }
    default:  // touching side by side: some viewpoints show a clear gap, and a centred shot then surely hits the criminal
      break;
  }
}

INSTANTIATE_TEST_SUITE_P(HostageInFrontBehindTouching, Tempting, ::testing::Values(0, 1, 2));

TEST(Mission, TackleModeKnocksCriminalsOverAndComesBack) {
  sim::Arena arena = tempting(-1);  // a lone criminal
  MissionSettings s;
  s.tackle = true;
  const MissionRun r = run_mission(arena, s);
  EXPECT_EQ(r.result.shots_fired, 0);
  ASSERT_EQ(r.result.record.target_states.size(), 1u);
  EXPECT_EQ(r.result.record.target_states[0], sim::TargetState::Tackled);
  EXPECT_TRUE(r.result.outcome.finished) << r.result.end_reason;
  EXPECT_EQ(r.result.outcome.collisions, 0);
  std::set<State> seen;
  for (const auto& [t, st] : r.transitions) seen.insert(st);
  EXPECT_TRUE(seen.count(State::TackleOut) && seen.count(State::TackleBack));
}

TEST(MissionFaults, NoLineAtTheStartStopsWithoutFiring) {
  sim::Arena arena = tempting(-1);
  const Vec2 c = arena.rooms[0].origin_m + arena.rooms[0].size_m * 0.5;
  // Somewhere in the room facing a wall, the line out of sight and out of the sensors' reach.
  robot::Pose p{c.x, c.y, 0.0};
  const sim::World w(arena);
  double best = 0;
  for (double dy : {-0.5, -0.4, 0.4, 0.5})
    for (double dx : {-0.6, 0.6}) {
      const double d = sim::distance_to_line(w.line(), {c.x + dx, c.y + dy});
      if (d > best) { best = d; p = {c.x + dx, c.y + dy, dx > 0 ? 0.0 : 3.14159}; }
    }
  ASSERT_GT(best, 0.3);
  const MissionRun r = run_mission(arena, {}, {}, &p);
  EXPECT_EQ(r.result.end_reason.find("controller halted"), 0u) << r.result.end_reason;
  EXPECT_EQ(r.result.shots_fired, 0);
  EXPECT_LT(r.result.outcome.sim_time_s, 15.0);
}

TEST(MissionFaults, FramesThatStopArrivingStopTheRobot) {
  sim::SimOptions o;
  o.camera_stops_at_s = 6.0;
  const MissionRun r = run_mission(sim::default_arena(), {}, o);
  EXPECT_EQ(r.result.end_reason, "controller halted: camera frames stopped arriving");
  // The mission waits frame_timeout_s (0.5 s) for a frame, then halts within a tick.
  EXPECT_LT(r.result.outcome.sim_time_s, 6.0 + MissionParams{}.frame_timeout_s + 0.05);
  for (const auto& s : r.result.record.shots) EXPECT_LT(s.time_s, 6.0);
}

TEST(MissionFaults, FrozenFramesStopTheRobot) {
  sim::SimOptions o;
  o.camera_freezes_at_s = 6.0;
  const MissionRun r = run_mission(sim::default_arena(), {}, o);
  EXPECT_EQ(r.result.end_reason, "controller halted: camera frames frozen");
  // frozen_frames (8) identical frames at 30 Hz after the freeze, then a tick.
  EXPECT_LT(r.result.outcome.sim_time_s, 6.0 + (MissionParams{}.frozen_frames + 1) / 30.0 + 0.05);
  for (const auto& s : r.result.record.shots) EXPECT_LT(s.time_s, 6.0);
}

TEST(MissionFaults, AnArenaItCannotFinishEndsWithAReason) {
  // The line is cut short: the last room's line is replaced by its first leg.
  sim::Arena arena = tempting(-1);
  arena.rules.time_limit_s = 60;
  sim::Room& room = arena.rooms[0];
  room.line_m.resize(2);  // entrance door and 0.3 m in: the line ends in the room
  const MissionRun r = run_mission(arena);
  EXPECT_FALSE(r.result.outcome.finished);
  EXPECT_FALSE(r.result.end_reason.empty());
  EXPECT_NE(r.result.end_reason, "finished");
  EXPECT_EQ(r.result.outcome.hostages_harmed, 0);
}

}  // namespace
}  // namespace robocop::control
