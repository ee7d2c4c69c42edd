// libFuzzer target for the eval report reader (`robocop eval --merge` and
// `--resume` read what `--json`/`--out` write): any bytes either read as a
// report or raise robocop::InputError; nothing else may escape, crash or
// hang. A report that reads is written back (report_to_json) to JSON that
// reads again and prints the same bytes, and merges on its own (missing runs
// allowed) without throwing anything but InputError.
//   seeds: tests/data/eval (real output: a sweep, shards, a partial shard, a
//   merge with runs missing)
// fuzz-links: robocop_eval
// fuzz-seeds: tests/data/eval
// fuzz-max-len: 8192
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/errors.h"
#include "eval/merge.h"
#include "eval/sweep_report.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using robocop::eval::SweepReport;
  const std::string text(reinterpret_cast<const char*>(data), size);
  SweepReport report;
  try {
    report = robocop::eval::report_from_text(text, "fuzz.json");
  } catch (const robocop::InputError&) {
    return 0;  // rejected with a message: the expected outcome for most inputs
  }
  const std::string once = robocop::eval::report_to_json(report).dump(2);
  const std::string twice = robocop::eval::report_to_json(robocop::eval::report_from_text(once, "rt.json")).dump(2);
  if (once != twice) std::abort();
  std::vector<std::string> warnings;
  try {
    (void)robocop::eval::merge_reports({{"fuzz.json", report}}, true, warnings);
  } catch (const robocop::InputError&) {
    // another sweep's seeds, for instance
  }
  return 0;
}
