// `robocop robot` and `robocop sim --robot` end to end: the built executable
// (ROBOCOP_EXE), its exit codes, messages and the files it writes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../../common/cli_run.h"
#include "config/robot_file.h"
#include "config/robot_schema.h"

namespace robocop::sim {
namespace {

#ifdef ROBOCOP_EXE

namespace fs = std::filesystem;
using robocop::testing::CliRun;
CliRun run(const std::string& args) { return robocop::testing::run_cli(ROBOCOP_EXE, args); }

class RobotCli : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("robocop_robot_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(RobotCli, DefaultWritesTheBuiltInRobotAndCheckAcceptsIt) {
  const CliRun w = run("robot --default --out '" + path("r.yaml") + "'");
  ASSERT_EQ(w.exit_code, 0) << w.output;
  EXPECT_NE(w.output.find("wrote "), std::string::npos);
  EXPECT_TRUE(config::robots_equal(config::load_robot_file(path("r.yaml")), robot::RobotDescription{}));
  const CliRun c = run("robot --check '" + path("r.yaml") + "'");
  EXPECT_EQ(c.exit_code, 0) << c.output;
  EXPECT_EQ(c.output.rfind("ok: ", 0), 0u) << c.output;
  EXPECT_NE(c.output.find("camera 320x240"), std::string::npos) << c.output;
}

TEST_F(RobotCli, BadFilesAndFlagsExitTwoNamingWhatWasWrong) {
  std::ofstream(path("bad.yaml")) << "robocop_robot: 1\nshooter:\n  range_m: -1\n";
  const CliRun bad = run("robot --check '" + path("bad.yaml") + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("bad.yaml:3:12: shooter.range_m: got -1"), std::string::npos) << bad.output;
  const CliRun none = run("robot");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.output.find("expected one of --default, --check or --keys"), std::string::npos) << none.output;
  const CliRun nofolder = run("robot --default --out '" + path("no/such/r.yaml") + "'");
  EXPECT_EQ(nofolder.exit_code, 2);
  EXPECT_NE(nofolder.output.find("does not exist"), std::string::npos) << nofolder.output;
  EXPECT_FALSE(fs::exists(path("no")));
  const CliRun sim_bad = run("sim --robot '" + path("bad.yaml") + "'");
  EXPECT_EQ(sim_bad.exit_code, 2) << sim_bad.output;
  EXPECT_NE(sim_bad.output.find("shooter.range_m"), std::string::npos) << sim_bad.output;
}

TEST_F(RobotCli, SimRunsTheGivenRobot) {
  // A robot too wide for the default arena's doors is refused before anything runs.
  robot::RobotDescription wide;
  wide.width_m = 0.5;
  config::save_robot_file(wide, path("wide.yaml"));
  const CliRun w = run("sim --robot '" + path("wide.yaml") + "'");
  EXPECT_EQ(w.exit_code, 2) << w.output;
  EXPECT_NE(w.output.find("this robot does not fit the arena: rooms[0].entrance.width_m"), std::string::npos)
      << w.output;
  // A robot that sees nothing colourful (a 1x1 camera) cannot find a criminal: the
  // robot file reached the mission.
  robot::RobotDescription blind;
  blind.camera.width_px = 1;
  blind.camera.height_px = 1;
  config::save_robot_file(blind, path("blind.yaml"));
  const CliRun b = run("sim --json --robot '" + path("blind.yaml") + "'");
  EXPECT_EQ(b.exit_code, 0) << b.output;
  EXPECT_NE(b.output.find("\"criminals_neutralised\":0"), std::string::npos) << b.output;
}

#endif

}  // namespace
}  // namespace robocop::sim
