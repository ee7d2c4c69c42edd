// default_arena(): the arena file src/sim/default_arena.yaml, embedded at build
// time (default_arena.cmake) and parsed, strictly, on first use.
#include "sim/default_arena.h"

#include <string>

#include "sim/arena_generator.h"
#include "sim/arena_yaml.h"
#include "sim/default_arena_yaml.h"

namespace robocop::sim {

std::string_view default_arena_yaml_text() { return embedded::kDefaultArenaYaml; }

Arena default_arena() {
  static const Arena parsed = parse_arena_yaml(embedded::kDefaultArenaYaml, "<embedded default arena>");
  return parsed;
}

}  // namespace robocop::sim
