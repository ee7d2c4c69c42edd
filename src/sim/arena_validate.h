// Semantic checks on an Arena: the rules every arena file and every generated
// arena must satisfy (listed in docs/arena.md, "Validation rules"; the
// generator is written against exactly these rules).
//
// find_arena_issue() returns the first broken rule as a key path in the file's
// terms (e.g. "rooms[2].targets[1].at") and a message that says what was found
// and what was expected; validate_arena() throws it as a robocop::InputError
// "<source>: <path>: <message>". Checks run in a fixed order (geometry,
// lighting, camera, robot, rules, then room by room), so the same arena always
// reports the same first issue.
#pragma once

#include <optional>
#include <string>

#include "config/schema.h"
#include "sim/arena.h"

namespace robocop::sim {

// A key path (e.g. "rooms[0].line[0]") and what was wrong, expected what.
using ArenaIssue = config::Issue;

std::optional<ArenaIssue> find_arena_issue(const Arena& arena);

void validate_arena(const Arena& arena, const std::string& source_name);

// Tolerances of the rules (documented in docs/arena.md).
inline constexpr double kWallMatchTol_m = 0.001;   // joined doors: same wall line, equal widths
inline constexpr double kDoorCentreTol_m = 0.01;   // joined door centres; line ends at door centres
inline constexpr double kTargetWallClearance_m = 0.02;
inline constexpr double kTargetLineClearance_m = 0.20;  // plus the target's radius
inline constexpr double kDoorExtraWidth_m = 0.10;  // door width >= robot width + this
inline constexpr double kMinCornerTurn_deg = 60.0;

}  // namespace robocop::sim
