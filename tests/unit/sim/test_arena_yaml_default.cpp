// The embedded default arena: it is the file src/sim/default_arena.yaml, it is
// valid, and it has the shape the README promises (4 rooms, dark, distractors).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/arena_generator.h"
#include "sim/arena_validate.h"
#include "sim/arena_yaml.h"
#include "sim/default_arena.h"
#include "test_arena_yaml_compare.h"

namespace robocop::sim {
namespace {

TEST(DefaultArena, EqualsTheSourceFileAndValidates) {
  const auto path = std::filesystem::path(ROBOCOP_SOURCE_DIR) / "src" / "sim" / "default_arena.yaml";
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  ASSERT_FALSE(text.str().empty()) << path;
  EXPECT_EQ(std::string(default_arena_yaml_text()), text.str());
  const Arena a = default_arena();
  EXPECT_EQ(testing::first_difference(a, load_arena_file(path.string())), "");
  EXPECT_FALSE(find_arena_issue(a).has_value());
}

TEST(DefaultArena, FourDarkRoomsWithDistractors) {
  const Arena a = default_arena();
  EXPECT_EQ(a.name, "default");
  EXPECT_EQ(a.rooms.size(), 4u);
  EXPECT_LE(a.lighting.ambient, 0.15);
  size_t patches = 0, lights = 0;
  for (const Room& r : a.rooms)
    for (const WallPatch& p : r.patches) {
      ++patches;
      lights += p.kind == PatchKind::RedLight;
    }
  EXPECT_GE(patches, 2u);
  EXPECT_EQ(lights, 1u);
}

}  // namespace
}  // namespace robocop::sim
