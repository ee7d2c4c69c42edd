// What a sweep is, and what run i of a sweep is — independent of how it is run.
//
// A sweep is N generated arenas from one seed S: run i (0 <= i < N) uses an
// Rng seeded with key(S, i) = S XOR ((i + 1) * 0x9E3779B97F4A7C15 mod 2^64);
// its first 64-bit draw is the arena seed, its next uniform draw u gives the
// darkness d = LO + (HI - LO) * u (d = 1 - ambient light, 1 is pitch dark).
// The sensor/camera noise seed is arena seed + 1, as in `robocop sim --seed`,
// so run i is reproduced alone by
//   robocop sim --seed <arena_seed> --ambient <1 - d> --controller <name>
// (with the default 4 rooms). Nothing here depends on the job count or the
// shard: the same (S, i) always gives the same run.
//
// The parsers below turn flag text into values and throw robocop::InputError
// naming the flag, the value and what was expected.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "control/mission_factory.h"
#include "sim/arena_variety.h"

namespace robocop::eval {

// Which brain drives every run, and its settings (passed through to the
// controller factory; the oracle ignores the settings).
struct ControllerChoice {
  std::string name = "mission";
  control::MissionSettings mission;  // the mission's settings (trace is never on in a sweep)
  bool operator==(const ControllerChoice&) const = default;
};

// The most arenas one sweep may have: about 14 hours on 2 cores at the
// mission's ~1 s of CPU an arena; larger studies are several sweeps.
inline constexpr int kMaxArenas = 100000;

struct SweepSpec {
  int arenas = 1;              // N, >= 1
  std::uint64_t seed = 1;      // S
  double darkness_lo = 0.0;    // 0 <= LO <= HI <= 1
  double darkness_hi = 1.0;
  int rooms = 4;               // rooms per generated arena, 1..8
  bool distractors = true;     // wall patches and a red light in every arena
  sim::Variety variety = sim::Variety::Classic;  // paints, finishes, camera (sim/arena_variety.h)
  ControllerChoice controller;
  bool operator==(const SweepSpec&) const = default;
};

// Everything one run needs.
struct RunSpec {
  int index = 0;
  std::uint64_t arena_seed = 0;
  std::uint64_t noise_seed = 0;
  double darkness = 0.0;       // [0, 1]
  double ambient = 1.0;        // 1 - darkness, the arena's lighting.ambient
  int rooms = 4;
  bool distractors = true;
  sim::Variety variety = sim::Variety::Classic;
  ControllerChoice controller;
};

// Runs i with i % count == index.
struct Shard {
  int index = 0;
  int count = 1;
  bool operator==(const Shard&) const = default;
};

std::uint64_t run_key(std::uint64_t sweep_seed, int index);
RunSpec run_spec(const SweepSpec& sweep, int index);

// Indices of the sweep's runs that belong to the shard, ascending.
std::vector<int> shard_indices(int arenas, const Shard& shard);

// Throws InputError unless the spec is usable (N >= 1, 0 <= LO <= HI <= 1,
// rooms 1..8, non-empty controller name).
void validate(const SweepSpec& sweep);

// "LO:HI" with 0 <= LO <= HI <= 1, e.g. "0.2:0.8" or "1:1".
void parse_darkness(const std::string& text, double& lo, double& hi);
// "I/K" with K >= 1 and 0 <= I < K, e.g. "0/4".
Shard parse_shard(const std::string& text);

}  // namespace robocop::eval
