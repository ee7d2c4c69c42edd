// The human-readable form of a sweep report: what was run, then one table row
// for all runs and one per darkness bin, then how the runs ended:
//
//   sweep: 20 arenas from seed 7, darkness 0..1, 4 rooms, distractors on
//   controller: oracle (line camera, model chroma, shoot)
//
//   darkness   runs finished criminals hostages shots collisions  sim time [s]
//                              down/all harmed/all                 median   p90
//   all          20       20     57/57      0/40    60          0    41.2  48.3
//   0.0-0.2       4        4     12/12       0/8    12          0    40.1  44.0
//   ...
//   end reasons: finished 20
//
// Like the JSON, the text depends only on the report, never on wall time.
#pragma once

#include <string>

#include "eval/sweep_report.h"

namespace robocop::eval {

std::string format_table(const SweepReport& report, int bins = kDefaultDarknessBins);

}  // namespace robocop::eval
