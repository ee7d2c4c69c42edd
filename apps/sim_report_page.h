// What a simulated run's report.html says, beside the recorder's events and
// files: the title and verdict, the summary tables (arena, robot, run,
// score breakdown by the rules), the map, and the plots.
#pragma once

#include <vector>

#include "apps/sim_session.h"
#include "report/html_report.h"
#include "sim/arena.h"
#include "sim/simulation.h"

namespace robocop::cli {

report::ReportContent sim_report_content(const sim::Arena& arena, const sim::RunResult& result,
                                         const RunDescription& description, std::vector<report::Plot> plots);

}  // namespace robocop::cli
