// `robocop eval`: evaluation at scale — N seeded arenas over a darkness range,
// run on all cores, aggregated overall and by darkness bin; shards of a sweep
// can run on different machines and be merged (docs/eval.md).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>

#include "apps/commands.h"
#include "apps/controller_factory.h"
#include "apps/eval_record.h"
#include "apps/eval_runner.h"
#include "common/errors.h"
#include "eval/merge.h"
#include "eval/progress.h"
#include "eval/report_table.h"
#include "eval/sweep_report.h"
#include "eval/sweep_runner.h"
#include "config/atomic_file.h"

namespace robocop::cli {

namespace {

struct EvalArgs {
  int arenas = 0;
  std::uint64_t seed = 0;
  std::string darkness = "0:1";
  std::optional<int> jobs;  // default: one per core
  std::string shard;
  std::string controller = "mission";
  control::MissionSettings mission;
  int rooms = 4;
  bool json = false;
  std::string out;
  int bins = eval::kDefaultDarknessBins;
  std::string progress = "auto";
  std::vector<std::string> merge;
  bool allow_missing = false;
  std::string record_dir;
  int record_worst = 0;
  CLI::Option* arenas_opt = nullptr;
  CLI::Option* seed_opt = nullptr;
};

eval::Progress::Mode progress_mode(const std::string& m) {
  if (m == "off") return eval::Progress::Mode::Off;
  if (m == "bar") return eval::Progress::Mode::Terminal;
  if (m == "lines") return eval::Progress::Mode::Lines;
  return eval::Progress::detect(stderr);
}

void emit(const EvalArgs& a, const eval::SweepReport& report) {
  const std::string json = eval::report_to_json(report, a.bins).dump(2) + "\n";
  if (!a.out.empty()) {
    try {
      config::write_file_atomically(a.out, json);
    } catch (const std::runtime_error& e) {
      throw InputError(std::string("--out: ") + e.what());
    }
  }
  const std::string text = a.json ? json : eval::format_table(report, a.bins);
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fflush(stdout);
}

eval::SweepReport read_report(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("--merge: cannot read " + path);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(bytes.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError("--merge: " + path + ": not valid JSON (" + e.what() + ")");
  }
  return eval::report_from_json(j, path);
}

int run_merge(const EvalArgs& a) {
  std::vector<eval::MergeInput> inputs;
  for (const auto& path : a.merge) inputs.push_back({path, read_report(path)});
  std::vector<std::string> warnings;
  const eval::SweepReport report = eval::merge_reports(inputs, a.allow_missing, warnings);
  for (const auto& w : warnings) std::fprintf(stderr, "robocop: warning: %s\n", w.c_str());
  emit(a, report);
  return 0;
}

// Fails before a long sweep rather than after it.
void check_out_folder(const std::string& out) {
  if (out.empty()) return;
  const std::filesystem::path folder = std::filesystem::path(out).parent_path();
  if (!folder.empty() && !std::filesystem::is_directory(folder))
    throw InputError("--out: folder '" + folder.string() + "' does not exist (for " + out + ")");
}

int run_eval(const EvalArgs& a) {
  check_out_folder(a.out);
  if (!a.merge.empty()) return run_merge(a);
  if (a.arenas_opt->count() == 0 || a.seed_opt->count() == 0)
    throw InputError("eval: --arenas N and --seed S are required (or --merge FILES to combine shards)");
  eval::SweepSpec sweep;
  sweep.arenas = a.arenas;
  sweep.seed = a.seed;
  eval::parse_darkness(a.darkness, sweep.darkness_lo, sweep.darkness_hi);
  sweep.rooms = a.rooms;
  sweep.controller = {a.controller, a.mission};
  eval::validate(sweep);
  const eval::Shard shard = a.shard.empty() ? eval::Shard{} : eval::parse_shard(a.shard);
  if (a.jobs && *a.jobs < 1) throw InputError("--jobs: expected at least 1 worker, got " + std::to_string(*a.jobs));
  const int jobs = a.jobs ? *a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  check_eval_controller(sweep.controller);
  cv::setNumThreads(1);  // the workers are the parallelism; no nested OpenCV threads

  const auto total = eval::shard_indices(sweep.arenas, shard).size();
  check_record_worst(a.record_dir, a.record_worst, total);
  eval::Progress progress(stderr, progress_mode(a.progress), total);
  const auto start = std::chrono::steady_clock::now();
  eval::SweepReport report;
  report.sweep = sweep;
  report.shard = shard;
  report.runs = eval::run_sweep(sweep, shard, jobs, run_eval_arena,
                                [&](std::size_t done, std::size_t) { progress.update(done); });
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (a.progress != "off")
    std::fprintf(stderr, "eval: %zu runs in %.1f s wall on %d workers (%.1f runs/s)\n", total, wall_s,
                 std::min<int>(jobs, static_cast<int>(std::max<std::size_t>(total, 1))),
                 static_cast<double>(total) / std::max(wall_s, 1e-9));
  emit(a, report);
  if (a.record_worst > 0) record_worst_runs(sweep, report.runs, a.record_worst, a.record_dir, jobs);
  return 0;
}

}  // namespace

void add_eval_command(CLI::App& root, int& exit_code) {
  auto a = std::make_shared<EvalArgs>();
  auto* cmd = root.add_subcommand("eval", "Evaluate a controller over many seeded arenas, by darkness (all cores)");
  cmd->footer(
      "Run i of a sweep uses an arena seed and a darkness derived from (--seed, i) alone, so results\n"
      "do not depend on --jobs or --shard; stdout is byte-identical for the same arguments. Progress\n"
      "and wall time go to stderr. Darkness d = 1 - ambient light (1 is pitch dark); results are\n"
      "also given by darkness bin ([0,0.2), [0.2,0.4), ... [0.8,1] with the default 5 bins).\n"
      "Examples:\n"
      "  robocop eval --arenas 200 --seed 1                      # all cores, table on stdout\n"
      "  robocop eval --arenas 200 --seed 1 --darkness 0.8:1 --json\n"
      "  robocop eval --arenas 1000 --seed 1 --shard 0/4 --out s0.json   # one machine's share\n"
      "  robocop eval --merge s0.json s1.json s2.json s3.json    # = the unsharded result\n"
      "  robocop eval --arenas 50 --seed 1 --record worst/ --record-worst 3   # then open worst/index.html\n"
      "See docs/eval.md.");
  a->arenas_opt = cmd->add_option("--arenas", a->arenas, "Number of arenas N in the sweep (runs 0..N-1)");
  a->seed_opt = cmd->add_option("--seed", a->seed, "Sweep seed S: every run's arena and darkness derive from (S, i)");
  auto* darkness = cmd->add_option("--darkness", a->darkness,
                                   "LO:HI, darkness drawn uniformly in [LO, HI], 0 <= LO <= HI <= 1 (1: pitch dark)")
                       ->capture_default_str();
  auto* jobs = cmd->add_option("--jobs,-j", a->jobs, "Worker threads (default: one per core)");
  auto* shard = cmd->add_option("--shard", a->shard, "I/K: run only the runs i with i % K == I (0 <= I < K)");
  auto* controller = cmd->add_option("--controller", a->controller, controllers_help("Who drives the robot."))
                         ->capture_default_str();
  const MissionOptions mission = add_mission_options(*cmd, a->mission);
  auto* rooms = cmd->add_option("--rooms", a->rooms, "Rooms per generated arena, 1..8")->capture_default_str();
  cmd->add_flag("--json", a->json, "Print one JSON object (sweep, shard, aggregate, by_darkness, runs)");
  cmd->add_option("--out", a->out, "Also write the JSON object to this file (atomically); a shard's file is "
                                   "what --merge reads");
  cmd->add_option("--bins", a->bins, "Number of equal darkness bins over [0, 1]")
      ->check(CLI::Range(1, 20))
      ->capture_default_str();
  cmd->add_option("--progress", a->progress,
                  "Progress on stderr: auto (a bar on a terminal, a line per 10% otherwise), bar, lines, off "
                  "(off also hides the wall-time line)")
      ->check(CLI::IsMember({"auto", "bar", "lines", "off"}))
      ->capture_default_str();
  auto* merge = cmd->add_option("--merge", a->merge,
                                "Combine shard files written by --out into the whole sweep's result (checks they "
                                "are of the same sweep, do not overlap, and none is missing)")
                    ->check(CLI::ExistingFile);
  cmd->add_flag("--allow-missing", a->allow_missing, "With --merge: accept missing runs (warns, lists them)");
  auto* record = cmd->add_option("--record", a->record_dir,
                                 "With --record-worst K: record the K worst runs again into this folder, each in "
                                 "run-INDEX/ with its report.html; index.html lists them (docs/recording.md)");
  auto* worst = cmd->add_option("--record-worst", a->record_worst,
                                "How many of the sweep's worst runs by score to record (1..N; with --record)");
  merge->excludes(record);
  merge->excludes(worst);
  for (CLI::Option* o : {a->arenas_opt, a->seed_opt, darkness, jobs, shard, controller, mission.line, mission.model, mission.tackle, rooms})
    merge->excludes(o);
  cmd->callback([a, &exit_code] { exit_code = run_eval(*a); });
}

ROBOCOP_COMMAND(add_eval_command);

}  // namespace robocop::cli
