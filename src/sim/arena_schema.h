// The arena file's schema, written once: the field tables of its sections
// (geometry, lighting, paints, rules, doors, wall patches) with their ranges, units
// and meanings. The reader and writer (arena_yaml.h), the validator
// (arena_validate.h), the round-trip tests and docs/arena.md's key tables
// all come from these tables; the robot's sections (`camera`, `robot`) are
// config/robot_schema.h's.
#pragma once

#include <span>
#include <string>

#include "config/schema.h"
#include "sim/arena.h"

namespace robocop::sim {

std::span<const config::Field<Arena>> geometry_fields();
std::span<const config::Field<Lighting>> lighting_fields();
std::span<const config::Field<Paints>> paints_fields();
std::span<const config::Field<Rules>> rules_fields();
std::span<const config::Field<Door>> door_fields();          // offset_m is required
std::span<const config::Field<WallPatch>> patch_fields();    // offset_m is required

// The key tables of every section, in Markdown (docs/arena.md holds them
// between `<!-- keys:NAME -->` markers; a test compares).
std::string arena_keys_markdown();

}  // namespace robocop::sim
