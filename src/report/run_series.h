// The time series every run's report plots, whatever world the run was in:
// the line follower's lateral error, the wheel commands, the criminals and
// hostages vision found in each frame, and the control loop's latency.
//
// The caller adds samples as the run goes (a gap where the follower did not
// steer); plots() turns them into the report's four plots with labelled
// axes and units. A lateral error in metres is plotted in millimetres. The
// latency's meaning is the caller's: the simulator plots the controller's
// step time, a real robot the time from capture to command.
#pragma once

#include <string>
#include <vector>

#include "report/series.h"

namespace robocop::report {

class RunSeries {
public:
  // `error_unit` is the follower's (LineFollower::error_unit(): "m", "rad", ...).
  explicit RunSeries(std::string error_unit = "m", std::string latency_label = "controller step time [ms]");

  void line_error(double t, double error);  // the follower steered
  void no_line_error(double t);             // it did not (the plot's line breaks)
  void commands(double t, double left, double right);
  void detections(double t, int criminals, int hostages);
  void latency_ms(double t, double ms);

  std::vector<Plot> plots() const;
  // The unit the error is plotted in ("mm" for "m"), and an error in it.
  const std::string& plotted_unit() const { return plotted_unit_; }
  double plotted(double error) const { return error * error_scale_; }

private:
  std::string plotted_unit_;
  double error_scale_ = 1.0;
  std::string latency_label_;
  TimeSeries error_, left_, right_, criminals_, hostages_, latency_;
};

}  // namespace robocop::report
