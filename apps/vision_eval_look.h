// How `robocop vision-eval`'s frames look beyond the classic renderer: the
// paints (classic: the one built-in red and green; wide: each arena's drawn
// from the wide bands, sim/paints.h), the camera's response and automatic
// modes, glossy cylinders, MJPEG compression and motion blur. Flags are
// added to the command by add_look_options(); apply_look() lays them over a
// generated arena (its paints, its targets' finish and its robot's camera).
#pragma once

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "sim/arena.h"

namespace robocop::cli {

struct FrameLook {
  std::string paints = "classic";  // classic | wide
  std::string camera = "linear";   // srgb | linear | auto-exposure (linear: the classic frames)
  double specular = 0.0;           // fraction of cylinders that are glossy [0, 1]
  int jpeg = 0;                    // MJPEG quality 1..100; 0: raw frames
  bool blur = false;               // turning at up to kBlurYawRate during a 1/30 s shutter
  double yaw_rate_radps() const;   // the sampler's largest yaw rate (0 without blur)
};

void add_look_options(CLI::App& cmd, FrameLook& look);
// Lays the look over `arena`; `seed` draws the paints and which cylinders are glossy.
void apply_look(const FrameLook& look, sim::Arena& arena, std::uint64_t seed);

}  // namespace robocop::cli
