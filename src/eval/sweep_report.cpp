#include "eval/sweep_report.h"

#include "eval/row_check.h"

#include "common/errors.h"

namespace robocop::eval {

namespace {

// A row's score is read as a 64-bit integer and must fit an int (row_problem
// then checks it against the rules).
constexpr long long kMinScore = -1000000000LL;
constexpr long long kMaxScore = 1000000000LL;

using ojson = nlohmann::ordered_json;
using json = nlohmann::json;

ojson aggregate_fields(const Aggregate& a) {
  ojson j;
  j["runs"] = a.runs;
  j["finished"] = a.finished;
  j["criminals_total"] = a.criminals_total;
  j["criminals_neutralised"] = a.criminals_neutralised;
  j["hostages_total"] = a.hostages_total;
  j["hostages_harmed"] = a.hostages_harmed;
  j["shots_fired"] = a.shots_fired;
  j["collisions"] = a.collisions;
  j["score_total"] = a.score_total;
  j["median_sim_time_s"] = a.median_sim_time_s ? ojson(*a.median_sim_time_s) : ojson(nullptr);
  j["p90_sim_time_s"] = a.p90_sim_time_s ? ojson(*a.p90_sim_time_s) : ojson(nullptr);
  j["end_reasons"] = ojson::object();
  for (const auto& [reason, n] : a.end_reasons) j["end_reasons"][reason] = n;
  return j;
}

ojson row_to_json(const RunRow& r) {
  ojson j;
  j["index"] = r.index;
  j["arena_seed"] = r.arena_seed;
  j["noise_seed"] = r.noise_seed;
  j["darkness"] = r.darkness;
  j["ambient"] = 1.0 - r.darkness;  // derived; for `robocop sim --ambient` replays (not read back)
  j["finished"] = r.finished;
  j["criminals_total"] = r.criminals_total;
  j["criminals_neutralised"] = r.criminals_neutralised;
  j["hostages_total"] = r.hostages_total;
  j["hostages_harmed"] = r.hostages_harmed;
  j["shots_fired"] = r.shots_fired;
  j["collisions"] = r.collisions;
  j["rooms_completed"] = r.rooms_completed;
  j["rooms_total"] = r.rooms_total;
  j["score"] = r.score;
  j["sim_time_s"] = r.sim_time_s;
  j["end_reason"] = r.end_reason;
  return j;
}

// Field readers: each names source and path in its error.
class Reader {
public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(source_ + ": " + path + ": " + what);
  }
  const json& field(const json& obj, const std::string& path, const char* key) const {
    if (!obj.is_object()) fail(path, "expected an object");
    const auto it = obj.find(key);
    if (it == obj.end()) fail(path.empty() ? key : path + "." + key, "missing");
    return *it;
  }
  static std::string join(const std::string& path, const char* key) { return path.empty() ? key : path + "." + key; }

  std::string str(const json& obj, const std::string& path, const char* key) const {
    const json& v = field(obj, path, key);
    if (!v.is_string()) fail(join(path, key), "expected a string");
    return v.get<std::string>();
  }
  bool boolean(const json& obj, const std::string& path, const char* key) const {
    const json& v = field(obj, path, key);
    if (!v.is_boolean()) fail(join(path, key), "expected true or false");
    return v.get<bool>();
  }
  double number(const json& obj, const std::string& path, const char* key) const {
    const json& v = field(obj, path, key);
    if (!v.is_number()) fail(join(path, key), "expected a number");
    return v.get<double>();
  }
  std::uint64_t u64(const json& obj, const std::string& path, const char* key) const {
    const json& v = field(obj, path, key);
    if (!v.is_number_unsigned()) fail(join(path, key), "expected a non-negative integer");
    return v.get<std::uint64_t>();
  }
  int integer(const json& obj, const std::string& path, const char* key) const {
    const json& v = field(obj, path, key);
    if (!v.is_number_integer()) fail(join(path, key), "expected an integer");
    const auto x = v.get<long long>();
    if (x < 0 || x > 2000000000LL) fail(join(path, key), "expected 0..2000000000, got " + std::to_string(x));
    return static_cast<int>(x);
  }

private:
  std::string source_;
};

}  // namespace

nlohmann::ordered_json report_to_json(const SweepReport& r, int bins) {
  ojson j;
  j["format"] = kReportFormat;
  const SweepSpec& s = r.sweep;
  j["sweep"] = {{"arenas", s.arenas},
                {"seed", s.seed},
                {"darkness", {{"lo", s.darkness_lo}, {"hi", s.darkness_hi}}},
                {"rooms", s.rooms},
                {"distractors", s.distractors},
                {"controller",
                 {{"name", s.controller.name},
                  {"line", s.controller.mission.line},
                  {"model", s.controller.mission.model},
                  {"tackle", s.controller.mission.tackle}}}};
  // Written only when not the classic look, so that classic sweeps' files stay as they were.
  if (s.variety != sim::Variety::Classic) j["sweep"]["variety"] = sim::variety_name(s.variety);
  j["shard"] = {{"index", r.shard.index}, {"count", r.shard.count}};
  if (r.partial) j["partial"] = true;
  j["aggregate"] = aggregate_fields(aggregate(r.runs));
  j["by_darkness"] = ojson::array();
  for (const DarknessBin& b : aggregate_by_darkness(r.runs, bins)) {
    ojson bj;
    bj["lo"] = b.lo;
    bj["hi"] = b.hi;
    const ojson fields = aggregate_fields(b.aggregate);  // named: items() must not outlive it
    for (const auto& item : fields.items()) bj[item.key()] = item.value();
    j["by_darkness"].push_back(std::move(bj));
  }
  j["runs"] = ojson::array();
  for (const RunRow& row : r.runs) j["runs"].push_back(row_to_json(row));
  if (!r.missing.empty()) j["missing"] = r.missing;
  if (r.throughput) j["throughput"] = throughput_to_json(*r.throughput);
  return j;
}

namespace {

SweepSpec sweep_from_json(const Reader& rd, const json& j) {
  SweepSpec sweep;
  const json& s = rd.field(j, "", "sweep");
  sweep.arenas = rd.integer(s, "sweep", "arenas");
  sweep.seed = rd.u64(s, "sweep", "seed");
  const json& d = rd.field(s, "sweep", "darkness");
  sweep.darkness_lo = rd.number(d, "sweep.darkness", "lo");
  sweep.darkness_hi = rd.number(d, "sweep.darkness", "hi");
  sweep.rooms = rd.integer(s, "sweep", "rooms");
  sweep.distractors = rd.boolean(s, "sweep", "distractors");
  if (s.contains("variety")) {
    const auto v = sim::parse_variety(rd.str(s, "sweep", "variety"));
    if (!v) rd.fail("sweep.variety", "expected \"classic\" or \"wide\"");
    sweep.variety = *v;
  }
  const json& c = rd.field(s, "sweep", "controller");
  sweep.controller.name = rd.str(c, "sweep.controller", "name");
  sweep.controller.mission.line = rd.str(c, "sweep.controller", "line");
  sweep.controller.mission.model = rd.str(c, "sweep.controller", "model");
  sweep.controller.mission.tackle = rd.boolean(c, "sweep.controller", "tackle");
  try {
    validate(sweep);
  } catch (const InputError& e) {
    rd.fail("sweep", e.what());
  }
  return sweep;
}

RunRow row_from_json(const Reader& rd, const json& o, const std::string& p) {
  RunRow row;
  row.index = rd.integer(o, p, "index");
  row.arena_seed = rd.u64(o, p, "arena_seed");
  row.noise_seed = rd.u64(o, p, "noise_seed");
  row.darkness = rd.number(o, p, "darkness");
  row.finished = rd.boolean(o, p, "finished");
  row.criminals_total = rd.integer(o, p, "criminals_total");
  row.criminals_neutralised = rd.integer(o, p, "criminals_neutralised");
  row.hostages_total = rd.integer(o, p, "hostages_total");
  row.hostages_harmed = rd.integer(o, p, "hostages_harmed");
  row.shots_fired = rd.integer(o, p, "shots_fired");
  row.collisions = rd.integer(o, p, "collisions");
  row.rooms_completed = rd.integer(o, p, "rooms_completed");
  row.rooms_total = rd.integer(o, p, "rooms_total");
  const json& score = rd.field(o, p, "score");
  if (!score.is_number_integer() || score.get<long long>() < kMinScore || score.get<long long>() > kMaxScore)
    rd.fail(p + ".score", "expected an integer in [" + std::to_string(kMinScore) + ", " + std::to_string(kMaxScore) + "]");
  row.score = static_cast<int>(score.get<long long>());
  row.sim_time_s = rd.number(o, p, "sim_time_s");
  row.end_reason = rd.str(o, p, "end_reason");
  return row;
}

// A row's place in its shard: inside the sweep, of this shard, after the last.
void check_row_place(const Reader& rd, const SweepReport& r, const RunRow& row, const std::string& p) {
  if (row.index >= r.sweep.arenas)
    rd.fail(p + ".index", "run " + std::to_string(row.index) + " is outside the sweep of " +
                              std::to_string(r.sweep.arenas) + " arenas");
  if (row.index % r.shard.count != r.shard.index)
    rd.fail(p + ".index", "run " + std::to_string(row.index) + " does not belong to shard " +
                              std::to_string(r.shard.index) + "/" + std::to_string(r.shard.count));
  if (!r.runs.empty() && row.index <= r.runs.back().index)
    rd.fail(p + ".index", "runs must be in ascending index order without repeats");
  if (const std::string problem = row_problem(row, r.sweep); !problem.empty())
    rd.fail(p + "." + problem, "not what robocop writes (edited?)");
}

// A partial merge's missing indices: inside the sweep, ascending, none of them a run present.
void read_missing(const Reader& rd, const json& list, SweepReport& r) {
  const std::string expected = "expected an array of run indices 0.." + std::to_string(r.sweep.arenas - 1);
  if (!list.is_array()) rd.fail("missing", expected);
  std::size_t next_run = 0;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const json& m = list[k];
    const std::string p = "missing[" + std::to_string(k) + "]";
    if (!m.is_number_integer() || m.get<long long>() < 0 || m.get<long long>() >= r.sweep.arenas) rd.fail(p, expected);
    const int index = m.get<int>();
    if (!r.missing.empty() && index <= r.missing.back()) rd.fail(p, "expected ascending indices without repeats");
    while (next_run < r.runs.size() && r.runs[next_run].index < index) ++next_run;
    if (next_run < r.runs.size() && r.runs[next_run].index == index)
      rd.fail(p, "run " + std::to_string(index) + " is missing and present");
    r.missing.push_back(index);
  }
}

}  // namespace

SweepReport report_from_json(const nlohmann::json& j, const std::string& source) {
  const Reader rd(source);
  if (!j.is_object()) rd.fail("top level", "expected a JSON object written by robocop eval --json/--out");
  const std::string format = rd.str(j, "", "format");
  if (format != kReportFormat) rd.fail("format", "expected '" + std::string(kReportFormat) + "', got '" + format + "'");

  SweepReport r;
  r.sweep = sweep_from_json(rd, j);
  const json& sh = rd.field(j, "", "shard");
  r.shard.index = rd.integer(sh, "shard", "index");
  r.shard.count = rd.integer(sh, "shard", "count");
  if (r.shard.count < 1 || r.shard.index >= r.shard.count)
    rd.fail("shard", "expected 0 <= index < count, got " + std::to_string(r.shard.index) + "/" +
                         std::to_string(r.shard.count));

  if (const auto it = j.find("partial"); it != j.end()) {
    if (!it->is_boolean()) rd.fail("partial", "expected true or false");
    r.partial = it->get<bool>();
  }

  const json& runs = rd.field(j, "", "runs");
  if (!runs.is_array()) rd.fail("runs", "expected an array");
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const std::string p = "runs[" + std::to_string(k) + "]";
    RunRow row = row_from_json(rd, runs[k], p);
    check_row_place(rd, r, row, p);
    r.runs.push_back(std::move(row));
  }
  if (const auto it = j.find("missing"); it != j.end()) read_missing(rd, *it, r);
  if (const auto it = j.find("throughput"); it != j.end()) r.throughput = throughput_from_json(*it, source);
  return r;
}

SweepReport report_from_text(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw InputError(source + ": not valid JSON (" + e.what() + ")");
  }
  return report_from_json(j, source);
}

}  // namespace robocop::eval
