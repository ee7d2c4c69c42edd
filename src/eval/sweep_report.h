// A sweep's results as a value and as the JSON that `robocop eval --json`
// prints, `--out` writes and `--merge` reads back.
//
// The JSON object (format "robocop-eval/1"):
//   format, sweep {arenas, seed, darkness {lo, hi}, rooms, distractors,
//   controller {name, line, model, tackle}}, shard {index, count},
//   aggregate {...}, by_darkness [{lo, hi, ...aggregate}], runs [{index,
//   arena_seed, noise_seed, darkness, ambient (= 1 - darkness, exactly the
//   arena's light, for replays), finished, criminals_total, ...}],
//   and "missing" [indices] only for a merge that was allowed to be partial,
//   "partial": true (after "shard") only for a sweep that was interrupted,
//   and last "throughput" {...} (eval/throughput.h) only when asked for with
//   `--timing`.
// Keys keep this order; doubles are written in shortest round-trip form, so
// reading a file back gives the same doubles bit for bit and re-printing gives
// the same bytes. Nothing wall-clock is in it but the optional "throughput":
// without it, equal rows, equal bytes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/aggregate.h"
#include "eval/run_row.h"
#include "eval/sweep.h"
#include "eval/throughput.h"

namespace robocop::eval {

inline constexpr const char* kReportFormat = "robocop-eval/1";

struct SweepReport {
  SweepSpec sweep;
  Shard shard;                 // {0, 1} for a whole sweep or a complete merge
  std::vector<RunRow> runs;    // ascending index
  std::vector<int> missing;    // indices absent from a partial merge
  bool partial = false;        // an interrupted sweep: some of the shard's runs are not in `runs`
  std::optional<Throughput> throughput = std::nullopt;  // wall-clock figures, only with --timing (not deterministic)
};

nlohmann::ordered_json report_to_json(const SweepReport& report, int bins = kDefaultDarknessBins);

// Reads a report written by report_to_json. Throws InputError naming `source`
// (the file) and the offending field, e.g. "s0.json: runs[3].darkness:
// expected a number". Checks that every run belongs to the stated shard and
// that runs are in ascending index order without repeats.
SweepReport report_from_json(const nlohmann::json& j, const std::string& source);

// Parses `text` as JSON and reads the report. Every JSON error (bad syntax,
// a number beyond a double such as 1e400, which nlohmann reports as
// out_of_range rather than parse_error) is an InputError
// "<source>: not valid JSON (...)".
SweepReport report_from_text(const std::string& text, const std::string& source);

}  // namespace robocop::eval
