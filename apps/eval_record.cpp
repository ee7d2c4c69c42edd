#include "apps/eval_record.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <numeric>

#include "apps/eval_runner.h"
#include "common/errors.h"
#include "config/atomic_file.h"
#include "eval/worker_pool.h"
#include "report/record_files.h"
#include "report/svg_plot.h"

namespace robocop::cli {

namespace {

constexpr int kWorstFramePngs = 0;  // a sweep's recordings keep the video and thumbnails, not raw PNGs

std::string run_folder(int index) { return "run-" + std::to_string(index); }

std::string index_html(const std::vector<eval::RunRow>& rows, const std::vector<std::size_t>& worst) {
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>robocop eval: worst runs</title>\n"
      "<style>body{font-family:\"DejaVu Sans\",Arial,sans-serif;margin:24px;} table{border-collapse:collapse;}"
      "td,th{border:1px solid #ccd;padding:4px 10px;text-align:right;} th{background:#e8eaf0;}</style>\n"
      "</head>\n<body>\n<h1>The sweep's worst runs by score</h1>\n<table>\n<tr><th>rank</th><th>run</th><th>score</th>"
      "<th>criminals</th><th>hostages harmed</th><th>collisions</th><th>darkness</th><th>ended</th><th>report</th></tr>\n";
  for (std::size_t r = 0; r < worst.size(); ++r) {
    const eval::RunRow& row = rows[worst[r]];
    char dark[16];
    std::snprintf(dark, sizeof dark, "%.3f", row.darkness);
    const std::string link = run_folder(row.index) + "/report.html";
    h += "<tr><td>" + std::to_string(r + 1) + "</td><td>" + std::to_string(row.index) + "</td><td>" +
         std::to_string(row.score) + "</td><td>" + std::to_string(row.criminals_neutralised) + " / " +
         std::to_string(row.criminals_total) + "</td><td>" + std::to_string(row.hostages_harmed) + "</td><td>" +
         std::to_string(row.collisions) + "</td><td>" + dark + "</td><td>" + report::xml_escape(row.end_reason) +
         "</td><td><a href=\"" + link + "\">" + link + "</a></td></tr>\n";
  }
  return h + "</table>\n</body>\n</html>\n";
}

}  // namespace

std::vector<std::size_t> worst_runs(const std::vector<eval::RunRow>& rows, int k) {
  std::vector<std::size_t> order(rows.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return rows[a].score != rows[b].score ? rows[a].score < rows[b].score : rows[a].index < rows[b].index;
  });
  order.resize(std::min<std::size_t>(order.size(), static_cast<std::size_t>(std::max(k, 0))));
  return order;
}

void check_record_worst(const std::string& dir, int k, std::size_t runs) {
  if (dir.empty() && k == 0) return;
  if (dir.empty()) throw InputError("--record-worst: needs --record DIR (the folder for the recorded runs)");
  if (k == 0) throw InputError("--record: needs --record-worst K (how many of the worst runs to record)");
  if (k < 1 || static_cast<std::size_t>(k) > runs)
    throw InputError("--record-worst " + std::to_string(k) + ": expected 1.." + std::to_string(runs) +
                     " (the runs in this sweep or shard)");
  report::check_record_folder(dir, "--record");
}

void record_worst_runs(const eval::SweepSpec& sweep, const std::vector<eval::RunRow>& rows, int k,
                       const std::string& dir, int jobs) {
  const std::vector<std::size_t> worst = worst_runs(rows, k);
  std::vector<int> differs(worst.size(), 0);
  eval::run_indexed(worst.size(), jobs, [&](std::size_t i) {
    const eval::RunRow& row = rows[worst[i]];
    const eval::RunSpec spec = eval::run_spec(sweep, row.index);
    SessionOptions session;
    session.record_dir = (std::filesystem::path(dir) / run_folder(row.index)).string();
    session.frame_png_every = kWorstFramePngs;
    differs[i] = eval::make_run_row(spec, record_eval_run(spec, session)) == row ? 0 : 1;
  });
  config::write_file_atomically((std::filesystem::path(dir) / "index.html").string(), index_html(rows, worst));
  for (std::size_t i = 0; i < worst.size(); ++i) {
    const eval::RunRow& row = rows[worst[i]];
    std::fprintf(stderr, "eval: recorded run %d (score %d) in %s/%s/report.html\n", row.index, row.score, dir.c_str(),
                 run_folder(row.index).c_str());
    if (differs[i])
      std::fprintf(stderr, "robocop: warning: the recorded run %d ended unlike the sweep's row\n", row.index);
  }
  std::fprintf(stderr, "eval: worst runs listed in %s/index.html\n", dir.c_str());
}

}  // namespace robocop::cli
