#include "sim/run_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace robocop::sim {

nlohmann::json result_to_json(const RunResult& r) {
  nlohmann::json j;
  j["score"] = r.score.total();
  j["criminals_total"] = r.outcome.criminals_total;
  j["criminals_neutralised"] = r.outcome.criminals_down;
  j["hostages_total"] = r.outcome.hostages_total;
  j["hostages_harmed"] = r.outcome.hostages_harmed;
  j["shots_fired"] = r.shots_fired;
  j["collisions"] = r.outcome.collisions;
  j["rooms_completed"] = r.rooms_completed;
  j["rooms_total"] = r.rooms_total;
  j["finished"] = r.outcome.finished;
  j["sim_time_s"] = r.outcome.sim_time_s;
  j["wall_time_s"] = r.wall_time_s;
  j["end_reason"] = r.end_reason;
  j["ticks"] = r.ticks;
  j["frames"] = r.frames;
  j["score_breakdown"] = {{"criminals", r.score.criminals},
                          {"hostages_safe", r.score.hostages_safe},
                          {"hostages_harmed", r.score.hostages_harmed},
                          {"collisions", r.score.collisions},
                          {"time_bonus", r.score.time_bonus}};
  return j;
}

nlohmann::json targets_to_json(const Arena& arena, const RunRecord& record) {
  const std::vector<FlatTarget> targets = flat_targets(arena);
  nlohmann::json out = nlohmann::json::array();
  for (size_t i = 0; i < targets.size(); ++i) {
    const FlatTarget& t = targets[i];
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < targets.size(); ++k)
      if (k != i && targets[k].room == t.room && targets[k].target.kind == TargetKind::Hostage)
        nearest = std::min(nearest, std::hypot(targets[k].target.position_m.x - t.target.position_m.x,
                                               targets[k].target.position_m.y - t.target.position_m.y));
    const TargetState state = i < record.target_states.size() ? record.target_states[i] : TargetState::Standing;
    nlohmann::json j;
    j["room"] = t.room;
    j["kind"] = t.target.kind == TargetKind::Criminal ? "criminal" : "hostage";
    j["x"] = t.target.position_m.x;
    j["y"] = t.target.position_m.y;
    j["state"] = state == TargetState::Standing ? "standing" : state == TargetState::Shot ? "shot" : "tackled";
    if (std::isfinite(nearest)) j["nearest_hostage_m"] = nearest;
    out.push_back(std::move(j));
  }
  return out;
}

std::string tick_to_json_line(const TickInfo& t) {
  char buf[768];
  const auto& s = t.line_sensors;
  int n = std::snprintf(
      buf, sizeof buf,
      "{\"tick\":%lld,\"t\":%.17g,\"x\":%.17g,\"y\":%.17g,\"theta\":%.17g,\"wheel_l\":%.17g,"
      "\"wheel_r\":%.17g,\"cmd_l\":%.17g,\"cmd_r\":%.17g,\"fire\":%s,\"duty_l\":%.17g,\"duty_r\":%.17g,"
      "\"sensors\":[%u,%u,%u,%u,%u],\"frame\":%s",
      static_cast<long long>(t.tick), t.time_s, t.pose.x_m, t.pose.y_m, t.pose.theta_rad,
      t.wheels.left_radps, t.wheels.right_radps, t.command.left, t.command.right,
      t.command.fire ? "true" : "false", t.actuators.left, t.actuators.right, s[0], s[1], s[2], s[3], s[4],
      t.new_frame ? "true" : "false");
  std::string line(buf, static_cast<size_t>(n));
  if (t.shot >= 0) line += ",\"shot\":" + std::to_string(t.shot);
  if (t.collision) line += ",\"collision\":true";
  if (t.tackled >= 0) line += ",\"tackled\":" + std::to_string(t.tackled);
  if (t.room_completed >= 0) line += ",\"room_completed\":" + std::to_string(t.room_completed);
  if (t.command.halt) line += ",\"halt\":" + nlohmann::json(t.command.halt_reason).dump();
  line += "}";
  return line;
}

}  // namespace robocop::sim
