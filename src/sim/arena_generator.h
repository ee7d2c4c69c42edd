// Random valid arenas from a seed.
//
// generate_arena(seed) always returns the same arena for the same seed and
// options (all randomness comes from robocop::Rng). Every arena it returns
// passes validate_arena() and is solvable: each criminal can be shot from some
// point of the line with no hostage, wall or other target in the cone of the
// shooter's dispersion (see docs/arena.md for the rules it follows).
#pragma once

#include <cstdint>

#include "sim/arena.h"
#include "sim/arena_variety.h"

namespace robocop::sim {

struct GeneratorOptions {
  int rooms = 4;                 // 1..8
  double room_width_m = 2.0;     // extent along the direction of travel
  double room_depth_m = 1.5;
  double ambient = 0.10;         // lighting.ambient of the result
  bool distractors = true;       // wall patches and a red light
  bool allow_turns = true;       // the chain of rooms may turn north
  Variety variety = Variety::Classic;  // paints, finishes and camera (arena_variety.h)
};

Arena generate_arena(std::uint64_t seed, const GeneratorOptions& options = {});

// The built-in default arena (dark, distractors on), embedded in the binary.
Arena default_arena();

}  // namespace robocop::sim
