// The built-in default arena's file text, as embedded from
// src/sim/default_arena.yaml (default_arena.cmake). default_arena() in
// arena_generator.h returns it parsed; this gives the exact bytes, comments
// included, for `robocop arena --default --out FILE`.
#pragma once

#include <string_view>

namespace robocop::sim {

std::string_view default_arena_yaml_text();

}  // namespace robocop::sim
