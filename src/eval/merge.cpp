#include "eval/merge.h"

#include <optional>
#include <sstream>

#include "common/errors.h"

namespace robocop::eval {

namespace {

std::string describe(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// First field in which two sweeps differ, as "seed 7 vs 8"; empty if equal.
std::string sweep_difference(const SweepSpec& a, const SweepSpec& b) {
  if (a.arenas != b.arenas) return "arenas " + std::to_string(a.arenas) + " vs " + std::to_string(b.arenas);
  if (a.seed != b.seed) return "seed " + std::to_string(a.seed) + " vs " + std::to_string(b.seed);
  if (a.darkness_lo != b.darkness_lo || a.darkness_hi != b.darkness_hi)
    return "darkness " + describe(a.darkness_lo) + ":" + describe(a.darkness_hi) + " vs " + describe(b.darkness_lo) +
           ":" + describe(b.darkness_hi);
  if (a.rooms != b.rooms) return "rooms " + std::to_string(a.rooms) + " vs " + std::to_string(b.rooms);
  if (a.distractors != b.distractors) return "distractors differ";
  if (a.variety != b.variety) return "varieties differ";
  const ControllerChoice &x = a.controller, &y = b.controller;
  if (x.name != y.name) return "controller " + x.name + " vs " + y.name;
  const control::MissionSettings &mx = x.mission, &my = y.mission;
  if (mx.line != my.line) return "line " + mx.line + " vs " + my.line;
  if (mx.model != my.model) return "model " + mx.model + " vs " + my.model;
  if (mx.tackle != my.tackle) return std::string("tackle ") + (mx.tackle ? "on" : "off") + " vs " + (my.tackle ? "on" : "off");
  return {};
}

}  // namespace

std::string list_indices(const std::vector<int>& indices, std::size_t limit) {
  std::string s;
  for (std::size_t k = 0; k < indices.size() && k < limit; ++k) s += (k ? ", " : "") + std::to_string(indices[k]);
  if (indices.size() > limit) s += ", ... (" + std::to_string(indices.size()) + " in all)";
  return s;
}

SweepReport merge_reports(const std::vector<MergeInput>& inputs, bool allow_missing,
                          std::vector<std::string>& warnings) {
  if (inputs.empty()) throw InputError("--merge: expected at least one shard file");
  const SweepSpec& sweep = inputs.front().report.sweep;
  const auto n = static_cast<std::size_t>(sweep.arenas);
  std::vector<std::optional<RunRow>> rows(n);
  std::vector<int> owner(n, -1);
  for (std::size_t f = 0; f < inputs.size(); ++f) {
    const MergeInput& in = inputs[f];
    const std::string diff = sweep_difference(sweep, in.report.sweep);
    if (!diff.empty())
      throw InputError("--merge: " + in.name + " is from a different sweep than " + inputs.front().name + " (" +
                       diff + ")");
    for (const RunRow& row : in.report.runs) {
      const RunSpec expect = run_spec(sweep, row.index);
      if (row.arena_seed != expect.arena_seed || row.noise_seed != expect.noise_seed ||
          row.darkness != expect.darkness)
        throw InputError("--merge: " + in.name + ": run " + std::to_string(row.index) +
                         " has seeds/darkness that this sweep does not derive for it (written by another "
                         "version of robocop, or edited?)");
      const auto i = static_cast<std::size_t>(row.index);
      if (owner[i] >= 0)
        throw InputError("--merge: run " + std::to_string(row.index) + " is in both " +
                         inputs[static_cast<std::size_t>(owner[i])].name + " and " + in.name +
                         " (overlapping shards)");
      owner[i] = static_cast<int>(f);
      rows[i] = row;
    }
  }
  SweepReport out;
  out.sweep = sweep;
  out.shard = Shard{0, 1};
  for (std::size_t i = 0; i < n; ++i) {
    if (rows[i]) out.runs.push_back(*rows[i]);
    else out.missing.push_back(static_cast<int>(i));
  }
  if (!out.missing.empty()) {
    const std::string what = "missing " + std::to_string(out.missing.size()) + " of " + std::to_string(n) +
                             " runs (indices " + list_indices(out.missing) + ")";
    if (!allow_missing)
      throw InputError("--merge: " + what + "; merge every shard of the sweep, or pass --allow-missing");
    warnings.push_back(what + "; the results cover only the runs present");
  }
  return out;
}

}  // namespace robocop::eval
