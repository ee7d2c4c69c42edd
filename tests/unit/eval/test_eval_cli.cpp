// `robocop eval` end to end: runs the built executable (ROBOCOP_EXE) with the
// oracle (no rendering, ~10 ms a run) and checks determinism across --jobs,
// shards + --merge == unsharded, aggregate == sum of the per-run records, and
// exit code 2 with a clear message for bad flags.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <vector>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace robocop::eval {
namespace {

#ifdef ROBOCOP_EXE

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

class EvalCli : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("robocop_eval_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun run(const std::string& args) { return run_env("", args); }
  // `env` ("NAME=value") is set for the command only.
  CliRun run_env(const std::string& env, const std::string& args) {
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
    const std::string cmd = env + (env.empty() ? "" : " ") + "'" + ROBOCOP_EXE + "' eval " + args + " >'" +
                            out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(cmd.c_str());
    CliRun r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read(out);
    r.err = read(err);
    return r;
  }
  std::string path(const char* name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

// A tiny sweep: oracle, 2 rooms, all darkness levels.
const std::string kSweep = "--arenas 6 --seed 11 --rooms 2 --controller oracle --progress off";

TEST_F(EvalCli, SameOutputWhateverTheJobCount) {
  const CliRun one = run(kSweep + " --jobs 1 --json");
  const CliRun two = run(kSweep + " --jobs 2 --json");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
  const CliRun t1 = run(kSweep + " --jobs 1");
  const CliRun t2 = run(kSweep + " --jobs 2");
  EXPECT_EQ(t1.out, t2.out);
  EXPECT_NE(t1.out.find("controller: oracle"), std::string::npos) << t1.out;
  EXPECT_NE(t1.out.find("0.8-1.0"), std::string::npos) << t1.out;
}

TEST_F(EvalCli, ShardsMergedEqualTheUnshardedRun) {
  const CliRun whole = run(kSweep + " --jobs 2 --json");
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const CliRun s0 = run(kSweep + " --shard 0/2 --out '" + path("s0.json") + "'");
  const CliRun s1 = run(kSweep + " --shard 1/2 --jobs 1 --out '" + path("s1.json") + "'");
  ASSERT_EQ(s0.exit_code, 0) << s0.err;
  ASSERT_EQ(s1.exit_code, 0) << s1.err;
  EXPECT_NE(s0.out.find("shard 0/2: 3 of the sweep's runs"), std::string::npos) << s0.out;
  // Order of the files does not matter.
  const CliRun merged = run("--merge '" + path("s1.json") + "' '" + path("s0.json") + "' --json");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(merged.out, whole.out);
  const CliRun merged_table = run("--merge '" + path("s0.json") + "' '" + path("s1.json") + "'");
  EXPECT_EQ(merged_table.out, run(kSweep).out);
  // --out of the unsharded run holds the same JSON as its stdout.
  ASSERT_EQ(run(kSweep + " --out '" + path("all.json") + "'").exit_code, 0);
  EXPECT_EQ(read(path("all.json")), whole.out);
}

TEST_F(EvalCli, MergeRefusesMissingOverlappingAndForeignShards) {
  ASSERT_EQ(run(kSweep + " --shard 0/2 --out '" + path("s0.json") + "'").exit_code, 0);
  ASSERT_EQ(run("--arenas 6 --seed 12 --rooms 2 --controller oracle --progress off --shard 1/2 --out '" +
                path("other.json") + "'").exit_code, 0);
  CliRun r = run("--merge '" + path("s0.json") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing 3 of 6 runs (indices 1, 3, 5)"), std::string::npos) << r.err;
  r = run("--merge '" + path("s0.json") + "' --allow-missing --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: missing 3 of 6 runs"), std::string::npos) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["missing"], nlohmann::json::parse("[1,3,5]"));
  r = run("--merge '" + path("s0.json") + "' '" + path("s0.json") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("overlapping shards"), std::string::npos) << r.err;
  r = run("--merge '" + path("s0.json") + "' '" + path("other.json") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("different sweep"), std::string::npos) << r.err;
  std::ofstream(path("junk.json")) << "{not json";
  r = run("--merge '" + path("junk.json") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("junk.json: not valid JSON"), std::string::npos) << r.err;
  r = run("--merge '" + path("s0.json") + "' --seed 3");
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST_F(EvalCli, AggregateIsTheSumOfThePerRunRecords) {
  const CliRun r = run("--arenas 4 --seed 5 --rooms 2 --controller oracle --progress off --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& runs = j["runs"];
  ASSERT_EQ(runs.size(), 4u);
  long long sums[7] = {};
  const char* fields[7] = {"criminals_total", "criminals_neutralised", "hostages_total", "hostages_harmed",
                           "shots_fired",     "collisions",            "score"};
  int finished = 0;
  std::vector<double> times;
  for (const auto& run_record : runs) {
    for (int f = 0; f < 7; ++f) sums[f] += run_record[fields[f]].get<long long>();
    finished += run_record["finished"].get<bool>() ? 1 : 0;
    times.push_back(run_record["sim_time_s"].get<double>());
    // Each record's darkness is in range and its bin counts it.
    EXPECT_GE(run_record["darkness"].get<double>(), 0.0);
    EXPECT_LE(run_record["darkness"].get<double>(), 1.0);
  }
  const auto& a = j["aggregate"];
  EXPECT_EQ(a["runs"], 4);
  EXPECT_EQ(a["finished"], finished);
  for (int f = 0; f < 6; ++f) EXPECT_EQ(a[fields[f]].get<long long>(), sums[f]) << fields[f];
  EXPECT_EQ(a["score_total"].get<long long>(), sums[6]);
  std::sort(times.begin(), times.end());
  EXPECT_EQ(a["median_sim_time_s"].get<double>(), times[1]);  // nearest rank ceil(0.5*4) = 2
  EXPECT_EQ(a["p90_sim_time_s"].get<double>(), times[3]);     // ceil(0.9*4) = 4
  // The bins add up to the whole.
  long long bin_runs = 0, bin_crim = 0, bin_shots = 0;
  for (const auto& b : j["by_darkness"]) {
    bin_runs += b["runs"].get<long long>();
    bin_crim += b["criminals_total"].get<long long>();
    bin_shots += b["shots_fired"].get<long long>();
  }
  EXPECT_EQ(bin_runs, 4);
  EXPECT_EQ(bin_crim, sums[0]);
  EXPECT_EQ(bin_shots, sums[4]);
  // The sweep parameters are recorded.
  EXPECT_EQ(j["sweep"]["arenas"], 4);
  EXPECT_EQ(j["sweep"]["seed"], 5);
  EXPECT_EQ(j["sweep"]["controller"]["name"], "oracle");
}

TEST_F(EvalCli, BadFlagsExitTwoWithAClearMessage) {
  const struct {
    const char* args;
    const char* message;
  } cases[] = {
      {"--arenas 0 --seed 1", "--arenas: expected 1 to 100000 arenas, got 0"},
      {"--arenas 2147483647 --seed 1", "--arenas: expected 1 to 100000 arenas, got 2147483647"},
      {"--arenas 5 --seed 1 --shard 0/1000000000", "--shard: expected K at most 100000"},
      {"--arenas 5 --seed 1 --darkness 0x1:1", "--darkness: expected LO:HI"},
      {"--arenas 5 --seed 1 --darkness nan:1", "--darkness: expected LO:HI"},
      {"--arenas 5 --seed 1 --out /proc/robocop-eval.json", "cannot write in the folder /proc"},
      {"--arenas -3 --seed 1", "--arenas"},
      {"--arenas 5 --seed 1 --darkness 0.8:0.2", "--darkness: expected 0 <= LO <= HI <= 1"},
      {"--arenas 5 --seed 1 --darkness 2:3", "--darkness: expected 0 <= LO <= HI <= 1"},
      {"--arenas 5 --seed 1 --darkness dark", "--darkness: expected LO:HI"},
      {"--arenas 5 --seed 1 --shard 3/2", "--shard: expected 0 <= I < K"},
      {"--arenas 5 --seed 1 --shard x", "--shard: expected I/K"},
      {"--arenas 5 --seed 1 --rooms 0", "--rooms: expected 1..8"},
      {"--arenas 5 --seed 1 --jobs -1", "--jobs"},
      {"--arenas 5 --seed 1 --controller nobody", "unknown controller 'nobody'"},
      {"--arenas 5 --seed 1 --line laser", "--line"},
      {"--seed 1", "--arenas N and --seed S are required"},
      {"--arenas 5", "--arenas N and --seed S are required"},
      {"--arenas 5 --seed 1 --jobs 0", "--jobs: expected at least 1 worker, got 0"},
      {"--arenas 5 --seed 1 --out /nonexistent-robocop-dir/x.json", "the folder /nonexistent-robocop-dir does not exist"},
  };
  for (const auto& c : cases) {
    const CliRun r = run(std::string(c.args) + " --progress off");
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args << ": " << r.out;
  }
}

TEST_F(EvalCli, AnInterruptedSweepKeepsItsRunsAndResumeCompletesIt) {
  // SIGINT after 20 of 40 runs (raised by the sweep itself at that point, so
  // the test does not race the machine): exit 130, a partial shard on disk.
  const std::string sweep = "--arenas 40 --seed 5 --rooms 2 --controller oracle --progress off";
  const CliRun cut = run_env("ROBOCOP_TEST_INTERRUPT_AFTER=20", sweep + " --jobs 2 --out '" + path("p.json") + "'");
  EXPECT_EQ(cut.exit_code, 130) << cut.err;
  EXPECT_NE(cut.err.find("complete it with: robocop eval --resume"), std::string::npos) << cut.err;
  const auto partial = nlohmann::json::parse(read(path("p.json")));
  EXPECT_TRUE(partial.value("partial", false));
  EXPECT_GE(partial["runs"].size(), 20u);  // the running ones finish too (2 workers: at most 21)
  EXPECT_LE(partial["runs"].size(), 21u);
  // --resume runs the rest; the merge equals the uninterrupted sweep byte for byte.
  const CliRun resumed = run("--resume '" + path("p.json") + "' --progress off");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_FALSE(nlohmann::json::parse(read(path("p.json"))).contains("partial"));
  const CliRun whole = run(sweep + " --jobs 1 --json");
  const CliRun merged = run("--merge '" + path("p.json") + "' --json");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(merged.out, whole.out);
  // Resuming a complete file runs nothing and changes nothing.
  const std::string before = read(path("p.json"));
  EXPECT_EQ(run("--resume '" + path("p.json") + "' --progress off").exit_code, 0);
  EXPECT_EQ(read(path("p.json")), before);
}

TEST_F(EvalCli, ARealSigintDuringAMissionSweepWritesAPartialShard) {
  const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
  const std::string cmd = std::string("'") + ROBOCOP_EXE + "' eval --arenas 12 --seed 2 --rooms 1 --jobs 1 " +
                          "--progress lines --out '" + path("m.json") + "' >'" + out.string() + "' 2>'" +
                          err.string() + "' & pid=$!; " +
                          "for i in $(seq 1200); do grep -q '/12 runs' '" + err.string() +
                          "' 2>/dev/null && break; sleep 0.1; done; " +
                          "kill -INT $pid; wait $pid";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 130) << read(err);
  const auto j = nlohmann::json::parse(read(path("m.json")));
  EXPECT_TRUE(j.value("partial", false));
  EXPECT_GE(j["runs"].size(), 1u);
  EXPECT_LT(j["runs"].size(), 12u);
}

TEST_F(EvalCli, MergeRefusesRowsRobocopCouldNotHaveWritten) {
  ASSERT_EQ(run(kSweep + " --out '" + path("good.json") + "'").exit_code, 0);
  const auto good = nlohmann::json::parse(read(path("good.json")));
  const struct {
    const char* field;
    nlohmann::json value;
    const char* message;
  } edits[] = {
      {"criminals_neutralised", 105, "criminals_neutralised: 105 is more than criminals_total"},
      {"end_reason", "bogus", "end_reason: 'bogus', expected finished, time limit or controller halted"},
      {"sim_time_s", -1.0, "sim_time_s: -1"},
      {"score", 3000000000LL, "score: expected an integer in [-1000000000, 1000000000]"},
      {"score", 1, "score: 1, expected "},
      {"collisions", -2, "collisions: expected 0..2000000000, got -2"},
  };
  for (const auto& e : edits) {
    auto bad = good;
    bad["runs"][2][e.field] = e.value;
    std::ofstream(path("bad.json")) << bad.dump(2);
    const CliRun r = run("--merge '" + path("bad.json") + "'");
    EXPECT_EQ(r.exit_code, 2) << e.field << ": " << r.err;
    EXPECT_NE(r.err.find("bad.json: runs[2]."), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(e.message), std::string::npos) << e.field << ": " << r.err;
  }
}

TEST_F(EvalCli, ARunReplaysAloneWithRobocopSim) {
  // docs/eval.md: run i is `robocop sim --seed <arena_seed> --ambient <ambient>` (4 rooms).
  const CliRun r = run("--arenas 2 --seed 21 --controller oracle --progress off --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rec = nlohmann::json::parse(r.out)["runs"][1];
  EXPECT_EQ(rec["ambient"].get<double>(), 1.0 - rec["darkness"].get<double>());
  const fs::path out = dir_ / "sim.json";
  const std::string cmd = std::string("'") + ROBOCOP_EXE + "' sim --controller oracle --json --seed " +
                          std::to_string(rec["arena_seed"].get<std::uint64_t>()) + " --ambient " +
                          rec["ambient"].dump() + " >'" + out.string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto sim = nlohmann::json::parse(read(out));
  for (const char* f : {"criminals_total", "criminals_neutralised", "hostages_total", "hostages_harmed",
                        "shots_fired", "collisions", "finished", "sim_time_s", "end_reason", "score"})
    EXPECT_EQ(sim[f], rec[f]) << f;
}

TEST_F(EvalCli, ProgressGoesToStderrOnly) {
  const CliRun r = run("--arenas 10 --seed 2 --rooms 1 --controller oracle --progress lines");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("eval: 100% (10/10 runs"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("runs in"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("eval:"), std::string::npos) << r.out;
}

TEST_F(EvalCli, TimingAddsThroughputLastAndMergeDropsIt) {
  const CliRun whole = run(kSweep + " --jobs 2 --json");
  const CliRun timed = run(kSweep + " --jobs 2 --json --timing");
  ASSERT_EQ(timed.exit_code, 0) << timed.err;
  const auto j = nlohmann::ordered_json::parse(timed.out);
  ASSERT_TRUE(j.contains("throughput")) << timed.out;
  std::string last;
  for (const auto& item : j.items()) last = item.key();
  EXPECT_EQ(last, "throughput");
  const auto& t = j["throughput"];
  EXPECT_EQ(t["runs"], 6);
  EXPECT_EQ(t["workers"], 2);
  double sim_s = 0.0;
  for (const auto& row : j["runs"]) sim_s += row["sim_time_s"].get<double>();
  EXPECT_NEAR(t["sim_s"].get<double>(), sim_s, 1e-9 * sim_s);
  EXPECT_GT(t["wall_s"].get<double>(), 0.0);
  EXPECT_NEAR(t["arenas_per_s"].get<double>(), 6.0 / t["wall_s"].get<double>(), 1e-9 * t["arenas_per_s"].get<double>());
  // Everything before it is the untimed run's bytes.
  auto untimed = j;
  untimed.erase("throughput");
  EXPECT_EQ(untimed.dump(2) + "\n", whole.out);
  // Shards written with --timing merge to the untimed whole, byte for byte.
  ASSERT_EQ(run(kSweep + " --shard 0/2 --timing --out '" + path("s0.json") + "'").exit_code, 0);
  ASSERT_EQ(run(kSweep + " --shard 1/2 --timing --out '" + path("s1.json") + "'").exit_code, 0);
  EXPECT_EQ(run("--merge '" + path("s0.json") + "' '" + path("s1.json") + "' --json").out, whole.out);
  // A throughput that robocop could not have written is refused, naming the field.
  auto bad = nlohmann::json::parse(read(path("s0.json")));
  bad["throughput"]["wall_s"] = -1;
  std::ofstream(path("bad.json")) << bad.dump(2);
  const CliRun r = run("--merge '" + path("bad.json") + "' '" + path("s1.json") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.json: throughput.wall_s: expected a non-negative number"), std::string::npos) << r.err;
  EXPECT_EQ(run("--merge '" + path("s0.json") + "' --timing").exit_code, 2);
}

TEST_F(EvalCli, HelpExplainsTheCommand) {
  const CliRun r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* s : {"--arenas", "--darkness", "--shard", "--merge", "--jobs", "--json", "docs/eval.md"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

#endif  // ROBOCOP_EXE

}  // namespace
}  // namespace robocop::eval
