#include "apps/sim_report.h"

#include <algorithm>
#include <cstdio>

#include "sim/run_json.h"

namespace robocop::cli {

void print_sim_text(const sim::Arena& arena, const sim::RunResult& result, const std::string& arena_desc,
                    const std::string& controller, const std::string& motors, const std::vector<std::string>& written) {
  const auto& o = result.outcome;
  const auto& s = result.score;
  std::printf("arena: %s (%d rooms, ambient %.2f), controller: %s, motors: %s\n", arena_desc.c_str(),
              result.rooms_total, arena.lighting.ambient, controller.c_str(), motors.c_str());
  std::printf("result: %s after %.1f s simulated (%.2f s wall, %.0fx real time)\n", result.end_reason.c_str(),
              o.sim_time_s, result.wall_time_s, o.sim_time_s / std::max(result.wall_time_s, 1e-9));
  std::printf("score: %d\n", s.total());
  std::printf("  criminals neutralised %d/%d  %+d\n", o.criminals_down, o.criminals_total, s.criminals);
  std::printf("  hostages safe %d/%d         %+d\n", o.hostages_total - o.hostages_harmed, o.hostages_total,
              s.hostages_safe);
  std::printf("  hostages harmed %d          %+d\n", o.hostages_harmed, s.hostages_harmed);
  std::printf("  wall collisions %d          %+d\n", o.collisions, s.collisions);
  std::printf("  time bonus                 %+d\n", s.time_bonus);
  std::printf("  rooms %d/%d, shots fired %d\n", result.rooms_completed, result.rooms_total, result.shots_fired);
  if (written.empty()) return;
  std::printf("wrote:\n");
  for (const auto& w : written) std::printf("  %s\n", w.c_str());
}

nlohmann::json sim_result_json(const sim::Simulation& simulation, const sim::RunResult& result,
                               const std::string& arena_desc, const std::string& controller, const std::string& motors) {
  auto j = sim::result_to_json(result);
  j["targets"] = sim::targets_to_json(simulation.world().arena(), result.record);
  j["arena"] = arena_desc;
  j["controller"] = controller;
  j["actuation"] = motors;
  return j;
}

}  // namespace robocop::cli
