// The gun: hits, misses, occlusion by a hostage and by walls, magazine, cooldown.
#include <gtest/gtest.h>

#include "sim/shooter.h"
#include "sim/simulation.h"
#include "sim_fixtures.h"

namespace robocop::sim {
namespace {

using testing::empty_room;
using testing::room_centre;

struct ShooterTest : ::testing::Test {
  Arena arena = empty_room();
  Vec2 c = room_centre(arena);
  Pose pose{c.x - 0.6, c.y, 0.0};  // in the room, facing east
};

TEST_F(ShooterTest, HitsTheCriminalStraightAhead) {
  World world(arena);
  std::vector<TargetInstance> targets{{{c.x + 0.4, c.y}, TargetKind::Criminal, false}};
  const ShotRecord s = fly_projectile(world, targets, pose, 0.0, 0.0);
  EXPECT_EQ(s.hit_target, 0);
  EXPECT_FALSE(s.hit_wall);
  // Stops on the cylinder's near face: muzzle at x - 0.6 + 0.10, face at x + 0.35.
  EXPECT_NEAR(s.to_m.x, c.x + 0.35, 1e-9);
}

TEST_F(ShooterTest, MissesWhenAimedBeside) {
  World world(arena);
  std::vector<TargetInstance> targets{{{c.x + 0.4, c.y + 0.08}, TargetKind::Criminal, false}};
  const ShotRecord s = fly_projectile(world, targets, pose, 0.0, 0.0);
  EXPECT_EQ(s.hit_target, -1);
  EXPECT_GT(s.to_m.x, c.x + 0.45);  // flew on past it (to a wall, or out of a door)
}

TEST_F(ShooterTest, AHostageInFrontTakesTheShot) {
  World world(arena);
  std::vector<TargetInstance> targets{{{c.x + 0.4, c.y}, TargetKind::Criminal, false},
                                      {{c.x, c.y + 0.03}, TargetKind::Hostage, false}};
  EXPECT_EQ(fly_projectile(world, targets, pose, 0.0, 0.0).hit_target, 1);
  targets[1].fallen = true;  // a fallen one is below the muzzle: no longer in the way
  EXPECT_EQ(fly_projectile(world, targets, pose, 0.0, 0.0).hit_target, 0);
}

TEST_F(ShooterTest, WallsBlockAndRangeEnds) {
  World world(arena);
  // Facing west from near the west wall: wall at 0.3 m, criminal beyond it outside.
  const Vec2 o = arena.rooms[0].origin_m;
  const Pose west{o.x + 0.4, o.y + 0.2, 3.14159265358979323846};
  std::vector<TargetInstance> targets{{{o.x - 0.3, o.y + 0.2}, TargetKind::Criminal, false}};
  const ShotRecord s = fly_projectile(world, targets, west, 0.0, 0.0);
  EXPECT_EQ(s.hit_target, -1);
  EXPECT_TRUE(s.hit_wall);
  EXPECT_NEAR(s.to_m.x, o.x, 1e-9);
  // Out of range: a criminal 3 m away in open space is not reached.
  std::vector<TargetInstance> far{{{pose.x_m + 3.0, pose.y_m}, TargetKind::Criminal, false}};
  Arena open = arena;
  open.rooms[0].size_m = {6.0, 1.5};
  World open_world(open);
  const ShotRecord m = fly_projectile(open_world, far, pose, 0.0, 0.0);
  EXPECT_EQ(m.hit_target, -1);
  EXPECT_NEAR(norm(m.to_m - m.from_m), arena.robot.shooter.range_m, 1e-9);
}

TEST_F(ShooterTest, AimErrorIsTruncatedAtThreeSigma) {
  Rng rng(1);
  const double sigma = arena.robot.shooter.dispersion_deg * 3.14159265358979323846 / 180;
  double sum2 = 0;
  for (int i = 0; i < 20000; ++i) {
    const double e = draw_aim_error_rad(arena.robot.shooter, rng);
    ASSERT_LE(std::fabs(e), 3 * sigma);
    sum2 += e * e;
  }
  EXPECT_NEAR(std::sqrt(sum2 / 20000), sigma * 0.986, sigma * 0.03);  // truncated normal's sd
}

TEST_F(ShooterTest, MagazineAndCooldown) {
  // The trigger held every tick for 3 s: shots leave only every cooldown
  // (0.5 s), and the magazine of 2 runs dry.
  arena.robot.shooter.magazine = 2;
  arena.rules.time_limit_s = 3.0;
  Simulation sim(arena, SimOptions{120, false, 1});
  sim.set_pose(pose);
  testing::ScriptedController trigger([](const robot::Observation&) { return testing::wheels(0, 0, true); });
  DirectActuation act;
  const RunResult r = sim.run(trigger, act);
  ASSERT_EQ(r.shots_fired, 2);
  EXPECT_EQ(sim.rounds_left(), 0);
  EXPECT_GE(r.record.shots[1].time_s - r.record.shots[0].time_s, arena.robot.shooter.cooldown_s);
  EXPECT_LT(r.record.shots[1].time_s - r.record.shots[0].time_s, arena.robot.shooter.cooldown_s + 0.02);
}

}  // namespace
}  // namespace robocop::sim
