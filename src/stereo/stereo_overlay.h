// The picture `robocop stereo --out` writes: the rectified left and right
// frames side by side, epipolar lines across both (after rectification every
// row is one: a point and its match lie on the same row), each target's
// rectified box in both frames (criminals red, hostages green, unmatched
// ones dashed grey), a line joining each matched pair, and each ranged
// target's depth and its σ beside its left box (unranged: "?").
#pragma once

#include <span>

#include <opencv2/core.hpp>

#include "stereo/stereo_ranger.h"

namespace robocop::stereo {

inline constexpr int kEpipolarStepPx = 40;  // [px] between the epipolar lines drawn

// `out` is 2·width × height, CV_8UC3.
void draw_stereo(const RectifiedRig& rig, const cv::Mat& left_bgr, const cv::Mat& right_bgr,
                 std::span<const RangedTarget> ranged, std::span<const vision::Target> right, cv::Mat& out);

}  // namespace robocop::stereo
