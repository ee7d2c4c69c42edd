// generate_arena() against the validation rules: every seed gives a valid
// arena, for every room count, and the same seed gives the same arena.
#include <gtest/gtest.h>

#include "sim/arena_generator.h"
#include "sim/arena_validate.h"
#include "sim/arena_yaml.h"

namespace robocop::sim {
namespace {

TEST(Generator, SeedsZeroTo199AreValid) {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const Arena a = generate_arena(seed);
    const auto issue = find_arena_issue(a);
    EXPECT_FALSE(issue.has_value()) << "seed " << seed << ": " << issue->path << ": " << issue->message;
    EXPECT_EQ(a.rooms.size(), 4u);
  }
}

TEST(Generator, EveryRoomCountIsValid) {
  for (int rooms = 1; rooms <= 8; ++rooms) {
    for (std::uint64_t seed = 0; seed < 25; ++seed) {
      GeneratorOptions o;
      o.rooms = rooms;
      const Arena a = generate_arena(seed, o);
      ASSERT_EQ(a.rooms.size(), static_cast<size_t>(rooms));
      const auto issue = find_arena_issue(a);
      EXPECT_FALSE(issue.has_value())
          << "rooms " << rooms << " seed " << seed << ": " << issue->path << ": " << issue->message;
    }
  }
}

TEST(Generator, OptionsAreValidToo) {
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    GeneratorOptions o;
    o.ambient = 0.6;
    o.distractors = false;
    o.allow_turns = seed % 2 == 0;
    const Arena a = generate_arena(seed, o);
    EXPECT_FALSE(find_arena_issue(a).has_value()) << "seed " << seed;
    EXPECT_EQ(a.lighting.ambient, 0.6);
    for (const Room& r : a.rooms) EXPECT_TRUE(r.patches.empty());
  }
}

TEST(Generator, SameSeedSameArenaDifferentSeedDifferentArena) {
  EXPECT_EQ(arena_to_yaml(generate_arena(17)), arena_to_yaml(generate_arena(17)));
  EXPECT_NE(arena_to_yaml(generate_arena(17)), arena_to_yaml(generate_arena(18)));
}

TEST(Generator, RejectsRoomCountOutsideOneToEight) {
  GeneratorOptions o;
  o.rooms = 0;
  EXPECT_THROW(generate_arena(1, o), std::invalid_argument);
  o.rooms = 9;
  EXPECT_THROW(generate_arena(1, o), std::invalid_argument);
}

}  // namespace
}  // namespace robocop::sim
