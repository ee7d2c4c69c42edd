// Observables of an arena (and the robot in it) and of a colour set, each
// folded into a 64-bit digest: two inputs that give the same digest behave
// the same as far as that probe can see. tests/integration/test_every_key.cpp
// perturbs every key of the arena, robot and colours files and asks that some
// probe's digest changes.
//
// Arena probes, cheapest first (render off unless the probe is about frames):
//   score       the rules' score of a fixed outcome (every term non-zero, finished);
//   shoot_spin  the robot spins slowly in room 0 pulling the trigger every other
//               tick for 12 s: shots (times, muzzle, end points, hits), fallen
//               targets, rounds left, trajectory;
//   ram         drives at 30 % duty into a criminal for 4 s: contact, tackle or block;
//   scrape      spins in place 13 cm from a wall for 2 s: corner collisions;
//   tour        frames rendered from each room's centre in 8 headings;
//   mission     the mission (sensors follower) for 4 s with the camera on: every
//               frame the brain sees (both eyes), its commands, the line
//               sensors, the trajectory;
//   as_given    the brain built from the robot as described (not as the
//               simulator tells it the course, sim::robot_as_run), as on a real
//               robot: perception's targets on the tour frames, and the door
//               follower's steering on an approach to room 0's exit door.
// Colour probe: perception with the set on the default arena's tour frames
// (per-pixel classes, blobs, targets).
#pragma once

#include <cstdint>
#include <span>

#include "sim/arena.h"
#include "vision/colour_model.h"

namespace robocop::testing {

struct ArenaProbe {
  const char* name;
  std::uint64_t (*run)(const sim::Arena& arena);
};

std::span<const ArenaProbe> arena_probes();

std::uint64_t colour_probe(const vision::ColourSet& colours);

}  // namespace robocop::testing
