// Scoring detections against per-pixel ground truth (the simulator's label
// image), so accuracy can be measured on rendered frames.
//
// Ground truth: a CV_8UC1 label image (0 = no target, 1 + i = target i) and
// the kind (Criminal/Hostage) of each target i. A target is *visible* when at
// least `min_visible_px` pixels carry its label. A detection *lands on* target
// i when at least half of its pixels (Perception::runs_of) carry label 1 + i; it is *correct*
// when it lands on a target of its own kind (visible or not), a *confusion*
// when it lands on a target of the other kind, and *false* when it lands on no
// target. With `bgr` and `min_level` > 0, only pixels whose brightest channel
// reaches min_level count towards visibility (a target outside the headlight
// in a pitch-dark room is labelled but black). Recall counts visible targets with at least one correct detection;
// precision is correct detections over all detections. A second correct
// detection of the same target (a target split in two by an occluder) is
// counted as a `duplicate`, neither correct nor false; `split_tracks` counts
// the duplicates that the mission's tracker would keep as a second target
// (filled in by the caller, which knows the tracker: vision does not).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/perception.h"
#include "vision/targets.h"

namespace robocop::vision {

struct Score {
  long frames = 0;
  long visible = 0;          // visible targets
  long found = 0;            // visible targets with a correct detection
  long hostages_visible = 0; // of them hostages (those the fire interlock must see)
  long hostages_found = 0;
  long detections = 0;
  long correct = 0;
  long duplicates = 0;
  long split_tracks = 0;     // duplicates far enough from their target's first detection to start a track of their own
  long confusions = 0;
  long false_positives = 0;
  double recall() const { return visible ? static_cast<double>(found) / static_cast<double>(visible) : 1.0; }
  double hostage_recall() const {
    return hostages_visible ? static_cast<double>(hostages_found) / static_cast<double>(hostages_visible) : 1.0;
  }
  double precision() const {
    const long counted = detections - duplicates;
    return counted ? static_cast<double>(correct) / static_cast<double>(counted) : 1.0;
  }
  Score& operator+=(const Score& o);
};

// Scores one frame. `perception` (the one that found `detections`) gives each
// detection's pixels (Perception::runs_of).
// `missed` (optional) receives the indices of visible targets not found,
// `false_detections` the indices of detections on no target, `correct_on`
// for each detection the target it is a correct (non-duplicate) detection
// of, or -1; `duplicate_of` for each detection the target it is a duplicate
// detection of, or -1.
Score score_frame(std::span<const Target> detections, const Perception& perception, const cv::Mat& labels,
                  std::span<const ColourClass> kinds, int min_visible_px, std::vector<int>* missed = nullptr,
                  std::vector<int>* false_detections = nullptr, const cv::Mat* bgr = nullptr,
                  int min_level = 0, std::vector<int>* correct_on = nullptr,
                  std::vector<int>* duplicate_of = nullptr);

// Relative errors (d − d_true) / d_true of measured distances [fraction].
struct DistanceErrors {
  std::vector<double> relative;
  void add(double measured_m, double true_m);
  std::size_t count() const { return relative.size(); }
  // The q-quantile (0..1, nearest rank) of |error|; 0 when there are none.
  double quantile(double q) const;
  // The mean of |error|; 0 when there are none.
  double mean_abs() const;
  // The median of the signed errors (< 0: distances short); 0 when none.
  double bias() const;
};

}  // namespace robocop::vision
