// A run's results and ticks as JSON (the `robocop sim --json` object and the
// lines of the tick log). Doubles are written with 17 significant digits, so a
// log is an exact, bit-for-bit record of the run: two runs of the same arena,
// seed and controller give byte-identical logs.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "sim/simulation.h"

namespace robocop::sim {

// score, criminals_total, criminals_neutralised, hostages_total,
// hostages_harmed, shots_fired, collisions, rooms_completed, rooms_total,
// finished, sim_time_s, wall_time_s, end_reason, score_breakdown, ...
nlohmann::json result_to_json(const RunResult& result);

// Each target's outcome, in flat order (run_record.h): [{room, kind
// ("criminal"|"hostage"), x, y, state ("standing"|"shot"|"tackled"),
// nearest_hostage_m (centre distance to the nearest other hostage of its
// room; absent when there is none)}].
nlohmann::json targets_to_json(const Arena& arena, const RunRecord& record);

// One line (no trailing newline) describing a tick.
std::string tick_to_json_line(const TickInfo& tick);

}  // namespace robocop::sim
