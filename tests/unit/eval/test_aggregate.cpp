// Aggregation: sums, nearest-rank quantiles and darkness bins, checked by hand.
#include <gtest/gtest.h>

#include "eval/aggregate.h"

namespace robocop::eval {
namespace {

RunRow row(int index, double darkness, double sim_time_s, bool finished, int crim_total, int crim_down, int host_total,
           int harmed, int shots, int collisions, const char* end = "finished") {
  RunRow r;
  r.index = index;
  r.darkness = darkness;
  r.sim_time_s = sim_time_s;
  r.finished = finished;
  r.criminals_total = crim_total;
  r.criminals_neutralised = crim_down;
  r.hostages_total = host_total;
  r.hostages_harmed = harmed;
  r.shots_fired = shots;
  r.collisions = collisions;
  r.score = 10 * crim_down - 20 * harmed;
  r.end_reason = end;
  return r;
}

TEST(Aggregate, NearestRankQuantiles) {
  // Sorted: 1 2 3 4. Median rank ceil(0.5*4)=2 -> 2; p90 rank ceil(3.6)=4 -> 4.
  EXPECT_EQ(*nearest_rank({4, 1, 3, 2}, 1, 2), 2.0);
  EXPECT_EQ(*nearest_rank({4, 1, 3, 2}, 9, 10), 4.0);
  // 10 values 10..100: p90 rank 9 -> 90; median rank 5 -> 50.
  std::vector<double> ten;
  for (int k = 10; k >= 1; --k) ten.push_back(10.0 * k);
  EXPECT_EQ(*nearest_rank(ten, 9, 10), 90.0);
  EXPECT_EQ(*nearest_rank(ten, 1, 2), 50.0);
  // One value is every quantile; none gives none.
  EXPECT_EQ(*nearest_rank({7}, 1, 2), 7.0);
  EXPECT_EQ(*nearest_rank({7}, 9, 10), 7.0);
  EXPECT_FALSE(nearest_rank({}, 1, 2).has_value());
  // 5 values: median rank 3.
  EXPECT_EQ(*nearest_rank({5, 4, 3, 2, 1}, 1, 2), 3.0);
}

TEST(Aggregate, SumsByHand) {
  const std::vector<RunRow> rows = {
      row(0, 0.05, 40.0, true, 3, 3, 2, 0, 3, 0),
      row(1, 0.50, 90.0, false, 2, 1, 2, 1, 4, 2, "time limit"),
      row(2, 0.95, 50.0, true, 4, 4, 1, 0, 5, 1),
  };
  const Aggregate a = aggregate(rows);
  EXPECT_EQ(a.runs, 3);
  EXPECT_EQ(a.finished, 2);
  EXPECT_EQ(a.criminals_total, 3 + 2 + 4);
  EXPECT_EQ(a.criminals_neutralised, 3 + 1 + 4);
  EXPECT_EQ(a.hostages_total, 2 + 2 + 1);
  EXPECT_EQ(a.hostages_harmed, 1);
  EXPECT_EQ(a.shots_fired, 3 + 4 + 5);
  EXPECT_EQ(a.collisions, 0 + 2 + 1);
  EXPECT_EQ(a.score_total, 30 + (10 - 20) + 40);
  EXPECT_EQ(*a.median_sim_time_s, 50.0);  // 40 50 90, rank 2
  EXPECT_EQ(*a.p90_sim_time_s, 90.0);     // rank ceil(2.7) = 3
  EXPECT_EQ(a.end_reasons.at("finished"), 2);
  EXPECT_EQ(a.end_reasons.at("time limit"), 1);
}

TEST(Aggregate, DarknessBinEdges) {
  EXPECT_EQ(darkness_bin(0.0, 5), 0);
  EXPECT_EQ(darkness_bin(0.1999, 5), 0);
  EXPECT_EQ(darkness_bin(0.2, 5), 1);
  EXPECT_EQ(darkness_bin(0.5, 5), 2);
  EXPECT_EQ(darkness_bin(0.8, 5), 4);
  EXPECT_EQ(darkness_bin(0.99, 5), 4);
  EXPECT_EQ(darkness_bin(1.0, 5), 4);  // pitch dark is in the last bin
  EXPECT_EQ(darkness_bin(1.0, 1), 0);
}

TEST(Aggregate, ByDarknessReportsEveryBinAndAddsUp) {
  const std::vector<RunRow> rows = {
      row(0, 0.05, 40.0, true, 3, 3, 2, 0, 3, 0),
      row(1, 0.10, 44.0, true, 1, 1, 0, 0, 1, 0),
      row(2, 0.95, 50.0, true, 4, 4, 1, 0, 5, 1),
  };
  const auto bins = aggregate_by_darkness(rows, 5);
  ASSERT_EQ(bins.size(), 5u);
  EXPECT_EQ(bins[0].lo, 0.0);
  EXPECT_EQ(bins[0].hi, 0.2);
  EXPECT_EQ(bins[4].hi, 1.0);
  EXPECT_EQ(bins[0].aggregate.runs, 2);
  EXPECT_EQ(bins[0].aggregate.criminals_total, 4);
  EXPECT_EQ(*bins[0].aggregate.median_sim_time_s, 40.0);
  EXPECT_EQ(*bins[0].aggregate.p90_sim_time_s, 44.0);
  for (int b = 1; b < 4; ++b) {
    EXPECT_EQ(bins[static_cast<size_t>(b)].aggregate.runs, 0);
    EXPECT_FALSE(bins[static_cast<size_t>(b)].aggregate.median_sim_time_s.has_value());
  }
  EXPECT_EQ(bins[4].aggregate.runs, 1);
  EXPECT_EQ(bins[4].aggregate.shots_fired, 5);
}

}  // namespace
}  // namespace robocop::eval
