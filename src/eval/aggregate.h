// Sums and quantiles over a set of runs, overall and by darkness bin.
//
// Counts are plain sums over the rows. Sim-time quantiles use the
// nearest-rank definition over all runs (finished or not): the q-quantile of n
// sorted times is the value at rank ceil(q * n) (1-based), computed in integer
// arithmetic, so the median of 4 runs is the 2nd smallest and p90 of 10 runs
// is the 9th. With no runs the quantiles are absent.
//
// Darkness bins: `bins` equal-width bins over [0, 1]; a run with darkness d is
// in bin min(bins - 1, floor(d * bins)), so with 5 bins they are [0, 0.2),
// [0.2, 0.4), [0.4, 0.6), [0.6, 0.8), [0.8, 1]. Every bin is reported, empty
// ones with runs = 0. The result depends only on the rows and their order is
// irrelevant (aggregation sorts what it needs).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "eval/run_row.h"

namespace robocop::eval {

struct Aggregate {
  int runs = 0;
  int finished = 0;
  long long criminals_total = 0;
  long long criminals_neutralised = 0;
  long long hostages_total = 0;
  long long hostages_harmed = 0;
  long long shots_fired = 0;
  long long collisions = 0;
  long long score_total = 0;
  std::optional<double> median_sim_time_s;
  std::optional<double> p90_sim_time_s;
  std::map<std::string, int> end_reasons;  // end_reason -> runs
  bool operator==(const Aggregate&) const = default;
};

struct DarknessBin {
  double lo = 0.0, hi = 1.0;  // [lo, hi), the last bin includes 1
  Aggregate aggregate;
};

constexpr int kDefaultDarknessBins = 5;

// Nearest-rank quantile (see above) of unsorted values; nullopt when empty.
std::optional<double> nearest_rank(std::vector<double> values, int numerator, int denominator);

Aggregate aggregate(const std::vector<RunRow>& rows);

int darkness_bin(double darkness, int bins);
std::vector<DarknessBin> aggregate_by_darkness(const std::vector<RunRow>& rows, int bins = kDefaultDarknessBins);

}  // namespace robocop::eval
