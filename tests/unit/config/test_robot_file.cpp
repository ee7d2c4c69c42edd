// Robot description files: round trip with every key changed, the built-in
// robot as written by `robot --default`, strictness over the broken corpus
// (tests/data/robots/broken, made by make_broken.py), the good samples, the
// atomic save, and docs/robot.md's key tables against the schema.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <unistd.h>

#include "common/errors.h"
#include "config/robot_file.h"
#include "config/robot_schema.h"
#include "../../common/expected_tsv.h"
#include "docs_tables.h"

namespace robocop::config {
namespace {

const std::filesystem::path kRobots = std::filesystem::path(ROBOCOP_TEST_DATA) / "robots";

robot::RobotDescription every_key_changed() {
  robot::RobotDescription r;
  r.name = "odd \"name\" \\ with\tescapes";
  r.wheel_radius_m = 0.0351;
  r.wheel_separation_m = 1.0 / 7.0;
  r.max_wheel_speed_radps = 13.5;
  r.motor_time_constant_s = 0.05;
  r.slip_noise = 0.02;
  r.length_m = 0.21;
  r.width_m = 0.19;
  r.tackle_speed_mps = 0.2;
  r.camera = {640, 480, 62.2, 0.18, 20.0, 0.07, 15.0, true, 0.065};
  r.line_sensors = {5, 0.016, 0.1, 0.005, 10.0, 880.0, 130.0};
  r.shooter = {12, 3.0, 0.3, 0.6, 0.11, 0.13};
  r.course = {0.11, 0.3, 0.35};
  return r;
}

TEST(RobotFile, RoundTripOfEveryKey) {
  const robot::RobotDescription r = every_key_changed();
  const std::string text = robot_to_yaml(r);
  const robot::RobotDescription back = parse_robot_yaml(text, "rt.yaml");
  EXPECT_TRUE(robots_equal(r, back)) << text;
  EXPECT_EQ(robot_to_yaml(back), text);
  // robots_equal sees a change in any one field of any section.
  robot::RobotDescription other = r;
  other.camera.tilt_deg += 1e-12;
  EXPECT_FALSE(robots_equal(r, other));
  other = r;
  other.course.wall_height_m = 0.31;
  EXPECT_FALSE(robots_equal(r, other));
}

TEST(RobotFile, TheWrittenDefaultIsTheBuiltInRobot) {
  EXPECT_TRUE(robots_equal(parse_robot_yaml(robot_to_yaml({}), "d.yaml"), robot::RobotDescription{}));
  EXPECT_TRUE(robots_equal(load_robot_file((kRobots / "good" / "default.yaml").string()), robot::RobotDescription{}));
  // Every key may be left out: the minimal file is the built-in robot too.
  EXPECT_TRUE(robots_equal(load_robot_file((kRobots / "good" / "minimal.yaml").string()), robot::RobotDescription{}));
  const robot::RobotDescription w = load_robot_file((kRobots / "good" / "webcam_640.yaml").string());
  EXPECT_EQ(w.camera.width_px, 640);
  EXPECT_EQ(w.camera.hfov_deg, 62.2);
  EXPECT_EQ(w.shooter.range_m, 3.0);
  EXPECT_EQ(w.wheel_radius_m, robot::RobotDescription{}.wheel_radius_m);
}

using Case = testing::ExpectedError;

std::vector<Case> broken_cases() { return testing::read_expected_tsv((kRobots / "broken" / "expected.tsv").string()); }

TEST(RobotFile, EveryBrokenFileIsRejectedWithTheKeyNamed) {
  const std::vector<Case> cases = broken_cases();
  ASSERT_GE(cases.size(), 20u);
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(kRobots / "broken")) files += e.path().extension() == ".yaml";
  EXPECT_EQ(files, cases.size()) << "every broken file is listed in expected.tsv";
  for (const Case& c : cases) {
    const std::string path = (kRobots / "broken" / c.file).string();
    try {
      load_robot_file(path);
      ADD_FAILURE() << c.file << " was accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(path + ":", 0), 0u) << m;
      if (c.file != "empty.yaml") {
        EXPECT_TRUE(std::regex_search(m.substr(path.size()), std::regex("^:[0-9]+:[0-9]+: "))) << m;
      }
      EXPECT_NE(m.find(c.fragment), std::string::npos) << c.file << "\n  got: " << m << "\n  expected: ..." << c.fragment;
    }
  }
}

TEST(RobotFile, SaveIsAtomicAndAMissingFileIsBadInput) {
  const auto dir = std::filesystem::temp_directory_path() / ("robocop_robot_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "r.yaml").string();
  save_robot_file(every_key_changed(), path);
  EXPECT_TRUE(robots_equal(load_robot_file(path), every_key_changed()));
  size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u) << "no temporary left behind";
  EXPECT_THROW(save_robot_file({}, (dir / "missing" / "r.yaml").string()), std::runtime_error);
  try {
    load_robot_file((dir / "nope.yaml").string());
    ADD_FAILURE() << "a missing file was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.yaml: cannot open the robot file"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(RobotFile, DocsListEveryKeyAsTheSchemaHasIt) {
  const std::string doc = testing::read_doc(std::string(ROBOCOP_SOURCE_DIR) + "/docs/robot.md");
  ASSERT_FALSE(doc.empty()) << "docs/robot.md";
  EXPECT_EQ(testing::first_missing_line(doc, robot_keys_markdown()), "")
      << "docs/robot.md's key tables differ from the schema: paste `robocop robot --keys`";
}

}  // namespace
}  // namespace robocop::config
