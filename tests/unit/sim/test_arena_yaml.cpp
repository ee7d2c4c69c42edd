// Arena YAML: round trip over generated arenas, strictness of the reader
// (positions in messages, quoted numbers, duplicates, documents), atomic save.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "common/errors.h"
#include "sim/arena_generator.h"
#include "sim/arena_yaml.h"
#include "test_arena_yaml_compare.h"

namespace robocop::sim {
namespace {

using testing::first_difference;

std::string error_of(const std::string& text) {
  try {
    parse_arena_yaml(text, "t.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ArenaYaml, RoundTripOverGeneratedArenas) {
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    GeneratorOptions o;
    o.rooms = 1 + static_cast<int>(seed % 8);
    Arena a = generate_arena(seed, o);
    // Non-default values everywhere else too, so every key is exercised.
    a.name = "round \"trip\" \\ " + std::to_string(seed);
    a.lighting.ambient = 0.1 + 0.001 * static_cast<double>(seed);
    a.lighting.colour_cast = {0.9, 1.0 / 3.0, 1.1};
    a.robot.camera.stereo = seed % 2 == 1;
    a.robot.camera.hfov_deg = 61.7;
    a.robot.shooter.magazine = 7;
    a.rules.hostage_harmed = -333;
    a.rules.time_limit_s = 123.456;
    const std::string text = arena_to_yaml(a);
    const Arena b = parse_arena_yaml(text, "rt.yaml");
    EXPECT_EQ(first_difference(a, b), "") << "seed " << seed;
    EXPECT_EQ(arena_to_yaml(b), text) << "seed " << seed;
  }
}

TEST(ArenaYaml, CompareHelperSeesDifferences) {
  const Arena a = generate_arena(3);
  Arena b = a;
  b.rooms[2].targets[0].position_m.y += 1e-12;
  EXPECT_EQ(first_difference(a, b).rfind("rooms[2].targets[0].at.y", 0), 0u);
  b = a;
  b.robot.shooter.cooldown_s = 0.51;
  EXPECT_EQ(first_difference(a, b).rfind("robot.shooter.cooldown_s", 0), 0u);
  b = a;
  b.lighting.colour_cast[2] = 0.5;
  EXPECT_EQ(first_difference(a, b).rfind("lighting.colour_cast: ", 0), 0u);
}

TEST(ArenaYaml, OmittedOptionalKeysTakeTheirDefaults) {
  // A minimal file: only the required keys; everything else is arena.h's default.
  Arena a = generate_arena(5, {.rooms = 1});
  const Room& r = a.rooms[0];
  std::ostringstream o;
  o << "robocop_arena: 1\nrooms:\n  - origin: [0, 0]\n    size: [2, 1.5]\n"
    << "    entrance: {wall: west, offset_m: " << r.entrance.offset_m << ", width_m: 0.45}\n"
    << "    exit: {wall: east, offset_m: " << r.exit.offset_m << ", width_m: 0.45}\n    line:\n";
  o.precision(17);
  for (const Vec2& p : r.line_m) o << "      - [" << p.x << ", " << p.y << "]\n";
  o << "    targets:\n";
  for (const Target& t : r.targets)
    o << "      - {kind: " << to_string(t.kind) << ", at: [" << t.position_m.x << ", " << t.position_m.y << "]}\n";
  const Arena b = parse_arena_yaml(o.str(), "min.yaml");
  const Arena defaults;
  EXPECT_EQ(b.name, defaults.name);
  EXPECT_EQ(b.lighting.ambient, defaults.lighting.ambient);
  EXPECT_EQ(b.robot.shooter.range_m, defaults.robot.shooter.range_m);
  EXPECT_EQ(b.rules.time_limit_s, defaults.rules.time_limit_s);
  EXPECT_TRUE(b.rooms[0].patches.empty());
  EXPECT_EQ(b.rooms[0].targets.size(), r.targets.size());
}

TEST(ArenaYaml, ErrorsCarryLineColumnAndKeyPath) {
  std::string text = arena_to_yaml(generate_arena(2));
  const auto at = text.find("  ambient: ");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("  ambient: 0.1").size(), "  ambient: \"0.1\"");
  const std::string err = error_of(text);
  // The value sits in line 13 (after the header comment and 11 keys) at column 12.
  int line = 1;
  for (size_t i = 0; i < at; ++i) line += text[i] == '\n';
  EXPECT_EQ(err.rfind("t.yaml:" + std::to_string(line) + ":12: lighting.ambient: expected a number, got the quoted string", 0), 0u)
      << err;
}

TEST(ArenaYaml, SemanticErrorsPointAtTheOffendingValue) {
  Arena a = generate_arena(4);
  a.rooms[1].targets[0].position_m = a.rooms[1].line_m[1];
  const std::string text = arena_to_yaml(a);
  const std::string err = error_of(text);
  EXPECT_NE(err.find("rooms[1].targets[0].at: "), std::string::npos) << err;
  EXPECT_NE(err.find("from the line, expected at least 0.2 m + its radius"), std::string::npos) << err;
  EXPECT_EQ(err.rfind("t.yaml:", 0), 0u);
  // The line:col is that of the "at" value: find the line of the first target of room 1.
  const auto room1 = text.find("# room 1");
  const auto target = text.find("- {kind:", text.find("targets:", room1));
  int line = 1;
  for (size_t i = 0; i < target; ++i) line += text[i] == '\n';
  EXPECT_EQ(err.rfind("t.yaml:" + std::to_string(line) + ":", 0), 0u) << err;
}

TEST(ArenaYaml, RejectsStrangeScalars) {
  // A camera section over the built-in robot's, as an arena may give one.
  std::string base = arena_to_yaml(generate_arena(1));
  base.replace(base.find("rules:\n"), 7, "camera:\n  width_px: 320\n  hfov_deg: 60\n  stereo: false\nrules:\n");
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = base;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    return error_of(t);
  };
  EXPECT_NE(with("  width_px: 320", "  width_px: 320.5").find("camera.width_px: expected an integer"), std::string::npos);
  EXPECT_NE(with("  width_px: 320", "  width_px: +-320").find("camera.width_px: expected an integer"), std::string::npos);
  EXPECT_NE(with("  hfov_deg: 60", "  hfov_deg: .inf").find("camera.hfov_deg: expected a finite number"), std::string::npos);
  EXPECT_NE(with("  hfov_deg: 60", "  hfov_deg: 1e999").find("camera.hfov_deg: expected a finite number"), std::string::npos);
  EXPECT_NE(with("  hfov_deg: 60", "  hfov_deg: !!str 60").find("camera.hfov_deg: expected a number"), std::string::npos);
  EXPECT_NE(with("  hfov_deg: 60", "  hfov_deg: 0x3c").find("camera.hfov_deg: expected a number"), std::string::npos);
  EXPECT_NE(with("  stereo: false", "  stereo: no").find("camera.stereo: expected true or false"), std::string::npos);
  EXPECT_NE(with("seed: 1", "seed: -1").find("seed: expected a non-negative integer"), std::string::npos);
  EXPECT_NE(with("robocop_arena: 1", "robocop_arena: 2").find("robocop_arena: unsupported format version 2"), std::string::npos);
  EXPECT_NE(error_of(base + "---\nrooms: []\n").find("a second YAML document"), std::string::npos);
  EXPECT_NE(error_of(base + "...\nrooms: []\n").find("a second YAML document"), std::string::npos);
  EXPECT_EQ(error_of("---\n" + base + "...\n# trailing comment\n"), "(no error)");
  // yaml-cpp 0.7's LoadAll() never returns on this input (found by fuzzing); the reader must.
  EXPECT_NE(error_of(",rirrooo%ms[0].i,roo%ms[0]size[1}").find("t.yaml"), std::string::npos);
  EXPECT_NE(error_of("").find("the file is empty"), std::string::npos);
  EXPECT_NE(error_of("# only a comment\n").find("the file is empty"), std::string::npos);
  // Positive numbers written with a plus sign are fine.
  EXPECT_EQ(with("  hfov_deg: 60", "  hfov_deg: +60"), "(no error)");
}

TEST(ArenaYaml, LimitsAndMessagesForHostileButPlausibleFiles) {
  std::string base = arena_to_yaml(generate_arena(1));
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = base;
    t.replace(t.find(from), from.size(), to);
    return error_of(t);
  };
  // Integers beyond int are named with their range, not "expected an integer".
  EXPECT_NE(with("  criminal_down: 100", "  criminal_down: 2147483648")
                .find("rules.criminal_down: got 2147483648, expected an integer in [-100000, 100000] [points]"),
            std::string::npos);
  EXPECT_NE(with("  per_second_left: 1", "  per_second_left: -2147483648").find("rules.per_second_left: got -2147483648"),
            std::string::npos);
  // Work a valid file can ask for is bounded.
  EXPECT_NE(with("  time_limit_s: 300", "  time_limit_s: 86400").find("rules.time_limit_s: got 86400, expected a positive number up to 1200"),
            std::string::npos);
  base.replace(base.find("rules:\n"), 7, "camera:\n  width_px: 320\nrobot:\n  max_wheel_speed_radps: 12\nrules:\n");
  EXPECT_NE(with("  width_px: 320", "  width_px: 4096").find("camera.width_px: got 4096, expected an integer in [1, 1920]"),
            std::string::npos);
  EXPECT_NE(with("  max_wheel_speed_radps: 12", "  max_wheel_speed_radps: 1e-9").find("robot.max_wheel_speed_radps: got 1e-09"),
            std::string::npos);
  // The YAML core schema's number tags are numbers; other tags are named.
  EXPECT_EQ(with("  ambient: 0.1", "  ambient: !!float 0.1"), "(no error)");
  EXPECT_EQ(with("  criminal_down: 100", "  criminal_down: !!int 100"), "(no error)");
  EXPECT_NE(with("  ambient: 0.1", "  ambient: !!str 0.1").find("lighting.ambient: expected a number, got '0.1' tagged !!str"),
            std::string::npos);
  // A lone CR is a line break (old Mac line ends), not one long comment line.
  std::string cr = base;
  for (char& ch : cr)
    if (ch == '\n') ch = '\r';
  EXPECT_EQ(error_of(cr), "(no error)");
}

TEST(ArenaYaml, FoldersAndHugeFilesAreRefusedUnread) {
  const auto dir = std::filesystem::temp_directory_path() / ("robocop_yaml_big_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  try {
    load_arena_file(dir.string());
    ADD_FAILURE() << "a folder was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder, expected the arena file itself"), std::string::npos) << e.what();
  }
  const auto big = dir / "big.yaml";
  std::filesystem::resize_file((std::ofstream(big) << "robocop_arena: 1\n", big), 64 * 1024 * 1024);  // sparse
  try {
    load_arena_file(big.string());
    ADD_FAILURE() << "a 64 MB file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("big.yaml: the arena file is 67108864 bytes, expected at most 1048576"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(ArenaYaml, SaveIsAtomicAndLoadReadsItBack) {
  const auto dir = std::filesystem::temp_directory_path() / ("robocop_yaml_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "a.yaml").string();
  const Arena a = generate_arena(9);
  save_arena_file(a, path);
  EXPECT_EQ(first_difference(load_arena_file(path), a), "");
  save_arena_file(generate_arena(10), path);  // replaces
  EXPECT_EQ(load_arena_file(path).seed, 10u);
  size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u) << "no temporary left behind";
  EXPECT_THROW(save_arena_file(a, (dir / "missing" / "a.yaml").string()), std::runtime_error);
  EXPECT_THROW(load_arena_file((dir / "nope.yaml").string()), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace robocop::sim
