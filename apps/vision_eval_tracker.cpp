#include "apps/vision_eval_tracker.h"

#include <map>

#include "control/target_tracker.h"

namespace robocop::cli {

long split_tracks(std::span<const vision::Target> found, std::span<const int> lands_on, const robot::Pose& pose) {
  control::TargetTracker tracker;  // the mission's parameters
  std::map<int, long> tracks_of;   // target -> tracks its detections started
  for (std::size_t d = 0; d < found.size(); ++d) {
    const std::size_t before = tracker.tracks().size();
    tracker.observe(pose, found.subspan(d, 1), 0.0);
    if (tracker.tracks().size() > before && lands_on[d] >= 0) ++tracks_of[lands_on[d]];
  }
  long splits = 0;
  for (const auto& [target, tracks] : tracks_of) splits += tracks - 1;
  return splits;
}

}  // namespace robocop::cli
