// `robocop arena` end to end: runs the built executable (ROBOCOP_EXE) and
// checks exit codes, messages and the files it writes.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "../../common/cli_run.h"
#include "sim/arena_yaml.h"
#include "sim/arena_generator.h"
#include "sim/default_arena.h"
#include "sim/map_draw.h"

namespace robocop::sim {
namespace {

#ifdef ROBOCOP_EXE

namespace fs = std::filesystem;
const fs::path kArenas = fs::path(ROBOCOP_TEST_DATA) / "arenas";

using robocop::testing::CliRun;
CliRun run(const std::string& args) { return robocop::testing::run_cli(ROBOCOP_EXE, args); }

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class ArenaCli : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("robocop_arena_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ArenaCli, CheckBrokenFileExitsTwoNamingFileAndKeyPath) {
  const struct {
    const char* file;
    const char* key_path;
  } cases[] = {{"target_on_line.yaml", "rooms[0].targets[1].at"},
               {"unknown_key.yaml", "rooms[0].colour"},
               {"overlapping_rooms.yaml", "rooms[1].origin"},
               {"quoted_number.yaml", "rooms[0].entrance.offset_m"},
               {"empty.yaml", "the file is empty"}};
  for (const auto& c : cases) {
    const std::string path = (kArenas / "broken" / c.file).string();
    const CliRun r = run("arena --check '" + path + "'");
    EXPECT_EQ(r.exit_code, 2) << c.file << ": " << r.output;
    EXPECT_NE(r.output.find(path), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.key_path), std::string::npos) << r.output;
  }
}

TEST_F(ArenaCli, CheckGoodFilePrintsOk) {
  const std::string path = (kArenas / "good" / "two_rooms_minimal.yaml").string();
  const CliRun r = run("arena --check '" + path + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("ok: " + path + ": \"two rooms\", 2 rooms, 4 criminals, 5 hostages", 0), 0u) << r.output;
}

TEST_F(ArenaCli, SameSeedGivesByteIdenticalFiles) {
  const fs::path a = dir_ / "a.yaml", b = dir_ / "b.yaml", c = dir_ / "c.yaml";
  EXPECT_EQ(run("arena --seed 42 --rooms 5 --out '" + a.string() + "'").exit_code, 0);
  EXPECT_EQ(run("arena --seed 42 --rooms 5 --out '" + b.string() + "'").exit_code, 0);
  EXPECT_EQ(run("arena --seed 43 --rooms 5 --out '" + c.string() + "'").exit_code, 0);
  EXPECT_FALSE(read(a).empty());
  EXPECT_EQ(read(a), read(b));
  EXPECT_NE(read(a), read(c));
  const Arena arena = load_arena_file(a.string());
  EXPECT_EQ(arena.rooms.size(), 5u);
  EXPECT_EQ(arena.seed, 42u);
}

TEST_F(ArenaCli, GeneratorOptionsReachTheFile) {
  const fs::path a = dir_ / "a.yaml";
  ASSERT_EQ(run("arena --seed 3 --rooms 2 --ambient 0.5 --no-distractors --out '" + a.string() + "'").exit_code, 0);
  const Arena arena = load_arena_file(a.string());
  EXPECT_EQ(arena.rooms.size(), 2u);
  EXPECT_EQ(arena.lighting.ambient, 0.5);
  for (const Room& r : arena.rooms) EXPECT_TRUE(r.patches.empty());
}

TEST_F(ArenaCli, DefaultWritesTheEmbeddedFile) {
  const fs::path a = dir_ / "d.yaml";
  ASSERT_EQ(run("arena --default --out '" + a.string() + "'").exit_code, 0);
  EXPECT_EQ(read(a), read(fs::path(ROBOCOP_SOURCE_DIR) / "src" / "sim" / "default_arena.yaml"));
}

TEST_F(ArenaCli, MapWritesAPngOfTheLayoutSize) {
  const fs::path png = dir_ / "m.png";
  const std::string file = (kArenas / "good" / "two_rooms_minimal.yaml").string();
  const CliRun r = run("arena --map '" + file + "' --out '" + png.string() + "' --scale 100");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const cv::Mat img = cv::imread(png.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.size(), map_layout(load_arena_file(file), 100).size);
  const CliRun d = run("arena --map default --out '" + png.string() + "'");
  ASSERT_EQ(d.exit_code, 0) << d.output;
  EXPECT_EQ(cv::imread(png.string()).size(), map_layout(default_arena(), 250).size);
}

TEST_F(ArenaCli, BadUsageAndUnwritableOutputsExitTwo) {
  const std::string good = (kArenas / "good" / "two_rooms_minimal.yaml").string();
  const CliRun missing_dir = run("arena --seed 1 --out '" + (dir_ / "no" / "such" / "a.yaml").string() + "'");
  EXPECT_EQ(missing_dir.exit_code, 2);
  EXPECT_NE(missing_dir.output.find("does not exist"), std::string::npos) << missing_dir.output;
  EXPECT_EQ(run("arena --seed 1 --out '" + dir_.string() + "'").exit_code, 2);  // a folder
  EXPECT_EQ(run("arena --map '" + good + "' --out '" + (dir_ / "m.jpg").string() + "'").exit_code, 2);
  EXPECT_EQ(run("arena --seed 1 --rooms 9 --out '" + (dir_ / "a.yaml").string() + "'").exit_code, 2);
  EXPECT_EQ(run("arena --seed 1 --ambient 2 --out '" + (dir_ / "a.yaml").string() + "'").exit_code, 2);
  // A number beyond a double reads as inf: refused as such (tests/flag_mutation.sh found it).
  const CliRun huge = run("arena --seed 1 --ambient 1e309 --out '" + (dir_ / "a.yaml").string() + "'");
  EXPECT_EQ(huge.exit_code, 2);
  EXPECT_NE(huge.output.find("--ambient: got '1e309', expected a finite number"), std::string::npos) << huge.output;
  EXPECT_EQ(run("arena --seed 1").exit_code, 2);                      // no --out
  EXPECT_EQ(run("arena").exit_code, 2);                               // no mode
  EXPECT_EQ(run("arena --seed 1 --check '" + good + "'").exit_code, 2);  // two modes
  EXPECT_EQ(run("arena --check '" + (dir_ / "nope.yaml").string() + "'").exit_code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "a.yaml"));
}

TEST_F(ArenaCli, HelpExplainsTheModes) {
  const CliRun r = run("arena --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* s : {"--seed", "--out", "--map", "--check", "--default", "--rooms", "--ambient", "--no-distractors"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s;
}

#endif  // ROBOCOP_EXE

}  // namespace
}  // namespace robocop::sim
