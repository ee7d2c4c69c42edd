// Arenas that look like the ones a team meets, not like our renderer's one
// look: the generator's `wide` variety.
//
// Wide draws, from its own generator (so that an arena's layout is the same in
// either variety): the criminals' and hostages' paints from the wide bands
// (paints.h: reds hue -15..15 deg, greens 90..160 deg, saturation 0.5..1,
// value 0.4..1, in sRGB), each cylinder glossy with probability 1/2, a floor
// sheen, and over the robot's camera the sRGB response, MJPEG at quality 60..95, auto exposure
// on in half the arenas, auto white balance in a third, and a shutter time
// up to 1/30 s (motion blur while turning). The classic variety is the
// renderer's old look: one paint, matte, raw frames.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "sim/arena.h"

namespace robocop::sim {

enum class Variety { Classic, Wide };

const char* variety_name(Variety v);
std::optional<Variety> parse_variety(const std::string& name);

// Lays the variety's draws over `arena` (Classic: nothing).
void apply_variety(Arena& arena, Variety variety, std::uint64_t seed);

}  // namespace robocop::sim
