#include "report/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace robocop::report {

namespace {

constexpr double kRangePad = 0.05;        // y range grows by this fraction each way (lines off the frame)
constexpr double kLineWidth_px = 1.5;     // series strokes
constexpr int kLegendSwatch_px = 18;      // legend line length
constexpr int kLegendGap_px = 14;         // between legend entries
constexpr double kLegendCharWidth_px = 6.6;  // at the 12 px font: to place the next entry
constexpr int kTimelineRow_px = 22;       // one row of event marks
constexpr int kTimelineStateRow_px = 28;  // the band of states
constexpr int kTimelineLabelMin_px = 46;  // a state band this wide carries its name
constexpr int kTimelineLegend_px = 22;    // the row of state colours under the axis
constexpr int kTimelineNames_px = 40;     // extra left margin of the timeline: its rows' kind names
constexpr int kMarkHalf_px = 8;           // an event mark's half height
constexpr int kTickFont_px = 11, kLabelFont_px = 12, kTitleFont_px = 14;  // readable at the page's 1000 px
constexpr int kTickGap_px = 6;            // between the frame and a y tick's value
constexpr int kXTickBaseline_px = 15;     // below the frame: the x ticks' values…
constexpr int kXLabelBaseline_px = 34;    // …and the x label
constexpr int kTitleBaseline_px = 19;     // from the top: the title and the legend's text
constexpr int kLegendLine_px = 15;        // from the top: the legend's swatches
constexpr int kYLabelX_px = 16;           // the rotated y label's centre, from the left
constexpr int kMoreTimeTicks = 4;         // the time axis is wider than tall: room for more ticks
constexpr double kFlatHalfRange = 0.5;    // flat data gets a range of ±max(this, kFlatRangeFrac of its value)
constexpr double kFlatRangeFrac = 0.1;
constexpr double kMinTime_s = 1e-3;       // a time axis is never empty
constexpr const char* kFont = "font-family=\"DejaVu Sans, Arial, sans-serif\"";
constexpr const char* kGridColour = "#e3e3e3";
constexpr const char* kTickColour = "#444";
constexpr const char* kTextColour = "#222";
constexpr const char* kFrameColour = "#888";

// Colours of states in order of first appearance (distinct on white).
constexpr const char* kBandPalette[] = {"#c7c7c7", "#9ecae1", "#fdd0a2", "#a1d99b", "#dadaeb", "#fcbba1",
                                        "#c6dbef", "#fee391", "#d9f0a3", "#bcbddc", "#fdae6b", "#74c476",
                                        "#6baed6", "#e7969c"};
// Event marks by kind; other kinds are grey.
const std::map<std::string, const char*> kMarkColours = {
    {"fire", "#ff7f0e"},    {"shot", "#ff7f0e"},      {"hit", "#2ca02c"},     {"hostage_harmed", "#d62728"},
    {"miss", "#7f7f7f"},    {"refused", "#9467bd"},   {"door", "#1f77b4"},    {"fault", "#d62728"},
    {"halt", "#d62728"},    {"collision", "#8c564b"}, {"tackle", "#e377c2"},  {"tackled", "#e377c2"},
    {"engage", "#17becf"},  {"neutralised", "#2ca02c"}, {"lost_sight", "#bcbd22"}, {"gave_up", "#bcbd22"},
    {"abandoned", "#bcbd22"}, {"stop", "#d62728"}};

std::string num(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.1f", v);
  return s;
}

std::string label(double v) {
  if (std::fabs(v) < 1e-12) v = 0.0;  // no "-0"
  char s[32];
  std::snprintf(s, sizeof s, "%.4g", v);
  return s;
}

// <text> at (x, y): `anchor` start, middle or end; `extra` more attributes.
std::string text(double x, double y, const std::string& content, int size, const char* anchor = "start",
                 const char* colour = kTextColour, const std::string& extra = {}) {
  return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" text-anchor=\"" + anchor + "\" font-size=\"" +
         std::to_string(size) + "\" fill=\"" + colour + "\" " + kFont + extra + ">" + xml_escape(content) + "</text>\n";
}

std::string line(double x1, double y1, double x2, double y2, const std::string& colour, double width = 1,
                 const std::string& inner = {}) {
  return "<line x1=\"" + num(x1) + "\" y1=\"" + num(y1) + "\" x2=\"" + num(x2) + "\" y2=\"" + num(y2) +
         "\" stroke=\"" + colour + "\" stroke-width=\"" + num(width) + "\"" +
         (inner.empty() ? "/>\n" : ">" + inner + "</line>\n");
}

std::string rect(double x, double y, double w, double h, const std::string& fill, const std::string& inner = {}) {
  return "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) + "\" height=\"" + num(h) +
         "\" fill=\"" + fill + "\"" + (inner.empty() ? "/>\n" : ">" + inner + "</rect>\n");
}

std::string title(const std::string& tip) { return "<title>" + xml_escape(tip) + "</title>"; }

struct Frame {
  double x0, y0, x1, y1;  // drawing area [px]
  double t_end, lo, hi;
  double px(double t) const { return x0 + (x1 - x0) * std::clamp(t / t_end, 0.0, 1.0); }
  double py(double v) const { return y1 - (y1 - y0) * std::clamp((v - lo) / (hi - lo), 0.0, 1.0); }
};

void data_range(const Plot& plot, double& lo, double& hi) {
  if (plot.fixed_range) {
    lo = plot.y_min;
    hi = plot.y_max;
    return;
  }
  lo = INFINITY;
  hi = -INFINITY;
  for (const TimeSeries& s : plot.series)
    for (double v : s.value)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!std::isfinite(lo)) lo = 0.0, hi = 1.0;
  if (hi - lo < 1e-12) {
    const double half = std::max(kFlatHalfRange, std::fabs(lo) * kFlatRangeFrac);
    lo -= half;
    hi += half;
  }
  const double pad = (hi - lo) * kRangePad;
  lo -= pad;
  hi += pad;
}

using Polyline = std::vector<std::pair<double, double>>;

// The series in pixels, split at NaNs, each pixel column reduced to its
// minimum and maximum in the order they came.
std::vector<Polyline> thin(const TimeSeries& s, const Frame& f) {
  std::vector<Polyline> lines(1);
  long column = -1;
  size_t min_at = 0, max_at = 0;
  auto flush = [&] {
    if (column < 0) return;
    const size_t a = std::min(min_at, max_at), b = std::max(min_at, max_at);
    lines.back().emplace_back(f.px(s.t_s[a]), f.py(s.value[a]));
    if (b != a) lines.back().emplace_back(f.px(s.t_s[b]), f.py(s.value[b]));
  };
  for (size_t i = 0; i < s.value.size() && i < s.t_s.size(); ++i) {
    if (!std::isfinite(s.value[i])) {
      flush();
      column = -1;
      if (!lines.back().empty()) lines.emplace_back();
      continue;
    }
    const long c = std::lround(std::floor(f.px(s.t_s[i])));
    if (c != column) {
      flush();
      column = c;
      min_at = max_at = i;
    } else {
      if (s.value[i] < s.value[min_at]) min_at = i;
      if (s.value[i] > s.value[max_at]) max_at = i;
    }
  }
  flush();
  return lines;
}

std::string points(const Polyline& line, bool step) {
  std::string out;
  for (size_t i = 0; i < line.size(); ++i) {
    if (step && i > 0) out += num(line[i].first) + "," + num(line[i - 1].second) + " ";
    out += num(line[i].first) + "," + num(line[i].second) + " ";
  }
  return out;
}

// Vertical grid lines at the time ticks, with their values under the frame.
void time_grid(std::string& svg, const Frame& f, const std::string& x_label = "time [s]") {
  for (double t : nice_ticks(0.0, f.t_end, kMaxTicks + kMoreTimeTicks)) {
    svg += line(f.px(t), f.y0, f.px(t), f.y1, kGridColour);
    svg += text(f.px(t), f.y1 + kXTickBaseline_px, label(t), kTickFont_px, "middle", kTickColour);
  }
  svg += text((f.x0 + f.x1) / 2, f.y1 + kXLabelBaseline_px, x_label, kLabelFont_px, "middle");
}

void value_grid(std::string& svg, const Frame& f, double min_step) {
  for (double v : nice_ticks(f.lo, f.hi, kMaxTicks, min_step)) {
    svg += line(f.x0, f.py(v), f.x1, f.py(v), kGridColour);
    svg += text(f.x0 - kTickGap_px, f.py(v) + kTickFont_px / 3.0, label(v), kTickFont_px, "end", kTickColour);
  }
}

std::string open_svg(const std::string& id, int height, const std::string& title) {
  return "<svg id=\"" + xml_escape(id) + "\" class=\"plot\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " +
         std::to_string(kPlotWidth_px) + " " + std::to_string(height) + "\" role=\"img\" aria-label=\"" +
         xml_escape(title) + "\">\n" + rect(0, 0, kPlotWidth_px, height, "#ffffff") +
         text(kPlotLeft_px, kTitleBaseline_px, title, kTitleFont_px, "start", kTextColour, " font-weight=\"bold\"");
}

double legend_width(const std::string& name) {
  return kLegendSwatch_px + kTickGap_px + kLegendCharWidth_px * static_cast<double>(name.size()) + kLegendGap_px;
}

// The series' names and colours, right-aligned on the title's line.
void legend(std::string& svg, const Plot& plot) {
  double x = kPlotWidth_px - kPlotRight_px;
  for (const TimeSeries& s : plot.series) x -= legend_width(s.name);
  for (const TimeSeries& s : plot.series) {
    svg += line(x, kLegendLine_px, x + kLegendSwatch_px, kLegendLine_px, s.colour, 3);
    svg += text(x + kLegendSwatch_px + kTickGap_px, kTitleBaseline_px, s.name, kLabelFont_px);
    x += legend_width(s.name);
  }
}

// The states' colours in one row under the time axis, in order of first appearance.
void state_legend(std::string& svg, const std::map<std::string, const char*>& colours, int y) {
  std::vector<std::pair<int, std::string>> order;
  for (const auto& [name, colour] : colours)
    order.emplace_back(static_cast<int>(std::find(std::begin(kBandPalette), std::end(kBandPalette), colour) -
                                        std::begin(kBandPalette)),
                       name);
  std::sort(order.begin(), order.end());
  double x = kPlotLeft_px;
  for (const auto& [index, name] : order) {
    svg += rect(x, y - kTickFont_px + 2, kLegendSwatch_px - 4, kTickFont_px + 1, colours.at(name));
    svg += text(x + kLegendSwatch_px, y + 1, name, kTickFont_px);
    x += legend_width(name) - kTickGap_px;
  }
}

const char* mark_colour(const std::string& kind) {
  const auto it = kMarkColours.find(kind);
  return it == kMarkColours.end() ? "#7f7f7f" : it->second;
}

void frame_box(std::string& svg, const Frame& f) {
  svg += "<rect x=\"" + num(f.x0) + "\" y=\"" + num(f.y0) + "\" width=\"" + num(f.x1 - f.x0) + "\" height=\"" +
         num(f.y1 - f.y0) + "\" fill=\"none\" stroke=\"" + kFrameColour + "\"/>\n";
}

// One band per stretch of a state, its name on it where it fits, the name as its tooltip.
void state_bands(std::string& svg, const std::vector<Event>& events, std::map<std::string, const char*>& colours,
                 const Frame& f) {
  const double baseline = f.y0 + kTimelineStateRow_px / 2.0 + kTickFont_px / 3.0;
  svg += text(f.x0 - kTickGap_px, baseline, "state", kLabelFont_px, "end");
  for (size_t i = 0; i < events.size(); ++i) {
    if (events[i].kind != kStateEvent) continue;
    size_t next = i + 1;
    while (next < events.size() && events[next].kind != kStateEvent) ++next;
    const double a = f.px(events[i].time_s), b = f.px(next < events.size() ? events[next].time_s : f.t_end);
    const std::string s = events[i].fields.value("state", std::string("?"));
    svg += rect(a, f.y0, std::max(b - a, 0.5), kTimelineStateRow_px, colours[s], title(s));
    if (b - a >= kTimelineLabelMin_px) svg += text(a + 3, baseline, s, kTickFont_px);
  }
}

// One row: the kind's name, a mark at each of its events with the event's text as tooltip.
void event_row(std::string& svg, const std::vector<Event>& events, const std::string& kind, double y, const Frame& f) {
  svg += text(f.x0 - kTickGap_px, y + kLabelFont_px / 3.0, kind, kLabelFont_px, "end");
  for (const Event& e : events)
    if (e.kind == kind)
      svg += line(f.px(e.time_s), y - kMarkHalf_px, f.px(e.time_s), y + kMarkHalf_px, mark_colour(e.kind), 2,
                  title(label(e.time_s) + " s: " + e.text));
}

}  // namespace

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::vector<double> nice_ticks(double lo, double hi, int max_count, double min_step) {
  if (!(hi > lo) || max_count < 2) return {lo};
  const double raw = std::max((hi - lo) / (max_count - 1), min_step);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  std::vector<double> out;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
    out.push_back(std::fabs(v) < step * 1e-9 ? 0.0 : v);
  return out;
}

std::string svg_plot(const Plot& plot, double t_end_s) {
  Frame f{kPlotLeft_px, kPlotTop_px, kPlotWidth_px - kPlotRight_px, kPlotHeight_px - kPlotBottom_px,
          std::max(t_end_s, kMinTime_s), 0, 1};
  data_range(plot, f.lo, f.hi);
  std::string svg = open_svg(plot.id, kPlotHeight_px, plot.title);
  value_grid(svg, f, plot.min_step);
  time_grid(svg, f, plot.x_label);
  frame_box(svg, f);
  if (f.lo < 0 && f.hi > 0) svg += line(f.x0, f.py(0), f.x1, f.py(0), kFrameColour);
  for (const TimeSeries& s : plot.series)
    for (const Polyline& run : thin(s, f))
      if (!run.empty())
        svg += "<polyline class=\"series\" fill=\"none\" stroke=\"" + s.colour + "\" stroke-width=\"" +
               num(kLineWidth_px) + "\" stroke-linejoin=\"round\" points=\"" + points(run, s.step) + "\"/>\n";
  const double mid_y = (f.y0 + f.y1) / 2;
  svg += text(kYLabelX_px, mid_y, plot.y_label, kLabelFont_px, "middle", kTextColour,
              " transform=\"rotate(-90 " + std::to_string(kYLabelX_px) + " " + num(mid_y) + ")\"");
  legend(svg, plot);
  return svg + "</svg>\n";
}

std::string svg_timeline(const std::vector<Event>& events, double t_end_s, const std::string& id) {
  std::vector<std::string> kinds;
  std::map<std::string, const char*> band_colour;
  for (const Event& e : events) {
    if (e.kind == kStateEvent) {
      const std::string s = e.fields.value("state", std::string("?"));
      if (!band_colour.count(s))
        band_colour[s] = kBandPalette[band_colour.size() % (sizeof kBandPalette / sizeof *kBandPalette)];
    } else if (std::find(kinds.begin(), kinds.end(), e.kind) == kinds.end()) {
      kinds.push_back(e.kind);
    }
  }
  const int rows_top = kPlotTop_px + kTimelineStateRow_px + kMarkHalf_px;
  const int height = rows_top + kTimelineRow_px * static_cast<int>(kinds.size()) + kPlotBottom_px + kTimelineLegend_px;
  const Frame f{kPlotLeft_px + kTimelineNames_px, kPlotTop_px, kPlotWidth_px - kPlotRight_px,
                static_cast<double>(height - kPlotBottom_px - kTimelineLegend_px), std::max(t_end_s, kMinTime_s), 0, 1};
  std::string svg = open_svg(id, height, "Mission timeline: states and events");
  time_grid(svg, f);
  state_bands(svg, events, band_colour, f);
  for (size_t k = 0; k < kinds.size(); ++k)
    event_row(svg, events, kinds[k], rows_top + kTimelineRow_px * (static_cast<double>(k) + 0.5), f);
  frame_box(svg, f);
  state_legend(svg, band_colour, height - kTimelineLegend_px / 2);
  return svg + "</svg>\n";
}

}  // namespace robocop::report
