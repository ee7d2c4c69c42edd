// The report's SVG plots and HTML page, from plain values: ticks, labels,
// thinning of long series, gaps, escaping, and the page's sections.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <cstdlib>
#include <string>

#include "report/html_report.h"
#include "report/run_series.h"
#include "report/svg_plot.h"

namespace robocop::report {
namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// Every point of every polyline, as (x, y) pixels.
std::vector<std::pair<double, double>> polyline_points(const std::string& svg) {
  std::vector<std::pair<double, double>> out;
  const std::string key = "points=\"";
  for (size_t at = svg.find(key); at != std::string::npos; at = svg.find(key, at + 1)) {
    const char* p = svg.c_str() + at + key.size();
    for (char* end = nullptr;; p = end) {
      const double x = std::strtod(p, &end);
      if (end == p || *end != ',') break;
      const double y = std::strtod(end + 1, &end);
      out.emplace_back(x, y);
    }
  }
  return out;
}

TEST(NiceTicks, StepsOfOneTwoFiveTimesAPowerOfTen) {
  EXPECT_EQ(nice_ticks(0, 10, 6), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(nice_ticks(-1.05, 1.05, 8), (std::vector<double>{-1, -0.5, 0, 0.5, 1}));
  const auto t = nice_ticks(0, 127.6, 12);  // 12 ticks at most: a step of 20 over 0..127.6
  EXPECT_EQ(t.front(), 0);
  EXPECT_EQ(t.back(), 120);
  EXPECT_LE(t.size(), 12u);
  EXPECT_EQ(nice_ticks(3, 3, 8), (std::vector<double>{3}));
  EXPECT_EQ(nice_ticks(-0.2, 2.2, 8, 1.0), (std::vector<double>{0, 1, 2}));  // counts: whole steps
}

TEST(SvgPlot, HasTitleAxesWithUnitsAndLegend) {
  Plot p{"plot-x", "Wheel <commands>", "duty [-1..1]", {}, true, -1, 1};
  TimeSeries s{"left wheel", "#1f77b4", false, {0, 1, 2}, {0, 0.5, -0.5}};
  p.series.push_back(s);
  const std::string svg = svg_plot(p, 2.0);
  EXPECT_EQ(svg.rfind("<svg id=\"plot-x\"", 0), 0u);
  EXPECT_NE(svg.find("Wheel &lt;commands&gt;"), std::string::npos);  // escaped
  EXPECT_NE(svg.find(">time [s]</text>"), std::string::npos);
  EXPECT_NE(svg.find(">duty [-1..1]</text>"), std::string::npos);
  EXPECT_NE(svg.find(">left wheel</text>"), std::string::npos);
  EXPECT_EQ(count(svg, "<polyline"), 1);
  // The y ticks of the fixed range -1..1 are labelled.
  for (const char* v : {">-1</text>", ">-0.5</text>", ">0</text>", ">0.5</text>", ">1</text>"})
    EXPECT_NE(svg.find(v), std::string::npos) << v;
}

TEST(SvgPlot, LongSeriesAreThinnedButKeepTheirSpike) {
  TimeSeries s{"step time", "#9467bd", false, {}, {}};
  const int n = 100000;
  for (int i = 0; i < n; ++i) s.add(i * 0.001, i == 54321 ? 9.0 : 0.1);
  Plot p{"plot-l", "latency", "ms", {s}, false, 0, 1};
  const std::string svg = svg_plot(p, n * 0.001);
  const auto pts = polyline_points(svg);
  // At most the column's minimum and maximum for each pixel column of the drawing area.
  EXPECT_LE(pts.size(), 2u * (kPlotWidth_px - kPlotLeft_px - kPlotRight_px + 1));
  EXPECT_GT(pts.size(), 100u);
  double top = 1e9;
  for (const auto& [x, y] : pts) top = std::min(top, y);
  // The spike (the data's maximum) reaches the top of the padded range: 5 % below the frame's top.
  const double area = kPlotHeight_px - kPlotBottom_px - kPlotTop_px;
  EXPECT_NEAR(top, kPlotTop_px + area * 0.05 / 1.1, 1.0);
}

TEST(SvgPlot, NanBreaksTheLineAndStepSeriesAreStairs) {
  TimeSeries s{"error", "#d62728", false, {}, {}};
  s.add(0, 1);
  s.add(1, 2);
  s.gap(1.5);
  s.gap(1.6);  // a second gap adds nothing
  s.add(2, 1);
  s.add(3, 2);
  EXPECT_EQ(s.value.size(), 5u);
  const std::string svg = svg_plot({"p", "t", "mm", {s}, false, 0, 1}, 3);
  EXPECT_EQ(count(svg, "<polyline"), 2);

  TimeSeries c{"criminals", "#d62728", true, {0, 1, 2}, {0, 2, 1}};
  const auto pts = polyline_points(svg_plot({"q", "t", "n", {c}, false, 0, 1}, 2));
  ASSERT_EQ(pts.size(), 5u);  // 3 samples, 2 risers
  EXPECT_DOUBLE_EQ(pts[1].second, pts[0].second);  // holds the old value until the next sample…
  EXPECT_DOUBLE_EQ(pts[1].first, pts[2].first);    // …then steps
}

TEST(SvgTimeline, StatesAsBandsEventsAsMarksByKind) {
  std::vector<Event> ev;
  auto state = [&](double t, const char* s) {
    Event e;
    e.time_s = t;
    e.kind = kStateEvent;
    e.fields["state"] = s;
    ev.push_back(e);
  };
  state(0, "start");
  state(1, "follow");
  ev.push_back({2.0, "fire", "fires at track 1", nlohmann::json::object(), true, -1, ""});
  state(5, "scan");
  ev.push_back({6.0, "refused", "hostage in line of fire", nlohmann::json::object(), true, -1, ""});
  const std::string svg = svg_timeline(ev, 10, "plot-timeline");
  EXPECT_EQ(count(svg, "<title>follow</title>"), 1);
  EXPECT_EQ(count(svg, "</title></rect>"), 3);  // one band per state…
  EXPECT_NE(svg.find(">scan</text>"), std::string::npos);  // …and each state in the legend
  EXPECT_NE(svg.find(">fire</text>"), std::string::npos);
  EXPECT_NE(svg.find(">refused</text>"), std::string::npos);
  EXPECT_NE(svg.find("6 s: hostage in line of fire"), std::string::npos);
}

TEST(HtmlReport, SectionsImagesPlotsAndEscapedEvents) {
  ReportContent c;
  c.title = "robocop sim: <test>";
  c.verdict = "finished";
  c.summary.push_back({"Score", {{"total", "120"}}});
  c.figures.push_back({"map.png", "the map"});
  RunSeries series("m");
  series.line_error(0, 0.002);
  series.line_error(1, -0.001);
  series.commands(0, 0.5, 0.6);
  c.plots = series.plots();
  c.t_end_s = 1;
  c.events.push_back({0.5, "refused", "a <hostage> & more", nlohmann::json::object(), true, 3, "thumbs/000003.jpg"});
  c.events.push_back({0.6, kStateEvent, "state aim", {{"state", "aim"}}, false, -1, ""});
  const std::string h = render_report_html(c);
  EXPECT_EQ(h.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(h.find("<title>robocop sim: &lt;test&gt;</title>"), std::string::npos);
  EXPECT_NE(h.find("<img src=\"map.png\""), std::string::npos);
  EXPECT_NE(h.find("<img src=\"thumbs/000003.jpg\""), std::string::npos);
  EXPECT_NE(h.find("a &lt;hostage&gt; &amp; more"), std::string::npos);
  EXPECT_EQ(count(h, "<svg "), 5);  // the timeline and the four run plots
  EXPECT_NE(h.find("error [mm]"), std::string::npos);
  EXPECT_EQ(h.find("state aim</td>"), std::string::npos);  // state changes are not table rows
  EXPECT_EQ(h.find("<script"), std::string::npos);
  EXPECT_EQ(count(h, "http"), count(h, "http://www.w3.org/2000/svg"));  // no link out but the SVG namespace
}

}  // namespace
}  // namespace robocop::report
