// One simulated run watched: recorded into a folder (report/recorder.h), shown
// in the live view (report/live_view.h), or both — `robocop sim --record
// DIR --view` and `robocop eval --record-worst K`.
//
// The session drives the simulation tick by tick (as Simulation::run does)
// through a SupervisedController, and listens to the mission (MissionWatch,
// mission_watch.h) when the brain is the mission. Each tick it
// writes the simulator's tick line with the mission's state, the line
// error and the controller's step time added; each camera frame it draws
// the frame with what the mission perceived (report/frame_annotator.h) for
// the video and the view; it logs the mission's events (states, engagements,
// shots requested, refusals with their reason, faults) and the simulator's
// ground truth (shots that hit or missed, tackles, collisions, door passes,
// the end). finish() adds the top-down map and result.json and writes
// report.html. The live view's q, and SIGINT/SIGTERM, stop the robot and end
// the run as a halt ("stopped from the live view"); the recording is whole.
// Watching never changes the run: the same ticks, the same result.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "apps/mission_watch.h"
#include "apps/supervised_controller.h"
#include "control/mission.h"
#include "report/frame_annotator.h"
#include "report/live_view.h"
#include "report/recorder.h"
#include "report/run_series.h"
#include "sim/simulation.h"

namespace robocop::cli {

struct SessionOptions {
  std::string record_dir;       // "" : no recording
  int frame_png_every = 15;     // raw frames as PNG in frames/ (0: none)
  bool video = true;            // video.avi
  bool view = false;
  double view_speed = 1.0;      // the live view's multiple of real time (0: as fast as it goes)
};

// What the report says about the run besides what the simulator knows.
struct RunDescription {
  std::string title;            // "robocop sim", "robocop eval run 17"
  std::string arena;            // "built-in default arena", a file, "generated from seed 42"
  std::string controller;       // "mission (line sensors, colours chroma)"
  std::string motors;           // the actuation's name
};

class SimSession {
public:
  // `controller` is the brain; a MissionController is observed (mission_watch.h).
  // The record folder and the display must have been checked (check_session()).
  SimSession(sim::Simulation& sim, robot::Controller& controller, SessionOptions options);

  // Runs to the end, or until q / a signal stopped it.
  sim::RunResult run(sim::Actuation& actuation);
  // Writes map.png, result.json and report.html; returns the paths written (none without a recording).
  std::vector<std::string> finish(const sim::RunResult& result, const RunDescription& description);
  bool stopped_by_user() const { return quit_; }

private:
  void after_tick(const sim::TickInfo& tick);
  void show_frame(const sim::TickInfo& tick);
  void log_ground_truth(const sim::TickInfo& tick);
  void log(report::Event e);
  std::string status_text(double time_s) const;
  // The simulator's tick line with the mission's state, the line error and the step time added.
  std::string tick_line(const sim::TickInfo& tick) const;

  sim::Simulation& sim_;
  SupervisedController supervised_;
  control::MissionController* mission_ = nullptr;
  SessionOptions options_;
  std::unique_ptr<report::Recorder> recorder_;
  std::unique_ptr<report::LiveView> view_;
  report::RunSeries series_;
  MissionWatch watch_;                   // after series_: it feeds it
  int collisions_ = 0;
  bool quit_ = false;
};

// Bad input before a run (InputError, exit 2): an unusable record folder,
// or --view without a display.
void check_session(const SessionOptions& options);

}  // namespace robocop::cli
