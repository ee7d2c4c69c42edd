// How well a calibration separates its classes, for `robocop calibrate` to
// print after every change.
//
// class_separation(): for each pair of classes, the nearest pair of their
// samples' distance in the model's metric (chroma: L-inf linear
// chromaticity; tutorial: L-inf raw levels) over the sum of those two
// samples' tolerances. Above 1 the two classes' bounds are apart before the
// noise widening (which the chroma model adds per pixel, more for dark
// ones); at or below 1 they overlap and a pixel between them goes to the
// nearer — clicks on two paints that close are a warning.
// coverage(): of a sampled region's pixels, how many the calibrated colours
// put in each class (index 0: none) — what the set will do with the very
// pixels it was taught.
#pragma once

#include <array>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/colour_lut.h"
#include "vision/colour_model.h"

namespace robocop::vision {

struct Separation {
  ColourClass a = ColourClass::Criminal, b = ColourClass::Hostage;
  double ratio = 0.0;  // nearest samples' distance over their tolerances summed
};
std::vector<Separation> class_separation(const ColourSet& set);

struct Coverage {
  long pixels = 0;
  std::array<long, kNumClasses + 1> by_class{};  // [0]: no class; [1 + c]: class c
};
// `lut`: the colours through the image's camera's response (built once for all the picks).
Coverage coverage(const ColourLut& lut, const cv::Mat& bgr, const cv::Rect& r);

}  // namespace robocop::vision
