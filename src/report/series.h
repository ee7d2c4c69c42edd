// The plain values a recorded run is made of, whatever world it ran in (the
// simulator or a real robot): time series for the plots and events for the
// event log and the report's timeline.
//
// A TimeSeries is samples (t [s], value) in time order; a NaN value breaks the
// plotted line (the quantity was not defined then, e.g. the line error while
// the robot scans). An Event is one thing that happened at one time: a kind
// (a short word: "shot", "hit", "refused", "door", "state", "fault", ...), a
// line of text for people, extra fields for the JSON line, and whether the
// report should show the camera frame of that moment beside it.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace robocop::report {

struct TimeSeries {
  std::string name;            // legend text, e.g. "left wheel"
  std::string colour;          // SVG colour, e.g. "#1f77b4"
  bool step = false;           // a value holds until the next sample (counts), instead of a line between samples
  std::vector<double> t_s;
  std::vector<double> value;

  void add(double t, double v) {
    t_s.push_back(t);
    value.push_back(v);
  }
  // Ends the present stretch of line: the next sample starts a new one.
  void gap(double t) {
    if (!value.empty() && value.back() == value.back()) add(t, std::numeric_limits<double>::quiet_NaN());
  }
};

// One plot: one or more series over the run's time, sharing a y axis.
struct Plot {
  std::string id;              // HTML id of the plot's SVG, e.g. "plot-line-error"
  std::string title;
  std::string y_label;         // with the unit, e.g. "duty [-1..1]"
  std::vector<TimeSeries> series;
  bool fixed_range = false;    // y axis from y_min to y_max instead of the data's range
  double y_min = 0.0, y_max = 1.0;
  double min_step = 0.0;       // the y grid's step is at least this (1 for counts)
  std::string x_label = "time [s]";  // the x axis runs from 0 to svg_plot's t_end_s in this quantity
};

// Event kinds the report colours and that a state timeline reads: a "state"
// event has the new state's name in fields["state"].
inline constexpr const char* kStateEvent = "state";

struct Event {
  double time_s = 0.0;
  std::string kind;
  std::string text;
  nlohmann::json fields = nlohmann::json::object();  // written to the log line as they are
  bool thumbnail = false;      // show the camera frame of this moment in the report
  // Set by the Recorder: the frame index shown and its thumbnail, relative to the record folder.
  std::int64_t frame = -1;
  std::string thumb;
};

}  // namespace robocop::report
