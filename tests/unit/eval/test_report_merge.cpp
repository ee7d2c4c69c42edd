// Report JSON round trip and the merge's refusals.
#include <gtest/gtest.h>

#include "common/errors.h"
#include "eval/merge.h"
#include "eval/sweep_report.h"
#include "sim/scoring.h"

namespace robocop::eval {
namespace {

// Rows consistent with the sweep's derivation (as a real run would give).
SweepReport make_report(const SweepSpec& s, const Shard& shard) {
  SweepReport r{s, shard, {}, {}};
  for (int i : shard_indices(s.arenas, shard)) {
    const RunSpec spec = run_spec(s, i);
    RunRow row;
    row.index = i;
    row.arena_seed = spec.arena_seed;
    row.noise_seed = spec.noise_seed;
    row.darkness = spec.darkness;
    row.finished = i % 3 != 0;
    row.criminals_total = 5;  // 4 rooms: 4 to 16 of each kind
    row.criminals_neutralised = 2 + i % 2;
    row.hostages_total = 4;
    row.hostages_harmed = i == 4 ? 1 : 0;
    row.shots_fired = 4;
    row.collisions = i % 2;
    row.rooms_completed = 4;
    row.rooms_total = 4;
    row.sim_time_s = 30.0 + spec.darkness * 7.123456789;
    row.end_reason = row.finished ? "finished" : "time limit";
    sim::Outcome o{row.criminals_total, row.criminals_neutralised, row.hostages_total, row.hostages_harmed,
                   row.collisions, row.finished, row.sim_time_s};
    row.score = sim::score_run(sim::Rules{}, o).total();  // what the rules give: the reader checks it
    r.runs.push_back(row);
  }
  return r;
}

SweepSpec sweep(int n = 8) {
  SweepSpec s;
  s.arenas = n;
  s.seed = 77;
  s.darkness_lo = 0.1;
  s.darkness_hi = 0.9;
  return s;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(Report, JsonRoundTripIsExact) {
  const SweepReport r = make_report(sweep(), {1, 3});
  const std::string text = report_to_json(r).dump(2);
  const SweepReport back = report_from_json(nlohmann::json::parse(text), "x.json");
  EXPECT_EQ(back.sweep, r.sweep);
  EXPECT_EQ(back.shard, r.shard);
  EXPECT_EQ(back.runs, r.runs);  // doubles bit for bit
  EXPECT_EQ(report_to_json(back).dump(2), text);
}

TEST(Report, JsonHasTheDocumentedParts) {
  const auto j = report_to_json(make_report(sweep(), {}));
  for (const char* key : {"format", "sweep", "shard", "aggregate", "by_darkness", "runs"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_FALSE(j.contains("missing"));
  EXPECT_EQ(j["by_darkness"].size(), 5u);
  EXPECT_EQ(j["runs"].size(), 8u);
  EXPECT_EQ(j["aggregate"]["runs"], 8);
}

TEST(Report, BadFilesNameFileAndField) {
  auto j = nlohmann::json::parse(report_to_json(make_report(sweep(), {})).dump());
  auto bad = j;
  bad["runs"][2]["darkness"] = "dark";
  EXPECT_NE(message_of([&] { report_from_json(bad, "a.json"); }).find("a.json: runs[2].darkness: expected a number"),
            std::string::npos);
  bad = j;
  bad["format"] = "something-else";
  EXPECT_NE(message_of([&] { report_from_json(bad, "a.json"); }).find("format"), std::string::npos);
  bad = j;
  bad["sweep"].erase("seed");
  EXPECT_NE(message_of([&] { report_from_json(bad, "a.json"); }).find("sweep.seed: missing"), std::string::npos);
  bad = j;
  bad["shard"] = {{"index", 1}, {"count", 2}};  // run 0 is not in shard 1/2
  EXPECT_NE(message_of([&] { report_from_json(bad, "a.json"); }).find("does not belong to shard 1/2"),
            std::string::npos);
  bad = j;
  std::swap(bad["runs"][0], bad["runs"][1]);
  EXPECT_NE(message_of([&] { report_from_json(bad, "a.json"); }).find("ascending"), std::string::npos);
}

TEST(Merge, ShardsOfAnySplitEqualTheWhole) {
  const SweepReport whole = make_report(sweep(), {});
  std::vector<std::string> warnings;
  const SweepReport m = merge_reports(
      {{"a", make_report(sweep(), {0, 2})}, {"b", make_report(sweep(), {1, 4})}, {"c", make_report(sweep(), {3, 4})}},
      false, warnings);
  EXPECT_EQ(report_to_json(m).dump(), report_to_json(whole).dump());
  EXPECT_TRUE(warnings.empty());
}

TEST(Merge, RefusesDifferentSweeps) {
  SweepSpec other = sweep();
  other.seed = 78;
  std::vector<std::string> w;
  const auto msg = message_of([&] {
    merge_reports({{"a.json", make_report(sweep(), {0, 2})}, {"b.json", make_report(other, {1, 2})}}, false, w);
  });
  EXPECT_NE(msg.find("b.json is from a different sweep than a.json (seed 77 vs 78)"), std::string::npos) << msg;
  other = sweep();
  other.controller.mission.tackle = true;
  EXPECT_NE(message_of([&] {
              merge_reports({{"a", make_report(sweep(), {0, 2})}, {"b", make_report(other, {1, 2})}}, false, w);
            }).find("tackle"),
            std::string::npos);
  other = sweep(9);
  EXPECT_NE(message_of([&] {
              merge_reports({{"a", make_report(sweep(), {0, 2})}, {"b", make_report(other, {1, 2})}}, false, w);
            }).find("arenas 8 vs 9"),
            std::string::npos);
}

TEST(Merge, RefusesOverlap) {
  std::vector<std::string> w;
  const auto msg = message_of([&] {
    merge_reports({{"a.json", make_report(sweep(), {0, 2})}, {"b.json", make_report(sweep(), {0, 4})}}, false, w);
  });
  EXPECT_NE(msg.find("run 0 is in both a.json and b.json"), std::string::npos) << msg;
}

TEST(Merge, MissingRunsFailUnlessAllowed) {
  std::vector<std::string> w;
  const auto msg = message_of([&] { merge_reports({{"a.json", make_report(sweep(), {0, 2})}}, false, w); });
  EXPECT_NE(msg.find("missing 4 of 8 runs (indices 1, 3, 5, 7)"), std::string::npos) << msg;
  const SweepReport partial = merge_reports({{"a.json", make_report(sweep(), {0, 2})}}, true, w);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("missing 4 of 8"), std::string::npos);
  EXPECT_EQ(partial.missing, (std::vector<int>{1, 3, 5, 7}));
  EXPECT_EQ(partial.runs.size(), 4u);
  EXPECT_EQ(report_to_json(partial)["missing"].size(), 4u);
}

TEST(Merge, RefusesRunsTheSweepDoesNotDerive) {
  SweepReport edited = make_report(sweep(), {1, 2});
  edited.runs[1].darkness += 1e-9;
  std::vector<std::string> w;
  const auto msg =
      message_of([&] { merge_reports({{"a.json", make_report(sweep(), {0, 2})}, {"b.json", edited}}, false, w); });
  EXPECT_NE(msg.find("b.json: run 3"), std::string::npos) << msg;
}

TEST(Merge, ListIndicesIsShort) {
  EXPECT_EQ(list_indices({1, 2, 3}), "1, 2, 3");
  std::vector<int> many(25);
  for (int k = 0; k < 25; ++k) many[static_cast<size_t>(k)] = k;
  EXPECT_EQ(list_indices(many, 3), "0, 1, 2, ... (25 in all)");
}

}  // namespace
}  // namespace robocop::eval
