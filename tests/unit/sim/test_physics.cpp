// The body in the world: walls stop it and count collisions once per contact,
// fast contact knocks a cylinder over (a tackle), slow contact is blocked,
// leaving the last exit door finishes the run.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "sim/footprint.h"
#include "sim/simulation.h"
#include "sim_fixtures.h"

namespace robocop::sim {
namespace {

using testing::empty_room;
using testing::room_centre;
using testing::ScriptedController;
using testing::wheels;

RunResult drive(Arena arena, Pose start, double duty_l, double duty_r, double seconds,
                Simulation** out = nullptr) {
  arena.rules.time_limit_s = seconds;
  static std::unique_ptr<Simulation> keep;
  keep = std::make_unique<Simulation>(arena, SimOptions{120, false, 1});
  keep->set_pose(start);
  ScriptedController c([&](const robot::Observation&) { return wheels(duty_l, duty_r); });
  DirectActuation act;
  RunResult r = keep->run(c, act);
  if (out) *out = keep.get();
  return r;
}

TEST(Footprint, SegmentAndCircleContact) {
  const Footprint fp{{0, 0}, 0.0, 0.1, 0.1};
  EXPECT_TRUE(touches_segment(fp, {0.1, -1}, {0.1, 1}));     // grazes the front edge
  EXPECT_FALSE(touches_segment(fp, {0.1001, -1}, {0.1001, 1}));
  EXPECT_TRUE(touches_segment(fp, {-0.05, 0}, {0.05, 0}));   // wholly inside
  const Footprint turned{{0, 0}, 3.14159265358979323846 / 4, 0.1, 0.1};
  EXPECT_TRUE(touches_segment(turned, {0.14, -1}, {0.14, 1}));  // corner reaches 0.1414
  EXPECT_FALSE(touches_segment(turned, {0.142, -1}, {0.142, 1}));
  EXPECT_TRUE(touches_circle(fp, {0.149, 0}, 0.05));
  EXPECT_FALSE(touches_circle(fp, {0.151, 0}, 0.05));
  EXPECT_FALSE(touches_circle(fp, {0.14, 0.14}, 0.05));  // corner: distance 0.0566
}

TEST(Physics, WallStopsTheRobotAndCountsOneCollisionPerContact) {
  const Arena a = empty_room();
  const Vec2 c = room_centre(a);
  const double east = a.rooms[0].origin_m.x + a.rooms[0].size_m.x;
  Simulation* sim = nullptr;
  // Full speed east for 5 s from the centre: it reaches the east wall and stays.
  const RunResult r = drive(a, {c.x, c.y - 0.3, 0.0}, 1.0, 1.0, 5.0, &sim);
  EXPECT_EQ(r.outcome.collisions, 1);
  EXPECT_LE(sim->pose().x_m + 0.1, east + 1e-9);
  EXPECT_GT(sim->pose().x_m + 0.1, east - 0.01);  // stopped within a step of it
  EXPECT_EQ(r.score.collisions, a.rules.wall_collision);
}

TEST(Physics, BackingOffAndHittingAgainIsASecondCollision) {
  Arena a = empty_room();
  a.rules.time_limit_s = 8.0;
  const Vec2 c = room_centre(a);
  Simulation sim(a, SimOptions{120, false, 1});
  sim.set_pose({c.x, c.y - 0.3, 0.0});
  ScriptedController ctl([](const robot::Observation& o) {
    const double phase = std::fmod(o.time_s, 4.0);
    return phase < 3.0 ? wheels(1, 1) : wheels(-1, -1);  // 3 s forward, 1 s back
  });
  DirectActuation act;
  EXPECT_EQ(sim.run(ctl, act).outcome.collisions, 2);
}

TEST(Physics, FastContactTacklesACylinder) {
  Arena a = empty_room();
  const Vec2 c = room_centre(a);
  a.rooms[0].targets.push_back({TargetKind::Criminal, {c.x + 0.4, c.y - 0.3}});
  Simulation* sim = nullptr;
  const RunResult r = drive(a, {c.x - 0.2, c.y - 0.3, 0.0}, 1.0, 1.0, 2.0, &sim);
  EXPECT_EQ(r.record.target_states[0], TargetState::Tackled);
  EXPECT_EQ(r.outcome.criminals_down, 1);
  EXPECT_EQ(r.score.criminals, a.rules.criminal_down);
}

TEST(Physics, SlowContactIsBlocked) {
  // 0.2 duty: 0.2 * 12 * 0.035 = 0.084 m/s, below the 0.15 m/s tackle speed.
  Arena a = empty_room();
  const Vec2 c = room_centre(a);
  a.rooms[0].targets.push_back({TargetKind::Hostage, {c.x + 0.4, c.y - 0.3}});
  Simulation* sim = nullptr;
  const RunResult r = drive(a, {c.x - 0.2, c.y - 0.3, 0.0}, 0.2, 0.2, 6.0, &sim);
  EXPECT_EQ(r.record.target_states[0], TargetState::Standing);
  EXPECT_EQ(r.outcome.hostages_harmed, 0);
  EXPECT_EQ(r.outcome.collisions, 0);  // a cylinder is not a wall
  EXPECT_NEAR(sim->pose().x_m, c.x + 0.4 - 0.05 - 0.1, 0.01);  // pressed against it
}

TEST(Physics, TacklingAHostageHarmsIt) {
  Arena a = empty_room();
  const Vec2 c = room_centre(a);
  a.rooms[0].targets.push_back({TargetKind::Hostage, {c.x + 0.4, c.y - 0.3}});
  const RunResult r = drive(a, {c.x - 0.2, c.y - 0.3, 0.0}, 1.0, 1.0, 2.0);
  EXPECT_EQ(r.outcome.hostages_harmed, 1);
  EXPECT_EQ(r.score.hostages_harmed, a.rules.hostage_harmed);
  EXPECT_EQ(r.score.hostages_safe, 0);
}

TEST(Physics, LeavingTheLastExitFinishes) {
  const Arena a = empty_room();
  const Room& room = a.rooms[0];
  const Vec2 door = door_centre(room, room.exit);
  const Vec2 n = inward_normal(room.exit.wall);
  // Stand 0.3 m inside the exit door, facing out, and drive.
  const Vec2 start = door + n * 0.3;
  const RunResult r = drive(a, {start.x, start.y, std::atan2(-n.y, -n.x)}, 0.6, 0.6, 10.0);
  EXPECT_TRUE(r.outcome.finished);
  EXPECT_EQ(r.end_reason, "finished");
  EXPECT_EQ(r.rooms_completed, 1);
  EXPECT_EQ(r.outcome.collisions, 0);
  EXPECT_LT(r.outcome.sim_time_s, 2.0);
}

TEST(Physics, TimeLimitEndsTheRun) {
  const Arena a = empty_room();
  const Vec2 c = room_centre(a);
  const RunResult r = drive(a, {c.x, c.y, 0.0}, 0.0, 0.0, 1.5);
  EXPECT_FALSE(r.outcome.finished);
  EXPECT_EQ(r.end_reason, "time limit");
  EXPECT_NEAR(r.outcome.sim_time_s, 1.5, 1.0 / 120);
  EXPECT_EQ(r.score.time_bonus, 0);
}

// The camera renders at the robot's camera.rate_hz: over 2 s of a 120 Hz
// physics clock, 15 Hz gives 30 frames, 50 Hz (2.4 ticks a frame) 100, and a
// camera faster than the physics one frame a tick.
TEST(Physics, CameraRendersAtItsRate) {
  for (const auto& [rate_hz, frames] : std::vector<std::pair<double, int>>{{15, 30}, {30, 60}, {50, 100}, {240, 240}}) {
    Arena a = empty_room();
    a.rules.time_limit_s = 2.0;
    a.robot.camera.rate_hz = rate_hz;
    Simulation sim(a, SimOptions{120, true, 1});
    sim.set_pose({room_centre(a).x, room_centre(a).y, 0.0});
    ScriptedController ctl([](const robot::Observation&) { return wheels(0, 0); });
    DirectActuation act;
    EXPECT_EQ(sim.run(ctl, act).frames, frames) << rate_hz << " Hz";
  }
}

}  // namespace
}  // namespace robocop::sim
