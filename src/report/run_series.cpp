#include "report/run_series.h"

namespace robocop::report {

namespace {
// Series colours (the common "tab10" hues: distinct, and readable on white).
constexpr const char* kBlue = "#1f77b4";
constexpr const char* kOrange = "#ff7f0e";
constexpr const char* kGreen = "#2ca02c";
constexpr const char* kRed = "#d62728";
constexpr const char* kPurple = "#9467bd";
constexpr double kMmPerM = 1000.0;
constexpr double kDutyRange = 1.05;  // the wheel plot's y axis: full duty and a margin, so ±1 is not on the frame
}  // namespace

RunSeries::RunSeries(std::string error_unit, std::string latency_label)
    : plotted_unit_(error_unit == "m" ? "mm" : error_unit),
      error_scale_(error_unit == "m" ? kMmPerM : 1.0),
      latency_label_(std::move(latency_label)) {
  error_ = {"lateral error", kRed, false, {}, {}};
  left_ = {"left wheel", kBlue, false, {}, {}};
  right_ = {"right wheel", kOrange, false, {}, {}};
  criminals_ = {"criminals", kRed, true, {}, {}};
  hostages_ = {"hostages", kGreen, true, {}, {}};
  latency_ = {"step time", kPurple, false, {}, {}};
}

void RunSeries::line_error(double t, double error) { error_.add(t, plotted(error)); }
void RunSeries::no_line_error(double t) { error_.gap(t); }

void RunSeries::commands(double t, double left, double right) {
  left_.add(t, left);
  right_.add(t, right);
}

void RunSeries::detections(double t, int criminals, int hostages) {
  criminals_.add(t, criminals);
  hostages_.add(t, hostages);
}

void RunSeries::latency_ms(double t, double ms) { latency_.add(t, ms); }

std::vector<Plot> RunSeries::plots() const {
  std::vector<Plot> out;
  out.push_back({"plot-line-error", "Line follower: lateral error (+ = line to the left)",
                 "error [" + plotted_unit_ + "]", {error_}, false, 0, 1, 0});
  out.push_back({"plot-wheels", "Wheel commands", "duty [-1..1]", {left_, right_}, true, -kDutyRange, kDutyRange, 0});
  out.push_back({"plot-detections", "Targets found per camera frame", "targets in view", {criminals_, hostages_},
                 false, 0, 1, 1});
  out.push_back({"plot-latency", "Control loop latency", latency_label_, {latency_}, false, 0, 1, 0});
  return out;
}

}  // namespace robocop::report
