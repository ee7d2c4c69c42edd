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
constexpr const char* kFont = "font-family=\"DejaVu Sans, Arial, sans-serif\"";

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
    const double half = std::max(0.5, std::fabs(lo) * 0.1);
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

void grid(std::string& svg, const Frame& f) {
  for (double v : nice_ticks(f.lo, f.hi, kMaxTicks)) {
    const std::string y = num(f.py(v));
    svg += "<line x1=\"" + num(f.x0) + "\" y1=\"" + y + "\" x2=\"" + num(f.x1) + "\" y2=\"" + y +
           "\" stroke=\"#e3e3e3\"/>\n<text x=\"" + num(f.x0 - 6) + "\" y=\"" + num(f.py(v) + 4) +
           "\" text-anchor=\"end\" font-size=\"11\" fill=\"#444\" " + kFont + ">" + label(v) + "</text>\n";
  }
  for (double t : nice_ticks(0.0, f.t_end, kMaxTicks + 4)) {
    const std::string x = num(f.px(t));
    svg += "<line x1=\"" + x + "\" y1=\"" + num(f.y0) + "\" x2=\"" + x + "\" y2=\"" + num(f.y1) +
           "\" stroke=\"#e3e3e3\"/>\n<text x=\"" + x + "\" y=\"" + num(f.y1 + 15) +
           "\" text-anchor=\"middle\" font-size=\"11\" fill=\"#444\" " + kFont + ">" + label(t) + "</text>\n";
  }
}

std::string open_svg(const std::string& id, int height, const std::string& title) {
  return "<svg id=\"" + xml_escape(id) + "\" class=\"plot\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " +
         std::to_string(kPlotWidth_px) + " " + std::to_string(height) + "\" role=\"img\" aria-label=\"" +
         xml_escape(title) + "\">\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n<text x=\"" +
         std::to_string(kPlotLeft_px) + "\" y=\"19\" font-size=\"14\" font-weight=\"bold\" fill=\"#222\" " + kFont +
         ">" + xml_escape(title) + "</text>\n";
}

std::string time_axis_label(const Frame& f) {
  return "<text x=\"" + num((f.x0 + f.x1) / 2) + "\" y=\"" + num(f.y1 + 34) +
         "\" text-anchor=\"middle\" font-size=\"12\" fill=\"#222\" " + kFont + ">time [s]</text>\n";
}

void legend(std::string& svg, const Plot& plot) {
  double width = 0;
  for (const TimeSeries& s : plot.series)
    width += kLegendSwatch_px + 6 + kLegendCharWidth_px * static_cast<double>(s.name.size()) + kLegendGap_px;
  double x = kPlotWidth_px - kPlotRight_px - width;
  for (const TimeSeries& s : plot.series) {
    svg += "<line x1=\"" + num(x) + "\" y1=\"15\" x2=\"" + num(x + kLegendSwatch_px) + "\" y2=\"15\" stroke=\"" +
           s.colour + "\" stroke-width=\"3\"/>\n<text x=\"" + num(x + kLegendSwatch_px + 6) +
           "\" y=\"19\" font-size=\"12\" fill=\"#222\" " + kFont + ">" + xml_escape(s.name) + "</text>\n";
    x += kLegendSwatch_px + 6 + kLegendCharWidth_px * static_cast<double>(s.name.size()) + kLegendGap_px;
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
    svg += "<rect x=\"" + num(x) + "\" y=\"" + num(y - 9) + "\" width=\"14\" height=\"12\" fill=\"" +
           colours.at(name) + "\"/>\n<text x=\"" + num(x + 18) + "\" y=\"" + num(y + 1) + "\" font-size=\"11\" " +
           kFont + ">" + xml_escape(name) + "</text>\n";
    x += 18 + kLegendCharWidth_px * static_cast<double>(name.size()) + kLegendGap_px;
  }
}

const char* mark_colour(const std::string& kind) {
  const auto it = kMarkColours.find(kind);
  return it == kMarkColours.end() ? "#7f7f7f" : it->second;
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

std::vector<double> nice_ticks(double lo, double hi, int max_count) {
  if (!(hi > lo) || max_count < 2) return {lo};
  const double raw = (hi - lo) / (max_count - 1);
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
          std::max(t_end_s, 1e-3), 0, 1};
  data_range(plot, f.lo, f.hi);
  std::string svg = open_svg(plot.id, kPlotHeight_px, plot.title);
  grid(svg, f);
  svg += "<rect x=\"" + num(f.x0) + "\" y=\"" + num(f.y0) + "\" width=\"" + num(f.x1 - f.x0) + "\" height=\"" +
         num(f.y1 - f.y0) + "\" fill=\"none\" stroke=\"#888\"/>\n";
  if (f.lo < 0 && f.hi > 0)
    svg += "<line x1=\"" + num(f.x0) + "\" y1=\"" + num(f.py(0)) + "\" x2=\"" + num(f.x1) + "\" y2=\"" +
           num(f.py(0)) + "\" stroke=\"#aaa\"/>\n";
  for (const TimeSeries& s : plot.series)
    for (const Polyline& line : thin(s, f))
      if (!line.empty())
        svg += "<polyline class=\"series\" fill=\"none\" stroke=\"" + s.colour + "\" stroke-width=\"" +
               num(kLineWidth_px) + "\" stroke-linejoin=\"round\" points=\"" + points(line, s.step) + "\"/>\n";
  svg += time_axis_label(f);
  const double mid_y = (f.y0 + f.y1) / 2;
  svg += "<text x=\"16\" y=\"" + num(mid_y) + "\" transform=\"rotate(-90 16 " + num(mid_y) +
         ")\" text-anchor=\"middle\" font-size=\"12\" fill=\"#222\" " + kFont + ">" + xml_escape(plot.y_label) +
         "</text>\n";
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
  const int rows_top = kPlotTop_px + kTimelineStateRow_px + 8;
  const int height = rows_top + kTimelineRow_px * static_cast<int>(kinds.size()) + kPlotBottom_px + kTimelineLegend_px;
  Frame f{kPlotLeft_px + 40, kPlotTop_px, kPlotWidth_px - kPlotRight_px,
          static_cast<double>(height - kPlotBottom_px - kTimelineLegend_px),
          std::max(t_end_s, 1e-3), 0, 1};
  std::string svg = open_svg(id, height, "Mission timeline: states and events");
  for (double t : nice_ticks(0.0, f.t_end, kMaxTicks + 4))
    svg += "<line x1=\"" + num(f.px(t)) + "\" y1=\"" + num(f.y0) + "\" x2=\"" + num(f.px(t)) + "\" y2=\"" + num(f.y1) +
           "\" stroke=\"#e3e3e3\"/>\n<text x=\"" + num(f.px(t)) + "\" y=\"" + num(f.y1 + 15) +
           "\" text-anchor=\"middle\" font-size=\"11\" fill=\"#444\" " + kFont + ">" + label(t) + "</text>\n";
  svg += "<text x=\"" + num(f.x0 - 6) + "\" y=\"" + num(f.y0 + 18) + "\" text-anchor=\"end\" font-size=\"12\" " + kFont +
         ">state</text>\n";
  for (size_t i = 0; i < events.size(); ++i) {
    if (events[i].kind != kStateEvent) continue;
    size_t next = i + 1;
    while (next < events.size() && events[next].kind != kStateEvent) ++next;
    const double a = f.px(events[i].time_s), b = f.px(next < events.size() ? events[next].time_s : f.t_end);
    const std::string s = events[i].fields.value("state", std::string("?"));
    svg += "<rect x=\"" + num(a) + "\" y=\"" + num(f.y0) + "\" width=\"" + num(std::max(b - a, 0.5)) + "\" height=\"" +
           std::to_string(kTimelineStateRow_px) + "\" fill=\"" + band_colour[s] + "\"><title>" + xml_escape(s) +
           "</title></rect>\n";
    if (b - a >= kTimelineLabelMin_px)
      svg += "<text x=\"" + num(a + 3) + "\" y=\"" + num(f.y0 + 18) + "\" font-size=\"11\" fill=\"#222\" " + kFont +
             ">" + xml_escape(s) + "</text>\n";
  }
  for (size_t k = 0; k < kinds.size(); ++k) {
    const double y = rows_top + kTimelineRow_px * static_cast<double>(k) + kTimelineRow_px / 2.0;
    svg += "<text x=\"" + num(f.x0 - 6) + "\" y=\"" + num(y + 4) + "\" text-anchor=\"end\" font-size=\"12\" " + kFont +
           ">" + xml_escape(kinds[k]) + "</text>\n";
    for (const Event& e : events)
      if (e.kind == kinds[k])
        svg += "<line x1=\"" + num(f.px(e.time_s)) + "\" y1=\"" + num(y - 8) + "\" x2=\"" + num(f.px(e.time_s)) +
               "\" y2=\"" + num(y + 8) + "\" stroke=\"" + mark_colour(e.kind) + "\" stroke-width=\"2\"><title>" +
               xml_escape(label(e.time_s) + " s: " + e.text) + "</title></line>\n";
  }
  svg += "<rect x=\"" + num(f.x0) + "\" y=\"" + num(f.y0) + "\" width=\"" + num(f.x1 - f.x0) + "\" height=\"" +
         num(f.y1 - f.y0) + "\" fill=\"none\" stroke=\"#888\"/>\n" + time_axis_label(f);
  state_legend(svg, band_colour, height - kTimelineLegend_px / 2);
  return svg + "</svg>\n";
}

}  // namespace robocop::report
