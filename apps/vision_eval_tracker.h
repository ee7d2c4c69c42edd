// vision-eval's view through the mission's tracker (control/target_tracker.h):
// of the duplicate detections of one cylinder in a frame (a glossy cylinder
// cut by its highlight, a near one cut by the image border), which the
// tracker would keep as a second target. The frame's detections are fed to
// a fresh tracker, in order, from the robot's pose; each new track is put to
// the target its detection lands on; every track past a target's first is a
// split (the tracker joins a detection to a track of its kind within
// TrackerParams::associate_m, and ignores detections beyond max_distance_m,
// as the mission does).
#pragma once

#include <span>

#include "robot/pose.h"
#include "vision/targets.h"

namespace robocop::cli {

// `lands_on[d]`: the target detection d is a correct or duplicate detection
// of, or -1 (false, confused).
long split_tracks(std::span<const vision::Target> found, std::span<const int> lands_on, const robot::Pose& pose);

}  // namespace robocop::cli
