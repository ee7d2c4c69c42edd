// validate_arena / find_arena_issue: each rule fires on a minimal defect of a
// valid arena, with the key path in file terms; rules the broken-file corpus
// does not reach are covered here.
#include <gtest/gtest.h>

#include <functional>

#include "common/errors.h"
#include "sim/arena_generator.h"
#include "sim/arena_geometry.h"
#include "sim/arena_validate.h"

namespace robocop::sim {
namespace {

// A valid arena that goes east then north (seed 12 of the default options:
// exits east, east, north, east), so joins on both kinds of wall are tested.
Arena base() {
  Arena a = generate_arena(12);
  EXPECT_EQ(a.rooms[2].exit.wall, WallSide::North);
  return a;
}

void expect_issue(const std::function<void(Arena&)>& mutate, const std::string& path,
                  const std::string& fragment) {
  Arena a = base();
  ASSERT_FALSE(find_arena_issue(a).has_value());
  mutate(a);
  const auto issue = find_arena_issue(a);
  ASSERT_TRUE(issue.has_value()) << "no issue found, expected " << path;
  EXPECT_EQ(issue->path, path) << issue->message;
  EXPECT_NE(issue->message.find(fragment), std::string::npos) << issue->path << ": " << issue->message;
  EXPECT_NE(issue->message.find("expected"), std::string::npos) << issue->message;
}

TEST(ArenaValidate, ValidArenaHasNoIssue) {
  EXPECT_FALSE(find_arena_issue(base()).has_value());
  EXPECT_NO_THROW(validate_arena(base(), "x.yaml"));
}

TEST(ArenaValidate, ThrowsInputErrorWithSourceAndPath) {
  Arena a = base();
  a.lighting.ambient = -0.1;
  try {
    validate_arena(a, "my.yaml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "my.yaml: lighting.ambient: got -0.1, expected a number in [0, 1]");
  }
}

TEST(ArenaValidate, ScalarParameters) {
  expect_issue([](Arena& a) { a.wall_height_m = 0; }, "geometry.wall_height_m", "positive");
  expect_issue([](Arena& a) { a.line_width_m = -0.01; }, "geometry.line_width_m", "positive");
  expect_issue([](Arena& a) { a.target_diameter_m = 0; }, "geometry.target_diameter_m", "positive");
  expect_issue([](Arena& a) { a.door_frame_m = -1; }, "geometry.door_frame_m", "[0, 0.5]");
  expect_issue([](Arena& a) { a.lighting.read_noise_dn = -1; }, "lighting.read_noise_dn", ">= 0");
  expect_issue([](Arena& a) { a.lighting.shot_noise_gain = -1; }, "lighting.shot_noise_gain", ">= 0");
  expect_issue([](Arena& a) { a.lighting.colour_cast[1] = -1; }, "lighting.colour_cast[1]", "[0, 4]");
  expect_issue([](Arena& a) { a.lighting.headlight_half_angle_deg = 90; }, "lighting.headlight_half_angle_deg", "(0, 90)");
  expect_issue([](Arena& a) { a.robot.camera.width_px = 0; }, "camera.width_px", "[1, 1920]");
  expect_issue([](Arena& a) { a.robot.camera.height_px = -240; }, "camera.height_px", "[1, 1080]");
  expect_issue([](Arena& a) { a.robot.camera.hfov_deg = 0; }, "camera.hfov_deg", "(0, 180)");
  expect_issue([](Arena& a) { a.robot.camera.rate_hz = 0; }, "camera.rate_hz", "positive");
  expect_issue([](Arena& a) { a.robot.wheel_radius_m = 0; }, "robot.wheel_radius_m", "positive");
  expect_issue([](Arena& a) { a.robot.width_m = -0.2; }, "robot.width_m", "positive");
  expect_issue([](Arena& a) { a.robot.line_sensors.dark_reading = 950; }, "robot.line_sensors.white_reading",
               "more than dark_reading");
  expect_issue([](Arena& a) { a.robot.shooter.range_m = 0; }, "robot.shooter.range_m", "positive");
  expect_issue([](Arena& a) { a.robot.shooter.magazine = -1; }, "robot.shooter.magazine", "[0, 1000]");
  expect_issue([](Arena& a) { a.robot.shooter.cooldown_s = -0.1; }, "robot.shooter.cooldown_s", ">= 0");
  expect_issue([](Arena& a) { a.rules.time_limit_s = 0; }, "rules.time_limit_s", "positive");
}

TEST(ArenaValidate, RoomsAndDoors) {
  expect_issue([](Arena& a) { a.rooms.clear(); }, "rooms", "expected 1 to 8");
  expect_issue([](Arena& a) { a.rooms[1].size_m.y = 0; }, "rooms[1].size[1]", "positive");
  expect_issue([](Arena& a) { a.rooms[0].size_m.x = 11; }, "rooms[0].size[0]", "up to 10");
  // The robot got wider: the generator's 0.45 m doors are now too narrow.
  expect_issue([](Arena& a) { a.robot.width_m = 0.4; }, "rooms[0].entrance.width_m", "at least robot.width_m + 0.1");
  // Room 3's entrance is the north door of room 2: moving room 3 up 2 cm breaks the wall line.
  expect_issue([](Arena& a) { a.rooms[3].origin_m.y += 0.02; }, "rooms[3].entrance.wall", "wall line");
  expect_issue(
      [](Arena& a) {
        a.rooms[3].entrance.wall = WallSide::West;
        a.rooms[3].entrance.offset_m = 0.75;
      },
      "rooms[3].entrance.wall",
               "expected south");
  expect_issue([](Arena& a) { a.rooms[1].entrance.width_m += 0.01; }, "rooms[1].entrance.width_m",
               "the width of rooms[0].exit");
  // Within the centre tolerance the join passes; beyond it, it fails.
  expect_issue([](Arena& a) { a.rooms[1].entrance.offset_m += 0.02; }, "rooms[1].entrance.offset_m",
               "within 0.01 m");
  expect_issue(
      [](Arena& a) {
        a.rooms[0].exit.wall = WallSide::West;
        a.rooms[0].exit.offset_m = a.rooms[0].entrance.offset_m + 0.3;
      },
      "rooms[0].exit.offset_m", "overlaps the entrance");
}

TEST(ArenaValidate, Line) {
  expect_issue([](Arena& a) { a.rooms[2].line_m.resize(2); }, "rooms[2].line", "expected 3 to 64");
  expect_issue([](Arena& a) { a.rooms[2].line_m[1].x = -5; }, "rooms[2].line[1]", "outside the room");
  expect_issue([](Arena& a) { a.rooms[1].line_m.back().y += 0.02; },
               "rooms[1].line[" + std::to_string(base().rooms[1].line_m.size() - 1) + "]", "exit door's centre");
  expect_issue([](Arena& a) { a.rooms[0].line_m.insert(a.rooms[0].line_m.begin() + 1, a.rooms[0].line_m[1]); },
               "rooms[0].line", "repeats its neighbour");
}

TEST(ArenaValidate, LineEndsWithinToleranceButJoinDoesNotRound) {
  // Room 0's line ends 5 mm beside the door centre (allowed) at a right angle to
  // its last leg: the joined line then has a 5 mm leg that cannot hold fillets.
  Arena a = base();
  Vec2& end = a.rooms[0].line_m.back();
  end.y += 0.005;
  const auto issue = find_arena_issue(a);
  ASSERT_TRUE(issue.has_value());
  EXPECT_EQ(issue->path, "rooms");
  EXPECT_NE(issue->message.find("joined through the doors"), std::string::npos) << issue->message;
}

TEST(ArenaValidate, Targets) {
  expect_issue(
      [](Arena& a) {
        for (Target& t : a.rooms[1].targets) t.kind = TargetKind::Criminal;
      },
      "rooms[1].targets", "found 0 hostages");
  expect_issue([](Arena& a) { a.rooms[3].targets[0].position_m = a.rooms[3].origin_m; }, "rooms[3].targets[0].at",
               "wall clearance");
}

TEST(ArenaValidate, TooManyOfAKindIsReported) {
  // A room with nothing in the way: targets in a column far from the line.
  Arena a = generate_arena(1, {.rooms = 1});
  Room& r = a.rooms[0];
  const DenseLine line = build_dense_line(a);
  std::vector<Vec2> spots;
  for (double x = 0.2; x < 1.9 && spots.size() < 6; x += 0.15)
    for (double y = 0.2; y < 1.35 && spots.size() < 6; y += 0.15)
      if (distance_to_line(line, {x, y}) > 0.3) spots.push_back({x, y});
  ASSERT_EQ(spots.size(), 6u);
  r.targets.clear();
  r.targets.push_back({TargetKind::Hostage, spots[0]});
  for (int k = 1; k < 6; ++k) r.targets.push_back({TargetKind::Criminal, spots[static_cast<size_t>(k)]});
  const auto issue = find_arena_issue(a);
  ASSERT_TRUE(issue.has_value());
  EXPECT_EQ(issue->path, "rooms[0].targets[5]");
  EXPECT_NE(issue->message.find("more than 4 criminals"), std::string::npos) << issue->message;
}

TEST(ArenaValidate, Patches) {
  Arena a = base();
  ASSERT_FALSE(a.rooms[0].patches.empty() && a.rooms[1].patches.empty());
  const size_t r = a.rooms[0].patches.empty() ? 1 : 0;
  const std::string p = "rooms[" + std::to_string(r) + "].patches[0]";
  expect_issue([r](Arena& x) { x.rooms[r].patches[0].centre_z_m = 0.29; }, p + ".centre_z_m", "on the wall");
  expect_issue([r](Arena& x) { x.rooms[r].patches[0].offset_m = -1; }, p + ".offset_m", "inside the");
  expect_issue([r](Arena& x) { x.rooms[r].patches[0].width_m = 0; }, p + ".width_m", "positive");
  expect_issue([r](Arena& x) { x.rooms[r].patches[0].height_m = 0.5; }, p + ".height_m", "up to 0.3");
}

TEST(ArenaValidate, FirstIssueIsStable) {
  Arena a = base();
  a.rules.time_limit_s = -1;
  a.lighting.ambient = 3;
  a.rooms[2].targets[0].position_m = {100, 100};
  for (int i = 0; i < 3; ++i) EXPECT_EQ(find_arena_issue(a)->path, "lighting.ambient");
}

}  // namespace
}  // namespace robocop::sim
