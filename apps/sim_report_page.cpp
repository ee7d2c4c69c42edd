#include "apps/sim_report_page.h"

#include <cstdio>
#include <string>

#include "sim/run_map.h"

namespace robocop::cli {

namespace {

std::string fmt(const char* format, double v) {
  char s[64];
  std::snprintf(s, sizeof s, format, v);
  return s;
}

std::string of(int a, int b) { return std::to_string(a) + " / " + std::to_string(b); }

std::string points(int p) {
  char s[16];
  std::snprintf(s, sizeof s, "%+d", p);
  return s;
}

report::SummaryTable arena_table(const sim::Arena& arena, const RunDescription& d) {
  int criminals = 0, hostages = 0;
  for (const sim::Room& r : arena.rooms)
    for (const sim::Target& t : r.targets) (t.kind == sim::TargetKind::Criminal ? criminals : hostages)++;
  return {"Arena",
          {{"arena", d.arena},
           {"name", arena.name},
           {"rooms", std::to_string(arena.rooms.size())},
           {"criminals / hostages", std::to_string(criminals) + " / " + std::to_string(hostages)},
           {"ambient light", fmt("%.2f (0 dark .. 1 lit)", arena.lighting.ambient)},
           {"time limit", fmt("%.0f s", arena.rules.time_limit_s)}}};
}

report::SummaryTable robot_table(const robot::RobotDescription& r) {
  const robot::CameraParams& c = r.camera;
  return {"Robot",
          {{"name", r.name},
           {"camera", std::to_string(c.width_px) + "x" + std::to_string(c.height_px) + fmt(" at %.0f Hz", c.rate_hz)},
           {"field of view", fmt("%.0f deg", c.hfov_deg)},
           {"camera height, tilt", fmt("%.2f m, ", c.height_m) + fmt("%.0f deg", c.tilt_deg)},
           {"wheel separation", fmt("%.3f m", r.wheel_separation_m)},
           {"magazine", std::to_string(r.shooter.magazine) + " rounds"}}};
}

report::SummaryTable run_table(const sim::RunResult& r, const RunDescription& d) {
  return {"Run",
          {{"controller", d.controller},
           {"motors", d.motors},
           {"ended", r.end_reason},
           {"simulated time", fmt("%.1f s", r.outcome.sim_time_s)},
           {"wall time", fmt("%.2f s", r.wall_time_s)},
           {"ticks / frames", std::to_string(r.ticks) + " / " + std::to_string(r.frames)},
           {"rooms", of(r.rooms_completed, r.rooms_total)},
           {"shots fired", std::to_string(r.shots_fired)}}};
}

report::SummaryTable score_table(const sim::RunResult& r) {
  const sim::Outcome& o = r.outcome;
  const sim::ScoreBreakdown& s = r.score;
  return {"Score",
          {{"criminals neutralised " + of(o.criminals_down, o.criminals_total), points(s.criminals)},
           {"hostages safe " + of(o.hostages_total - o.hostages_harmed, o.hostages_total), points(s.hostages_safe)},
           {"hostages harmed " + std::to_string(o.hostages_harmed), points(s.hostages_harmed)},
           {"wall collisions " + std::to_string(o.collisions), points(s.collisions)},
           {"time bonus", points(s.time_bonus)},
           {"total", std::to_string(s.total())}}};
}

}  // namespace

report::ReportContent sim_report_content(const sim::Arena& arena, const sim::RunResult& result,
                                         const RunDescription& description, std::vector<report::Plot> plots) {
  report::ReportContent c;
  c.title = description.title + ": " + description.arena;
  const sim::Outcome& o = result.outcome;
  c.verdict = result.end_reason + fmt(" after %.1f s: ", o.sim_time_s) + "score " +
              std::to_string(result.score.total()) + ", " + std::to_string(o.criminals_down) + " of " +
              std::to_string(o.criminals_total) + " criminals down, " + std::to_string(o.hostages_harmed) +
              " hostages harmed, " + std::to_string(o.collisions) + " collisions";
  c.summary = {arena_table(arena, description), robot_table(arena.robot), run_table(result, description),
               score_table(result)};
  c.figures.push_back({"map.png", "Top-down map: the path (blue at the start to yellow at the end), every shot "
                                  "(orange: hit, grey dashes: miss), what fell. " + sim::run_caption(result)});
  c.plots = std::move(plots);
  c.t_end_s = o.sim_time_s;
  c.files = {{"result.json", "the score and counts, each target's outcome (as `robocop sim --json`)"},
             {"map.png", "the top-down map"}};
  return c;
}

}  // namespace robocop::cli
