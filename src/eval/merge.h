// Combining shard reports into the report of the whole sweep.
//
// Shards may come from any split (0/2 + 1/2, or 0/2 + 1/4 + 3/4, or earlier
// partial merges). The merge refuses (InputError naming the files) when
//  - the inputs describe different sweeps (N, seed, darkness range, rooms,
//    distractors, controller and its settings must all be equal);
//  - a run's seeds or darkness are not what the sweep derives for its index
//    (a file from another version of robocop, or edited);
//  - two inputs both contain a run (overlapping shards);
//  - runs are missing, unless allow_missing: then the result lists them in
//    `missing` and a warning says which.
// The merged report equals, field for field, the report of the same sweep run
// unsharded, so it prints the same bytes. The shards' "throughput" (written
// with --timing) is dropped: a merge did not run anything.
#pragma once

#include <string>
#include <vector>

#include "eval/sweep_report.h"

namespace robocop::eval {

struct MergeInput {
  std::string name;     // file name, for messages
  SweepReport report;
};

SweepReport merge_reports(const std::vector<MergeInput>& inputs, bool allow_missing,
                          std::vector<std::string>& warnings);

// "1, 3, 5, ... (12 in all)" — at most `limit` indices spelled out.
std::string list_indices(const std::vector<int>& indices, std::size_t limit = 10);

}  // namespace robocop::eval
