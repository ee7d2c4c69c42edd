// The robot an arena runs with: the built-in robot, a robot file the arena
// names (relative to the arena's folder), the arena's `robot`/`camera`
// sections over it key by key, a robot given by the caller replacing all of
// it; what the writer writes of it; the course's sizes told to the robot; and
// docs/arena.md's key tables against the schema.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "../config/docs_tables.h"
#include "common/errors.h"
#include "config/robot_file.h"
#include "config/robot_schema.h"
#include "sim/arena_generator.h"
#include "sim/arena_schema.h"
#include "sim/arena_yaml.h"

namespace robocop::sim {
namespace {

class ArenaRobot : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("robocop_arena_robot_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_ / "robots");
    robot_.name = "wide eyes";
    robot_.camera.hfov_deg = 75.0;
    robot_.camera.width_px = 400;
    robot_.shooter.range_m = 3.0;
    config::save_robot_file(robot_, (dir_ / "robots" / "wide.yaml").string());
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // The text of generate_arena(4) with `extra` inserted before its rules.
  std::string arena_text(const std::string& extra) const {
    std::string t = arena_to_yaml(generate_arena(4));
    t.insert(t.find("rules:\n"), extra);
    return t;
  }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  std::filesystem::path dir_;
  robot::RobotDescription robot_;
};

TEST_F(ArenaRobot, AnArenaWithoutRobotKeysRunsTheBuiltInRobot) {
  const Arena a = parse_arena_yaml(arena_to_yaml(generate_arena(4)), "a.yaml");
  EXPECT_TRUE(config::robots_equal(a.robot, robot::RobotDescription{}));
  EXPECT_EQ(arena_to_yaml(a).find("camera:"), std::string::npos) << "nothing of the robot is written";
  EXPECT_EQ(arena_to_yaml(a).find("robot:"), std::string::npos);
}

TEST_F(ArenaRobot, TheNamedRobotFileWithTheArenasOverridesOnTop) {
  const std::string path =
      write("a.yaml", arena_text("robot_file: \"robots/wide.yaml\"\ncamera:\n  tilt_deg: 18\nrobot:\n  shooter:\n    magazine: 9\n"));
  const Arena a = load_arena_file(path);
  EXPECT_EQ(a.robot.name, "wide eyes");
  EXPECT_EQ(a.robot.camera.hfov_deg, 75.0);     // from the robot file
  EXPECT_EQ(a.robot.camera.tilt_deg, 18.0);     // the arena's override
  EXPECT_EQ(a.robot.shooter.magazine, 9);       // the arena's override
  EXPECT_EQ(a.robot.shooter.range_m, 3.0);      // from the robot file
  EXPECT_EQ(a.robot_base.camera.tilt_deg, 15.0);
  // Written back: the file's name and only the two overrides.
  const std::string text = arena_to_yaml(a);
  EXPECT_NE(text.find("robot_file: \"robots/wide.yaml\""), std::string::npos);
  EXPECT_NE(text.find("camera:  # over the robot's camera\n  tilt_deg: 18\n"), std::string::npos) << text;
  EXPECT_NE(text.find("robot:  # over the robot\n  shooter:\n    magazine: 9\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("hfov_deg"), std::string::npos) << text;
  const Arena b = load_arena_file(write("b.yaml", text));
  EXPECT_TRUE(config::robots_equal(a.robot, b.robot));
}

TEST_F(ArenaRobot, ARobotGivenByTheCallerReplacesTheArenasRobot) {
  const std::string path = write("a.yaml", arena_text("robot_file: \"robots/missing.yaml\"\ncamera:\n  tilt_deg: 18\n"));
  robot::RobotDescription mine;
  mine.camera.width_px = 640;
  const Arena a = load_arena_file(path, &mine);
  EXPECT_TRUE(config::robots_equal(a.robot, mine)) << "neither the robot file nor the overrides apply";
}

TEST_F(ArenaRobot, BrokenOrMissingRobotFilesAreBadInputAtTheKey) {
  const std::string missing = write("m.yaml", arena_text("robot_file: \"robots/nope.yaml\"\n"));
  try {
    load_arena_file(missing);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("m.yaml:"), std::string::npos) << m;
    EXPECT_NE(m.find(": robot_file: "), std::string::npos) << m;
    EXPECT_NE(m.find("nope.yaml: cannot open the robot file"), std::string::npos) << m;
  }
  std::ofstream(dir_ / "robots" / "bad.yaml") << "robocop_robot: 1\ncamera:\n  width_px: 0\n";
  try {
    load_arena_file(write("b.yaml", arena_text("robot_file: \"robots/bad.yaml\"\n")));
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:3:13: camera.width_px: got 0"), std::string::npos) << e.what();
  }
  // An override that breaks a rule is reported at the arena's key.
  try {
    parse_arena_yaml(arena_text("robot:\n  width_m: 0.4\n"), "w.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("entrance.width_m"), std::string::npos) << e.what();
  }
}

TEST_F(ArenaRobot, TheRobotIsToldTheCoursesSizes) {
  Arena a = generate_arena(4);
  a.target_height_m = 0.3;
  a.target_diameter_m = 0.12;
  a.wall_height_m = 0.4;
  a.robot.course = {};  // whatever the robot file said
  const robot::RobotDescription r = robot_as_run(a);
  EXPECT_EQ(r.course.target_height_m, 0.3);
  EXPECT_EQ(r.course.target_diameter_m, 0.12);
  EXPECT_EQ(r.course.wall_height_m, 0.4);
}

TEST(ArenaDocs, DocsListEveryKeyAsTheSchemaHasIt) {
  const std::string doc = robocop::testing::read_doc(std::string(ROBOCOP_SOURCE_DIR) + "/docs/arena.md");
  ASSERT_FALSE(doc.empty()) << "docs/arena.md";
  const std::string generated = arena_keys_markdown();
  size_t from = 0;
  while (true) {  // block by block, so that the message names the section
    const size_t start = generated.find("<!-- keys:", from);
    if (start == std::string::npos) break;
    const size_t end = generated.find("<!-- /keys -->\n", start) + 15;
    const std::string block = generated.substr(start, end - start);
    EXPECT_EQ(robocop::testing::first_missing_line(doc, block), "")
        << "docs/arena.md differs from the schema in " << block.substr(0, block.find('\n'))
        << ": paste `robocop arena --keys`";
    from = end;
  }
}

}  // namespace
}  // namespace robocop::sim
