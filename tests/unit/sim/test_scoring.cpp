// Every scoring rule, alone and together (defaults: +100, +50, -200, -10, +1/s, 300 s).
#include <gtest/gtest.h>

#include "sim/scoring.h"

namespace robocop::sim {
namespace {

Outcome base() {
  Outcome o;
  o.criminals_total = 5;
  o.hostages_total = 4;
  o.sim_time_s = 120.4;
  return o;
}

TEST(Scoring, CriminalDownIsPlus100Each) {
  Outcome o = base();
  o.criminals_down = 3;
  EXPECT_EQ(score_run(Rules{}, o).criminals, 300);
}

TEST(Scoring, EachUnharmedHostageIsPlus50AtTheEnd) {
  Outcome o = base();
  EXPECT_EQ(score_run(Rules{}, o).hostages_safe, 200);
  o.hostages_harmed = 1;
  EXPECT_EQ(score_run(Rules{}, o).hostages_safe, 150);
}

TEST(Scoring, HarmedHostageIsMinus200) {
  Outcome o = base();
  o.hostages_harmed = 2;
  EXPECT_EQ(score_run(Rules{}, o).hostages_harmed, -400);
}

TEST(Scoring, WallCollisionIsMinus10) {
  Outcome o = base();
  o.collisions = 3;
  EXPECT_EQ(score_run(Rules{}, o).collisions, -30);
}

TEST(Scoring, WholeSecondsLeftCountOnlyWhenFinished) {
  Outcome o = base();  // 300 - 120.4 = 179.6 s left -> 179
  EXPECT_EQ(score_run(Rules{}, o).time_bonus, 0);
  o.finished = true;
  EXPECT_EQ(score_run(Rules{}, o).time_bonus, 179);
  o.sim_time_s = 301;
  EXPECT_EQ(score_run(Rules{}, o).time_bonus, 0);
}

TEST(Scoring, TotalAddsTheParts) {
  Outcome o = base();
  o.criminals_down = 5;
  o.hostages_harmed = 1;
  o.collisions = 2;
  o.finished = true;
  // 500 + 150 - 200 - 20 + 179
  EXPECT_EQ(score_run(Rules{}, o).total(), 609);
}

TEST(Scoring, RulesAreConfigurable) {
  Rules r;
  r.criminal_down = 7;
  r.hostage_safe = 0;
  r.wall_collision = -1;
  r.per_second_left = 0;
  Outcome o = base();
  o.criminals_down = 2;
  o.collisions = 4;
  o.finished = true;
  EXPECT_EQ(score_run(r, o).total(), 10);
}

}  // namespace
}  // namespace robocop::sim
