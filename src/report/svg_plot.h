// Plots as inline SVG text, for a report that needs no script and no network.
//
// svg_plot() draws a Plot over the run's time, 0..t_end_s: a frame, grid
// lines at "nice" steps (1, 2 or 5 times a power of ten) with their values on
// both axes, the axes' labels with units (the plot's x label, "time [s]" unless
// it says otherwise, and its y label),
// the title and a legend. Each series is a polyline (or a staircase for step
// series); long series are thinned to the minimum and the maximum of every
// pixel column, so a spike of one sample still shows and a 15,000-tick run
// stays a few thousand points. NaN values break the line; values outside a
// fixed range are clipped to the frame. svg_timeline() draws a run's mission
// states as coloured bands along the time axis, and its other events as
// marks in one row per kind. The output is one <svg> element with a viewBox,
// so it scales with the page; sizes are the kPlot* constants.
#pragma once

#include <string>
#include <vector>

#include "report/series.h"

namespace robocop::report {

inline constexpr int kPlotWidth_px = 1000;     // the report's content width
inline constexpr int kPlotHeight_px = 230;     // room for ~6 grid lines and a legend
inline constexpr int kPlotLeft_px = 70;        // y tick values and the rotated y label
inline constexpr int kPlotRight_px = 20;
inline constexpr int kPlotTop_px = 30;         // the title
inline constexpr int kPlotBottom_px = 44;      // x tick values and the x label
inline constexpr int kMaxTicks = 8;            // grid lines per axis at most (readable labels)

// Tick values in [lo, hi] at a nice step of at least min_step, at most
// max_count of them (at least 2 when lo < hi and the step fits).
std::vector<double> nice_ticks(double lo, double hi, int max_count, double min_step = 0.0);

std::string svg_plot(const Plot& plot, double t_end_s);
std::string svg_timeline(const std::vector<Event>& events, double t_end_s, const std::string& id);

// Text for SVG and HTML: & < > " ' escaped.
std::string xml_escape(const std::string& text);

}  // namespace robocop::report
