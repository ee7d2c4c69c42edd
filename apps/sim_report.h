// A simulated run's score as `robocop sim` prints it (text or JSON), shared by
// `sim` and `fw-sim --world` so both report a run the same way.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/simulation.h"

namespace robocop::cli {

// The score, criminals, hostages, collisions, time bonus, rooms and shots,
// then the files written (if any).
void print_sim_text(const sim::Arena& arena, const sim::RunResult& result, const std::string& arena_desc,
                    const std::string& controller, const std::string& motors, const std::vector<std::string>& written);
// sim::result_to_json plus each target's outcome, the arena, controller and motors.
nlohmann::json sim_result_json(const sim::Simulation& simulation, const sim::RunResult& result,
                               const std::string& arena_desc, const std::string& controller, const std::string& motors);

}  // namespace robocop::cli
