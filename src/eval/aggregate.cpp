#include "eval/aggregate.h"

#include <algorithm>
#include <cmath>

namespace robocop::eval {

std::optional<double> nearest_rank(std::vector<double> values, int numerator, int denominator) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const long long n = static_cast<long long>(values.size());
  long long rank = (numerator * n + denominator - 1) / denominator;  // ceil(q * n)
  rank = std::clamp(rank, 1LL, n);
  return values[static_cast<std::size_t>(rank - 1)];
}

Aggregate aggregate(const std::vector<RunRow>& rows) {
  Aggregate a;
  std::vector<double> times;
  times.reserve(rows.size());
  for (const RunRow& r : rows) {
    ++a.runs;
    a.finished += r.finished ? 1 : 0;
    a.criminals_total += r.criminals_total;
    a.criminals_neutralised += r.criminals_neutralised;
    a.hostages_total += r.hostages_total;
    a.hostages_harmed += r.hostages_harmed;
    a.shots_fired += r.shots_fired;
    a.collisions += r.collisions;
    a.score_total += r.score;
    ++a.end_reasons[r.end_reason];
    times.push_back(r.sim_time_s);
  }
  a.median_sim_time_s = nearest_rank(times, 1, 2);
  a.p90_sim_time_s = nearest_rank(std::move(times), 9, 10);
  return a;
}

int darkness_bin(double darkness, int bins) {
  // Clamped as a double: a darkness far outside [0, 1] (an edited report)
  // would overflow the int, and NaN compares false, so it lands in bin 0.
  const double b = std::floor(darkness * bins);
  if (!(b >= 0.0)) return 0;
  return b >= bins ? bins - 1 : static_cast<int>(b);
}

std::vector<DarknessBin> aggregate_by_darkness(const std::vector<RunRow>& rows, int bins) {
  std::vector<std::vector<RunRow>> members(static_cast<std::size_t>(bins));
  for (const RunRow& r : rows) members[static_cast<std::size_t>(darkness_bin(r.darkness, bins))].push_back(r);
  std::vector<DarknessBin> out;
  for (int b = 0; b < bins; ++b) {
    DarknessBin bin;
    bin.lo = static_cast<double>(b) / bins;
    bin.hi = static_cast<double>(b + 1) / bins;
    bin.aggregate = aggregate(members[static_cast<std::size_t>(b)]);
    out.push_back(std::move(bin));
  }
  return out;
}

}  // namespace robocop::eval
