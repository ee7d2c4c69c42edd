#include "sim/run_map.h"

#include <cstdio>

#include "sim/map_draw.h"

namespace robocop::sim {

std::string run_caption(const RunResult& result) {
  char caption[256];
  std::snprintf(caption, sizeof caption, "score %d  criminals %d/%d  hostages harmed %d  collisions %d  %s at %.1f s",
                result.score.total(), result.outcome.criminals_down, result.outcome.criminals_total,
                result.outcome.hostages_harmed, result.outcome.collisions, result.end_reason.c_str(),
                result.outcome.sim_time_s);
  return caption;
}

cv::Mat draw_run_map(const Arena& arena, const RunResult& result) {
  MapOverlay overlay;
  overlay.trajectory = result.record.trajectory;
  overlay.shots = result.record.shots;
  overlay.target_states = result.record.target_states;
  overlay.collisions_m = result.record.collisions_m;
  overlay.caption = run_caption(result);
  return draw_map(arena, &overlay);
}

}  // namespace robocop::sim
