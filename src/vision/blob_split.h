// Where to cut a blob that may be several same-coloured cylinders merged in
// view (side by side, or one partly hidden behind a nearer one).
//
// From the blob's column profiles (first and last row in each column):
//  1. cut where the bottom (floor contact) or the uncut top steps between
//     neighbouring columns by more than 3 px or 3 % of the blob's height — of
//     two cylinders at different distances the nearer reaches both higher and
//     lower — or where the brightness steps along most of the rows (an
//     occlusion edge, the tutorial's edge test across columns only);
//  2. join neighbouring parts again when they stand at the same distance
//     (TargetOptions::same_distance_tol) and together fit one cylinder there:
//     a step in one cylinder's outline is not a boundary;
//  3. cut a part wider than a cylinder (by split_width_tol + 2 px) at the
//     deepest notch between two foot arcs or, with none, peel the nearest
//     cylinder off at its own width: nothing of its colour stands in front of
//     it, so it shows whole, in the window where the blob reaches both its
//     lowest foot and its highest top; repeat while parts stay too wide.
// The result is the sorted cut columns as offsets from blob.x, starting with
// 0 and ending with blob.w (two entries: no cut). Allocation-free after
// reserve() for blobs up to that width; the span is valid until the next cut().
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/blobs.h"
#include "vision/camera_model.h"
#include "vision/targets.h"

namespace robocop::vision {

class BlobSplitter {
public:
  void reserve(int width_px);
  std::span<const std::size_t> cut(const cv::Mat& bgr, const Blob& blob, std::span<const Run> runs,
                                   const CameraModel& camera, const TargetOptions& options);

private:
  std::vector<int> col_top_, col_bottom_;
  std::vector<std::size_t> cuts_;
  std::vector<int> edge_votes_;
  std::vector<int> notch_left_, notch_right_;  // running maxima of the bottom profile
  std::vector<int> nearest_before_;            // prefix counts of the nearest cylinder's columns
};

}  // namespace robocop::vision
