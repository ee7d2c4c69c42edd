// How fast a sweep ran: the one wall-clock part of a sweep's report.
//
// A Throughput holds what one `robocop eval` invocation measured: the runs it
// did, its workers, its wall time and the simulated time of those runs; from
// them the rates arenas per wall second and simulated seconds per wall second.
// It differs run to run, so it is kept apart from the deterministic report:
// the JSON carries it only with `--timing` (as the last key, "throughput"),
// `--merge` drops it (a merged sweep's shards ran on other machines, at other
// times: their sum is no one's wall time), and everything before it is bytes
// that equal rows reproduce exactly.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace robocop::eval {

struct Throughput {
  long long runs = 0;    // runs done by the invocation(s) measured
  int workers = 1;       // worker threads (the most of any invocation added in)
  double wall_s = 0.0;   // [s] wall time of the runs
  double sim_s = 0.0;    // [s] simulated time of those runs, summed

  double arenas_per_s() const { return wall_s > 0.0 ? static_cast<double>(runs) / wall_s : 0.0; }
  double sim_s_per_wall_s() const { return wall_s > 0.0 ? sim_s / wall_s : 0.0; }
  // Another invocation's runs of the same shard (a --resume) added to these.
  void add(const Throughput& more);
  bool operator==(const Throughput&) const = default;
};

nlohmann::ordered_json throughput_to_json(const Throughput& t);
// Reads what throughput_to_json wrote; throws InputError "<source>: throughput.<field>: ...".
Throughput throughput_from_json(const nlohmann::json& j, const std::string& source);

// "20 runs in 12.3 s wall on 2 workers: 1.63 arenas/s, 251.0 simulated s per wall s"
std::string describe(const Throughput& t);

}  // namespace robocop::eval
