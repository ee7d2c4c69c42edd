// Sweep identity: what run i is depends on (seed, i) only; flag parsers.
#include <gtest/gtest.h>

#include <set>

#include "common/errors.h"
#include "common/rng.h"
#include "eval/sweep.h"

namespace robocop::eval {
namespace {

TEST(Sweep, RunSpecFollowsTheDocumentedDerivation) {
  SweepSpec s;
  s.arenas = 10;
  s.seed = 42;
  s.darkness_lo = 0.25;
  s.darkness_hi = 0.75;
  for (int i = 0; i < 10; ++i) {
    // key(S, i) = S XOR ((i + 1) * 0x9E3779B97F4A7C15), first draw = arena seed, next uniform -> darkness.
    Rng rng(42ull ^ ((static_cast<std::uint64_t>(i) + 1) * 0x9E3779B97F4A7C15ull));
    const std::uint64_t arena_seed = rng.next_u64();
    const double d = 0.25 + 0.5 * rng.uniform();
    const RunSpec r = run_spec(s, i);
    EXPECT_EQ(r.index, i);
    EXPECT_EQ(r.arena_seed, arena_seed);
    EXPECT_EQ(r.noise_seed, arena_seed + 1);  // as `robocop sim --seed`
    EXPECT_EQ(r.darkness, d);
    EXPECT_EQ(r.ambient, 1.0 - d);
    EXPECT_GE(r.darkness, 0.25);
    EXPECT_LE(r.darkness, 0.75);
  }
}

TEST(Sweep, RunDoesNotDependOnSweepSizeOrShard) {
  SweepSpec small, big;
  small.arenas = 3;
  big.arenas = 1000;
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(run_spec(small, i).arena_seed, run_spec(big, i).arena_seed);
    EXPECT_EQ(run_spec(small, i).darkness, run_spec(big, i).darkness);
  }
}

TEST(Sweep, DistinctSeedsAcrossRunsAndSweeps) {
  std::set<std::uint64_t> seen;
  for (std::uint64_t S : {1ull, 2ull, 3ull}) {
    SweepSpec s;
    s.seed = S;
    for (int i = 0; i < 200; ++i) seen.insert(run_spec(s, i).arena_seed);
  }
  EXPECT_EQ(seen.size(), 600u);
}

TEST(Sweep, FixedDarknessWhenLoEqualsHi) {
  SweepSpec s;
  s.darkness_lo = s.darkness_hi = 1.0;
  for (int i = 0; i < 5; ++i) EXPECT_EQ(run_spec(s, i).darkness, 1.0);
}

TEST(Sweep, ShardIndicesPartitionTheSweep) {
  EXPECT_EQ(shard_indices(7, {0, 3}), (std::vector<int>{0, 3, 6}));
  EXPECT_EQ(shard_indices(7, {1, 3}), (std::vector<int>{1, 4}));
  EXPECT_EQ(shard_indices(7, {2, 3}), (std::vector<int>{2, 5}));
  EXPECT_EQ(shard_indices(2, {4, 5}), (std::vector<int>{}));
  EXPECT_EQ(shard_indices(3, {0, 1}), (std::vector<int>{0, 1, 2}));
}

TEST(Sweep, ParseDarkness) {
  double lo = -1, hi = -1;
  parse_darkness("0.2:0.8", lo, hi);
  EXPECT_EQ(lo, 0.2);
  EXPECT_EQ(hi, 0.8);
  parse_darkness("1:1", lo, hi);
  EXPECT_EQ(lo, 1.0);
  EXPECT_EQ(hi, 1.0);
  for (const char* bad : {"0.8:0.2", "2:3", "-0.1:0.5", "0.5", "a:b", "0.1:0.2x", ":1", "0:", "nan:1", ""}) {
    try {
      parse_darkness(bad, lo, hi);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--darkness"), std::string::npos) << e.what();
    }
  }
}

TEST(Sweep, ParseShard) {
  EXPECT_EQ(parse_shard("0/2"), (Shard{0, 2}));
  EXPECT_EQ(parse_shard("3/4"), (Shard{3, 4}));
  for (const char* bad : {"3/2", "2/2", "0/0", "-1/2", "1", "a/b", "1/2/3", "1/ 2", ""}) {
    try {
      parse_shard(bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--shard"), std::string::npos) << e.what();
    }
  }
}

TEST(Sweep, ValidateRejectsBadSpecs) {
  SweepSpec s;
  EXPECT_NO_THROW(validate(s));
  s.arenas = 0;
  EXPECT_THROW(validate(s), InputError);
  s = {};
  s.rooms = 9;
  EXPECT_THROW(validate(s), InputError);
  s = {};
  s.darkness_lo = 0.9;
  s.darkness_hi = 0.1;
  EXPECT_THROW(validate(s), InputError);
}

}  // namespace
}  // namespace robocop::eval
