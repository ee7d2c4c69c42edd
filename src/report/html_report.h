// report.html: one page a person opens in any browser, with nothing to fetch.
//
// Sections, in order: the title and a one-line verdict; the summary tables
// (arena, robot, result, score breakdown: whatever the caller lists); the
// figures (the top-down map: images beside the report, by relative path);
// the mission timeline and the plots (inline SVG, svg_plot.h); the event
// table (time, kind, text, and a thumbnail of the camera frame of that
// moment where there is one; state changes are in the timeline and the
// event log, not the table); the camera figures (the contact sheet); and
// links to the record folder's other files (logs, video). The style sheet is inline; there is no script; every
// text is escaped. Paths are relative to the report's folder.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "report/series.h"

namespace robocop::report {

struct SummaryTable {
  std::string title;                                      // "Result", "Score", ...
  std::vector<std::pair<std::string, std::string>> rows;  // label, value
};

struct Figure {
  std::string path;     // relative to the report, e.g. "map.png"
  std::string caption;
};

struct FileLink {
  std::string path;     // relative, e.g. "ticks.jsonl"
  std::string what;     // "one JSON object per physics tick"
};

struct ReportContent {
  std::string title;    // "robocop sim: built-in default arena"
  std::string verdict;  // "finished in 127.6 s, score 1234"
  std::vector<SummaryTable> summary;
  std::vector<Figure> figures;         // after the summary (the map)
  std::vector<Plot> plots;
  double t_end_s = 0.0;  // the plots' time axis: 0..t_end_s
  std::vector<Event> events;
  std::vector<Figure> camera;          // after the events (the contact sheet)
  std::vector<FileLink> files;
};

inline constexpr int kMaxTableEvents = 400;  // rows of the event table (a page that still scrolls smoothly)

std::string render_report_html(const ReportContent& content);

}  // namespace robocop::report
