// A real robot's run watched: `robocop run --record DIR` and `--view`.
//
// The run loop (run/run_loop.h) calls step() after each command it sent; the
// session feeds the report's series (wheel commands, capture-to-command
// latency, the mission's line error and detections through MissionWatch),
// draws each new camera frame with what the mission perceived
// (report/frame_annotator.h) for the video and the live view, and writes one
// tick line per step (mission time, commands, line sensors, latency, the
// mission's state). The loop's own events (camera stalls, link drops,
// firmware resets, loop stalls, the end) go in the event log beside the
// mission's (states, engagements, shots, refusals) with the frame of that
// moment. finish() adds odometry.png (the path the mission's odometry
// believes, from the start pose; there is no ground truth on a real robot)
// and result.json, and writes report.html. The view's q asks the loop to stop
// (the robot is stopped and the port closed as on Ctrl-C). Watching changes
// no command: the mission is only observed.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/mission_watch.h"
#include "control/mission.h"
#include "report/live_view.h"
#include "report/recorder.h"
#include "report/run_series.h"
#include "robot/description.h"
#include "run/run_loop.h"

namespace robocop::cli {

struct RunSessionOptions {
  std::string record_dir;  // "": no recording
  bool view = false;
};

class RunSession {
public:
  // Bad input before anything moves (InputError, exit 2): an unusable record
  // folder, or --view without a display.
  static void check(const RunSessionOptions& options);

  RunSession(robot::Controller& controller, const robot::RobotDescription& robot, RunSessionOptions options);

  void step(const run::StepRecord& s);          // the loop's on_step hook
  void loop_event(const std::string& what);     // the loop's log line
  bool quit() const { return quit_; }           // q in the live view

  // Writes odometry.png, result.json (the run's summary) and report.html;
  // returns the paths written (none without a recording).
  std::vector<std::string> finish(const run::RunReport& report, const nlohmann::json& summary,
                                  const std::string& camera, const std::string& link);

private:
  void show_frame(const run::StepRecord& s);
  std::string tick_line(const run::StepRecord& s) const;
  std::string state_name() const;

  control::MissionController* mission_;
  robot::RobotDescription robot_;
  std::unique_ptr<report::Recorder> recorder_;
  std::unique_ptr<report::LiveView> view_;
  report::RunSeries series_;
  MissionWatch watch_;  // after series_: it feeds it
  std::vector<std::pair<double, double>> path_;  // the odometry's (x, y) at each step [m]
  double last_t_ = 0.0;
  std::int64_t frames_ = 0;
  bool quit_ = false;
};

}  // namespace robocop::cli
