// Arena files: YAML text <-> Arena (docs/arena.md is the format reference).
//
// The reader is strict: it rejects unknown keys, duplicate keys, missing
// required keys, wrong types (a string or a 3-element list where a number or a
// point is expected), quoted or tagged numbers, non-finite numbers and a second
// YAML document, and then applies the validate_arena() rules, reporting a
// broken rule at the position of the value concerned (or of its closest
// enclosing key). Every error is a robocop::InputError whose message reads
//   "<source>:<line>:<column>: <key path>: <what was wrong>, expected <what>"
// (line/column 1-based; omitted when no position is known, e.g. for a rule
// about a value that took its default).
//
// The robot: an arena runs the built-in robot, or the robot file it names
// (`robot_file`, relative to the arena file's folder; config/robot_file.h),
// with the arena's `robot` and `camera` sections laid over it key by key. A
// robot given by the caller (`robocop sim --robot FILE`) replaces all of that.
// The keys of every section are the tables of arena_schema.h and
// config/robot_schema.h.
//
// The writer emits every world key (defaults included), and of the robot only
// what differs from the robot the arena is based on; doubles in their shortest
// round-trip form, so parse_arena_yaml(arena_to_yaml(a)) == a field for field.
// save_arena_file() writes a temporary file in the target's folder and renames
// it over the target: a reader never sees a half-written file.
#pragma once

#include <cstdint>
#include <string>

#include "sim/arena.h"

namespace robocop::sim {

inline constexpr int kArenaFormatVersion = 1;
// A generated 8-room arena is about 12 KB; a larger file is refused unread
// (8 rooms of 64 line points and 16 patches each fit in a tenth of this).
inline constexpr std::uintmax_t kMaxArenaFileBytes = 1024 * 1024;

struct ArenaReadOptions {
  const robot::RobotDescription* robot_override = nullptr;  // run this robot instead of the arena's
  std::string base_dir;                                     // where `robot_file` is looked for
};

// Parses and validates; `source_name` (usually the file path) prefixes every error.
Arena parse_arena_yaml(const std::string& text, const std::string& source_name, const ArenaReadOptions& options = {});
// Reads `path` and parses it; a missing or unreadable file is an InputError.
Arena load_arena_file(const std::string& path, const robot::RobotDescription* robot_override = nullptr);

std::string arena_to_yaml(const Arena& arena);
// Atomic write (temp file + rename). Throws std::runtime_error on I/O failure.
void save_arena_file(const Arena& arena, const std::string& path);

}  // namespace robocop::sim
