// Overlays as in the tutorial's videos: a rectangle (or circle) round each
// target with its number, kind, distance and confidence, and a cross on its
// centroid. Criminals are drawn red, hostages green. Draws in place on a
// CV_8UC3 image.
#pragma once

#include <span>

#include <opencv2/core.hpp>

#include "vision/targets.h"

namespace robocop::vision {

enum class OverlayStyle { Rectangle, Circle };

void draw_targets(cv::Mat& bgr, std::span<const Target> targets, OverlayStyle style = OverlayStyle::Rectangle);

}  // namespace robocop::vision
