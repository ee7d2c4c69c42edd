#include "report/html_report.h"

#include <cstdio>

#include "report/svg_plot.h"

namespace robocop::report {

namespace {

// The page's whole style: a readable column of kPlotWidth_px, tables, badges by event kind.
constexpr const char* kStyle = R"(
body { font-family: "DejaVu Sans", Arial, sans-serif; margin: 0; background: #f4f5f7; color: #222; }
main { max-width: 1040px; margin: 0 auto; padding: 16px 20px 40px; }
h1 { font-size: 24px; margin: 12px 0 4px; }
h2 { font-size: 18px; margin: 28px 0 10px; border-bottom: 1px solid #ccd; padding-bottom: 4px; }
p.verdict { font-size: 16px; margin: 0 0 12px; color: #333; }
.cards { display: flex; flex-wrap: wrap; gap: 12px; }
.card { background: #fff; border: 1px solid #dde; border-radius: 6px; padding: 8px 12px; min-width: 200px; flex: 1; }
.card h3 { font-size: 14px; margin: 2px 0 6px; color: #446; }
table { border-collapse: collapse; font-size: 13px; }
.card td { padding: 2px 8px 2px 0; vertical-align: top; }
.card td.v { font-weight: bold; text-align: right; }
figure { margin: 0 0 16px; background: #fff; border: 1px solid #dde; border-radius: 6px; padding: 8px; }
figure img { max-width: 100%; display: block; margin: 0 auto; }
figcaption { font-size: 13px; color: #555; margin-top: 6px; }
svg.plot { width: 100%; height: auto; display: block; background: #fff; border: 1px solid #dde;
           border-radius: 6px; margin-bottom: 12px; }
table.events { width: 100%; background: #fff; border: 1px solid #dde; }
table.events th { text-align: left; background: #e8eaf0; padding: 4px 8px; }
table.events td { border-top: 1px solid #eee; padding: 4px 8px; vertical-align: middle; }
table.events td.t { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
table.events img { width: 160px; display: block; }
.badge { display: inline-block; padding: 1px 7px; border-radius: 9px; color: #fff; font-size: 12px; background: #7f7f7f; }
.k-fire, .k-shot { background: #e8700a; } .k-hit, .k-neutralised { background: #2a9a2a; }
.k-hostage_harmed, .k-fault, .k-halt, .k-stop { background: #d62728; } .k-refused { background: #9467bd; }
.k-door { background: #1f77b4; } .k-collision { background: #8c564b; } .k-tackle, .k-tackled { background: #c7489a; }
.k-engage { background: #139aa8; } .k-miss { background: #888; }
ul.files { font-size: 13px; } code { font-size: 12px; }
)";

std::string esc(const std::string& s) { return xml_escape(s); }

std::string summary_html(const ReportContent& c) {
  std::string h = "<h2 id=\"summary\">Summary</h2>\n<div class=\"cards\">\n";
  for (const SummaryTable& t : c.summary) {
    h += "<div class=\"card\"><h3>" + esc(t.title) + "</h3><table>\n";
    for (const auto& [k, v] : t.rows) h += "<tr><td>" + esc(k) + "</td><td class=\"v\">" + esc(v) + "</td></tr>\n";
    h += "</table></div>\n";
  }
  return h + "</div>\n";
}

std::string figures_html(const std::vector<Figure>& figures, const char* id, const char* heading) {
  std::string h;
  for (const Figure& f : figures)
    h += "<figure><img src=\"" + esc(f.path) + "\" alt=\"" + esc(f.caption) + "\"><figcaption>" + esc(f.caption) +
         "</figcaption></figure>\n";
  return h.empty() ? h : "<h2 id=\"" + std::string(id) + "\">" + heading + "</h2>\n" + h;
}

std::string plots_html(const ReportContent& c) {
  std::string h = "<h2 id=\"plots\">Over time</h2>\n";
  h += svg_timeline(c.events, c.t_end_s, "plot-timeline");
  for (const Plot& p : c.plots) h += svg_plot(p, c.t_end_s);
  return h;
}

std::string time_text(double t) {
  char s[32];
  std::snprintf(s, sizeof s, "%.2f s", t);
  return s;
}

std::string events_html(const ReportContent& c) {
  std::string rows;
  int shown = 0, left_out = 0;
  for (const Event& e : c.events) {
    if (e.kind == kStateEvent) continue;
    if (shown >= kMaxTableEvents) {
      ++left_out;
      continue;
    }
    ++shown;
    rows += "<tr><td class=\"t\">" + time_text(e.time_s) + "</td><td><span class=\"badge k-" + esc(e.kind) + "\">" +
            esc(e.kind) + "</span></td><td>" + esc(e.text) + "</td><td>";
    if (!e.thumb.empty())
      rows += "<img src=\"" + esc(e.thumb) + "\" alt=\"camera frame " + std::to_string(e.frame) + "\">";
    rows += "</td></tr>\n";
  }
  std::string h = "<h2 id=\"events\">Events</h2>\n";
  if (shown == 0) return h + "<p>No events besides state changes.</p>\n";
  h += "<table class=\"events\"><tr><th>time</th><th>kind</th><th>what happened</th><th>camera</th></tr>\n" + rows +
       "</table>\n";
  if (left_out > 0) h += "<p>" + std::to_string(left_out) + " more events are in events.jsonl.</p>\n";
  return h;
}

std::string files_html(const ReportContent& c) {
  if (c.files.empty()) return {};
  std::string h = "<h2 id=\"files\">Files</h2>\n<ul class=\"files\">\n";
  for (const FileLink& f : c.files)
    h += "<li><a href=\"" + esc(f.path) + "\"><code>" + esc(f.path) + "</code></a>: " + esc(f.what) + "</li>\n";
  return h + "</ul>\n";
}

}  // namespace

std::string render_report_html(const ReportContent& c) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + esc(c.title) +
                  "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<main>\n";
  h += "<h1>" + esc(c.title) + "</h1>\n<p class=\"verdict\">" + esc(c.verdict) + "</p>\n";
  h += summary_html(c) + figures_html(c.figures, "map", "Map") + plots_html(c) + events_html(c) +
       figures_html(c.camera, "camera", "Camera") + files_html(c);
  return h + "</main>\n</body>\n</html>\n";
}

}  // namespace robocop::report
