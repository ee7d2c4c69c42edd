// `robocop eval`: evaluation at scale — N seeded arenas over a darkness range,
// run on all cores, aggregated overall and by darkness bin; shards of a sweep
// can run on different machines and be merged (docs/eval.md).
#include <signal.h>

#include <csignal>
#include <cstdlib>

#include <algorithm>
#include <atomic>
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

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/controller_factory.h"
#include "apps/eval_record.h"
#include "apps/eval_runner.h"
#include "apps/output_paths.h"
#include "common/errors.h"
#include "eval/merge.h"
#include "eval/progress.h"
#include "eval/report_table.h"
#include "eval/sweep_report.h"
#include "eval/sweep_runner.h"
#include "config/atomic_file.h"

namespace robocop::cli {

namespace {

// 128 + SIGINT, as shells report a command stopped by Ctrl-C.
constexpr int kExitInterrupted = 130;

struct EvalArgs {
  int arenas = 0;
  std::uint64_t seed = 0;
  std::string darkness = "0:1";
  std::string variety = "classic";
  std::optional<int> jobs;  // default: one per core
  std::string shard;
  std::string controller = "mission";
  control::MissionSettings mission;
  int rooms = 4;
  bool json = false;
  bool timing = false;
  std::string out;
  int bins = eval::kDefaultDarknessBins;
  std::string progress = "auto";
  std::vector<std::string> merge;
  std::string resume;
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

// The report to `out` (if any, atomically) and to stdout as JSON or a table.
void emit(const EvalArgs& a, const eval::SweepReport& report, const std::string& out) {
  const std::string json = eval::report_to_json(report, a.bins).dump(2) + "\n";
  if (!out.empty()) config::write_file_atomically(out, json);
  const std::string text = a.json ? json : eval::format_table(report, a.bins);
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fflush(stdout);
}

eval::SweepReport read_report(const std::string& path, const char* flag) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(std::string(flag) + ": cannot read " + path);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  try {
    return eval::report_from_text(bytes.str(), path);
  } catch (const InputError& e) {
    throw InputError(std::string(flag) + ": " + e.what());
  }
}

int run_merge(const EvalArgs& a) {
  std::vector<eval::MergeInput> inputs;
  for (const auto& path : a.merge) inputs.push_back({path, read_report(path, "--merge")});
  std::vector<std::string> warnings;
  const eval::SweepReport report = eval::merge_reports(inputs, a.allow_missing, warnings);
  for (const auto& w : warnings) std::fprintf(stderr, "robocop: warning: %s\n", w.c_str());
  emit(a, report, a.out);
  return 0;
}

// SIGINT/SIGTERM during a sweep: no new run starts, the running ones finish,
// and the finished runs are written as a partial shard (`--resume` completes
// it). The handler is one-shot (SA_RESETHAND): a second signal kills at once.
std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted.store(true); }

class InterruptGuard {
public:
  InterruptGuard() {
    struct sigaction sa {};
    sa.sa_handler = on_interrupt;
    sa.sa_flags = SA_RESETHAND;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~InterruptGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

private:
  struct sigaction old_int_ {}, old_term_ {};
};

// For tests: ROBOCOP_TEST_INTERRUPT_AFTER=N raises SIGINT once N runs have
// finished, so that an interruption lands at a known point (tests/unit/eval).
std::size_t interrupt_after() {
  const char* v = std::getenv("ROBOCOP_TEST_INTERRUPT_AFTER");
  return v ? static_cast<std::size_t>(std::strtoull(v, nullptr, 10)) : 0;
}

int jobs_of(const EvalArgs& a) {
  if (a.jobs && *a.jobs < 1) throw InputError("--jobs: expected at least 1 worker, got " + std::to_string(*a.jobs));
  return a.jobs ? *a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// Runs `indices` of the report's sweep into it (beside the rows it has) and
// emits it; an interruption leaves it partial. Returns the exit code.
int run_into(const EvalArgs& a, eval::SweepReport report, const std::vector<int>& indices, const std::string& out) {
  const int jobs = jobs_of(a);
  check_eval_controller(report.sweep.controller);
  cv::setNumThreads(1);  // the workers are the parallelism; no nested OpenCV threads
  eval::Progress progress(stderr, progress_mode(a.progress), indices.size());
  const auto start = std::chrono::steady_clock::now();
  eval::SweepRun run;
  {
    const InterruptGuard guard;
    const std::size_t raise_at = interrupt_after();
    run = eval::run_sweep_indices(
        report.sweep, indices, jobs, run_eval_arena,
        [&](std::size_t done, std::size_t) {
          progress.update(done);
          if (done == raise_at) std::raise(SIGINT);
        },
        &g_interrupted);
  }
  eval::Throughput measured;
  measured.runs = static_cast<long long>(run.rows.size());
  measured.workers = std::min<int>(jobs, static_cast<int>(std::max<std::size_t>(indices.size(), 1)));
  measured.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const eval::RunRow& row : run.rows) measured.sim_s += row.sim_time_s;
  report.runs.insert(report.runs.end(), run.rows.begin(), run.rows.end());
  std::sort(report.runs.begin(), report.runs.end(), [](const auto& x, const auto& y) { return x.index < y.index; });
  report.partial = run.interrupted;
  // A resumed file's figures grow by this invocation's; a file without them gets them only with --timing.
  if (report.throughput && !run.rows.empty()) report.throughput->add(measured);
  else if (!report.throughput && a.timing) report.throughput = measured;
  if (a.progress != "off") std::fprintf(stderr, "eval: %s\n", eval::describe(measured).c_str());
  emit(a, report, out);
  if (!run.interrupted && a.record_worst > 0)
    record_worst_runs(report.sweep, report.runs, a.record_worst, a.record_dir, jobs);
  if (!run.interrupted) return 0;
  std::fprintf(stderr, "eval: interrupted with %zu of %zu runs not done; %s\n", indices.size() - run.rows.size(),
               indices.size(),
               out.empty() ? "give --out FILE to keep a partial shard that --resume completes"
                           : ("wrote the finished runs to " + out + "; complete it with: robocop eval --resume " + out).c_str());
  return kExitInterrupted;
}

int run_resume(const EvalArgs& a) {
  eval::SweepReport report = read_report(a.resume, "--resume");
  const std::string out = a.out.empty() ? a.resume : a.out;
  std::vector<int> todo;
  std::size_t have = 0;
  for (const int i : eval::shard_indices(report.sweep.arenas, report.shard)) {
    while (have < report.runs.size() && report.runs[have].index < i) ++have;
    if (have >= report.runs.size() || report.runs[have].index != i) todo.push_back(i);
  }
  if (!report.partial && todo.empty()) std::fprintf(stderr, "eval: %s is complete; nothing to resume\n", a.resume.c_str());
  return run_into(a, std::move(report), todo, out);
}

int run_eval(const EvalArgs& a) {
  if (!a.out.empty()) require_writable_target(a.out, "sweep's JSON file");
  if (!a.merge.empty()) return run_merge(a);
  if (!a.resume.empty()) return run_resume(a);
  if (a.arenas_opt->count() == 0 || a.seed_opt->count() == 0)
    throw InputError("eval: --arenas N and --seed S are required (or --merge FILES to combine shards, "
                     "or --resume FILE to complete an interrupted one)");
  eval::SweepReport report;
  report.sweep.arenas = a.arenas;
  report.sweep.seed = a.seed;
  eval::parse_darkness(a.darkness, report.sweep.darkness_lo, report.sweep.darkness_hi);
  report.sweep.rooms = a.rooms;
  report.sweep.variety = *sim::parse_variety(a.variety);  // checked by the flag
  report.sweep.controller = {a.controller, a.mission};
  eval::validate(report.sweep);
  report.shard = a.shard.empty() ? eval::Shard{} : eval::parse_shard(a.shard);
  const std::vector<int> indices = eval::shard_indices(report.sweep.arenas, report.shard);
  check_record_worst(a.record_dir, a.record_worst, indices.size());
  return run_into(a, std::move(report), indices, a.out);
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
      "Ctrl-C or SIGTERM stops a sweep: the runs in progress finish, the finished ones are written to\n"
      "--out marked partial (exit code 130), and `robocop eval --resume FILE` completes them; a second\n"
      "Ctrl-C stops at once.\n"
      "See docs/eval.md.");
  a->arenas_opt = cmd->add_option("--arenas", a->arenas, "Number of arenas N in the sweep (runs 0..N-1)");
  a->seed_opt = cmd->add_option("--seed", a->seed, "Sweep seed S: every run's arena and darkness derive from (S, i)")->check(u64_decimal());
  auto* darkness = cmd->add_option("--darkness", a->darkness,
                                   "LO:HI, darkness drawn uniformly in [LO, HI], 0 <= LO <= HI <= 1 (1: pitch dark)")
                       ->capture_default_str();
  auto* jobs = cmd->add_option("--jobs,-j", a->jobs, "Worker threads (default: one per core)");
  auto* shard = cmd->add_option("--shard", a->shard, "I/K: run only the runs i with i % K == I (0 <= I < K)");
  auto* controller = cmd->add_option("--controller", a->controller, controllers_help("Who drives the robot."))
                         ->capture_default_str();
  const MissionOptions mission = add_mission_options(*cmd, a->mission);
  auto* rooms = cmd->add_option("--rooms", a->rooms, "Rooms per generated arena, 1..8")->capture_default_str();
  auto* variety = cmd->add_option("--variety", a->variety,
                                  "Arenas' look: classic (one paint, matte, raw frames) or wide (paints from wide "
                                  "bands, glossy cylinders, MJPEG, auto exposure; robocop arena --help)")
                      ->check(CLI::IsMember({"classic", "wide"}))
                      ->capture_default_str();
  cmd->add_flag("--json", a->json, "Print one JSON object (sweep, shard, aggregate, by_darkness, runs)");
  auto* timing = cmd->add_flag("--timing", a->timing,
                "Add the run's wall-clock throughput (arenas/s, simulated s per wall s) to the JSON as its last key, "
                "\"throughput\"; it differs run to run, so it is off by default and --merge drops it");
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
  auto* resume = cmd->add_option("--resume", a->resume,
                                 "Complete the partial shard FILE that an interrupted sweep (Ctrl-C, SIGTERM) wrote "
                                 "with --out: runs what is missing, writes the whole shard back to FILE (or to --out)")
                     ->check(CLI::ExistingFile);
  for (CLI::Option* o : {a->arenas_opt, a->seed_opt, darkness, shard, controller, mission.line, mission.model,
                         mission.tackle, rooms, variety}) {
    merge->excludes(o);
    resume->excludes(o);
  }
  merge->excludes(jobs);
  merge->excludes(timing);
  merge->excludes(resume);
  resume->excludes(record);
  resume->excludes(worst);
  cmd->callback([a, &exit_code] { exit_code = run_eval(*a); });
}

ROBOCOP_COMMAND(add_eval_command);

}  // namespace robocop::cli
