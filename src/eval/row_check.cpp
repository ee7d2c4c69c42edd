#include "eval/row_check.h"

#include <cmath>

#include "sim/scoring.h"

namespace robocop::eval {

namespace {

// Targets of each kind per room in a generated arena (sim/arena_generator.h).
constexpr int kMaxTargetsPerRoom = 4;
// The last physics tick may end a hair past the time limit [s].
constexpr double kTimeSlack_s = 0.1;

std::string more_than(const char* a, int va, const char* b, int vb) {
  return std::string(a) + ": " + std::to_string(va) + " is more than " + b + " " + std::to_string(vb);
}

std::string check_counts(const RunRow& r, const SweepSpec& sweep) {
  const struct { const char* name; int value; } counts[] = {
      {"criminals_total", r.criminals_total}, {"criminals_neutralised", r.criminals_neutralised},
      {"hostages_total", r.hostages_total},   {"hostages_harmed", r.hostages_harmed},
      {"shots_fired", r.shots_fired},         {"collisions", r.collisions},
      {"rooms_completed", r.rooms_completed}, {"rooms_total", r.rooms_total}};
  for (const auto& c : counts)
    if (c.value < 0) return std::string(c.name) + ": " + std::to_string(c.value) + " is negative";
  if (r.rooms_total != sweep.rooms)
    return "rooms_total: " + std::to_string(r.rooms_total) + ", expected the sweep's " + std::to_string(sweep.rooms);
  const int most = kMaxTargetsPerRoom * sweep.rooms;
  for (const auto& [name, total] : {std::pair{"criminals_total", r.criminals_total}, {"hostages_total", r.hostages_total}})
    if (total < sweep.rooms || total > most)
      return std::string(name) + ": " + std::to_string(total) + ", expected " + std::to_string(sweep.rooms) + " to " +
             std::to_string(most) + " in " + std::to_string(sweep.rooms) + " rooms";
  if (r.criminals_neutralised > r.criminals_total)
    return more_than("criminals_neutralised", r.criminals_neutralised, "criminals_total", r.criminals_total);
  if (r.hostages_harmed > r.hostages_total)
    return more_than("hostages_harmed", r.hostages_harmed, "hostages_total", r.hostages_total);
  if (r.rooms_completed > r.rooms_total)
    return more_than("rooms_completed", r.rooms_completed, "rooms_total", r.rooms_total);
  return "";
}

std::string check_end(const RunRow& r) {
  const bool known = r.end_reason == "finished" || r.end_reason == "time limit" ||
                     r.end_reason.rfind("controller halted: ", 0) == 0;
  if (!known)
    return "end_reason: '" + r.end_reason + "', expected finished, time limit or controller halted: <reason>";
  if (r.finished != (r.end_reason == "finished"))
    return std::string("finished: ") + (r.finished ? "true" : "false") + " disagrees with end_reason '" +
           r.end_reason + "'";
  const double limit = sim::Rules{}.time_limit_s;
  if (!std::isfinite(r.sim_time_s) || r.sim_time_s < 0.0 || r.sim_time_s > limit + kTimeSlack_s)
    return "sim_time_s: " + std::to_string(r.sim_time_s) + ", expected 0 to the time limit " + std::to_string(limit);
  return "";
}

}  // namespace

std::string row_problem(const RunRow& r, const SweepSpec& sweep) {
  if (std::string p = check_counts(r, sweep); !p.empty()) return p;
  if (std::string p = check_end(r); !p.empty()) return p;
  sim::Outcome o;
  o.criminals_total = r.criminals_total;
  o.criminals_down = r.criminals_neutralised;
  o.hostages_total = r.hostages_total;
  o.hostages_harmed = r.hostages_harmed;
  o.collisions = r.collisions;
  o.finished = r.finished;
  o.sim_time_s = r.sim_time_s;
  const int expected = sim::score_run(sim::Rules{}, o).total();
  if (r.score != expected)
    return "score: " + std::to_string(r.score) + ", expected " + std::to_string(expected) +
           " (the rules' points for the row's counts and time)";
  return "";
}

}  // namespace robocop::eval
