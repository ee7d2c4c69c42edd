#include "sim/arena_variety.h"
#include "eval/report_table.h"

#include <cstdio>

#include "eval/merge.h"

namespace robocop::eval {

namespace {

std::string fmt(const char* format, auto... args) {
  char buf[256];
  const int n = std::snprintf(buf, sizeof buf, format, args...);
  return std::string(buf, static_cast<std::size_t>(n < 0 ? 0 : std::min<int>(n, sizeof buf - 1)));
}

std::string ratio(long long a, long long b) { return std::to_string(a) + "/" + std::to_string(b); }

std::string seconds(const std::optional<double>& s) { return s ? fmt("%.1f", *s) : std::string("-"); }

std::string row(const std::string& label, const Aggregate& a) {
  return fmt("%-9s %5d %8d %9s %9s %5lld %10lld %7s %5s\n", label.c_str(), a.runs, a.finished,
             ratio(a.criminals_neutralised, a.criminals_total).c_str(), ratio(a.hostages_harmed, a.hostages_total).c_str(),
             a.shots_fired, a.collisions, seconds(a.median_sim_time_s).c_str(), seconds(a.p90_sim_time_s).c_str());
}

}  // namespace

std::string format_table(const SweepReport& r, int bins) {
  const SweepSpec& s = r.sweep;
  std::string out;
  out += fmt("sweep: %d arenas from seed %llu, darkness %g..%g, %d rooms, distractors %s, variety %s\n", s.arenas,
             static_cast<unsigned long long>(s.seed), s.darkness_lo, s.darkness_hi, s.rooms,
             s.distractors ? "on" : "off", sim::variety_name(s.variety));
  out += "controller: " + s.controller.name + " (line " + s.controller.mission.line + ", model " + s.controller.mission.model + ", " +
         (s.controller.mission.tackle ? "tackle" : "shoot") + ")\n";
  if (r.shard.count > 1)
    out += fmt("shard %d/%d: %zu of the sweep's runs\n", r.shard.index, r.shard.count, r.runs.size());
  if (!r.missing.empty())
    out += "partial: " + std::to_string(r.missing.size()) + " runs missing (indices " + list_indices(r.missing) + ")\n";
  out += "\n";
  out += "darkness   runs finished criminals  hostages shots collisions  sim time [s]\n";
  out += "                             down/all harmed/all                 median   p90\n";
  out += row("all", aggregate(r.runs));
  for (const DarknessBin& b : aggregate_by_darkness(r.runs, bins))
    out += row(fmt("%.*f-%.*f", bins > 10 ? 2 : 1, b.lo, bins > 10 ? 2 : 1, b.hi), b.aggregate);
  std::string reasons;
  for (const auto& [reason, n] : aggregate(r.runs).end_reasons)
    reasons += (reasons.empty() ? "" : ", ") + reason + " " + std::to_string(n);
  out += "end reasons: " + (reasons.empty() ? std::string("-") : reasons) + "\n";
  return out;
}

}  // namespace robocop::eval
