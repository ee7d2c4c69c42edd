#include "eval/throughput.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/errors.h"

namespace robocop::eval {

void Throughput::add(const Throughput& more) {
  runs += more.runs;
  workers = std::max(workers, more.workers);
  wall_s += more.wall_s;
  sim_s += more.sim_s;
}

nlohmann::ordered_json throughput_to_json(const Throughput& t) {
  nlohmann::ordered_json j;
  j["runs"] = t.runs;
  j["workers"] = t.workers;
  j["wall_s"] = t.wall_s;
  j["sim_s"] = t.sim_s;
  j["arenas_per_s"] = t.arenas_per_s();          // derived, not read back
  j["sim_s_per_wall_s"] = t.sim_s_per_wall_s();  // derived, not read back
  return j;
}

namespace {

double non_negative(const nlohmann::json& j, const char* key, const std::string& source) {
  const auto it = j.find(key);
  const std::string where = source + ": throughput." + key + ": ";
  if (it == j.end()) throw InputError(where + "missing");
  if (!it->is_number() || !std::isfinite(it->get<double>()) || it->get<double>() < 0.0)
    throw InputError(where + "expected a non-negative number");
  return it->get<double>();
}

}  // namespace

Throughput throughput_from_json(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) throw InputError(source + ": throughput: expected an object");
  Throughput t;
  for (const char* key : {"runs", "workers"}) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_number_unsigned() || (std::string(key) == "workers" && it->get<long long>() < 1) ||
        it->get<long long>() > 2000000000LL)
      throw InputError(source + ": throughput." + key + ": expected an integer " +
                       (std::string(key) == "workers" ? "1.." : "0..") + "2000000000");
  }
  t.runs = j["runs"].get<long long>();
  t.workers = j["workers"].get<int>();
  t.wall_s = non_negative(j, "wall_s", source);
  t.sim_s = non_negative(j, "sim_s", source);
  return t;
}

std::string describe(const Throughput& t) {
  char text[200];
  std::snprintf(text, sizeof text, "%lld runs in %.1f s wall on %d workers: %.2f arenas/s, %.1f simulated s per wall s",
                t.runs, t.wall_s, t.workers, t.arenas_per_s(), t.sim_s_per_wall_s());
  return text;
}

}  // namespace robocop::eval
