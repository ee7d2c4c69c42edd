// The top-down map of a finished run (map_draw.h with the run's overlay):
// the trajectory, every shot, each target's outcome, the wall collisions,
// and a caption with the score, the counts and how the run ended. What
// `robocop sim --record` saves as map.png and its report shows first.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "sim/arena.h"
#include "sim/simulation.h"

namespace robocop::sim {

// "score 1234  criminals 10/10  hostages harmed 0  collisions 0  finished at 127.6 s"
std::string run_caption(const RunResult& result);

cv::Mat draw_run_map(const Arena& arena, const RunResult& result);

}  // namespace robocop::sim
