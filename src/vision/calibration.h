// Colour calibration as the tutorial teaches it: click a pixel, take the mean
// or the modal B, G, R of its neighbourhood, and call that a class's colour.
//
// sample_at() looks at the (2·radius+1)² square around (x, y), clipped to the
// image. Mean: the rounded-to-1/100 mean of each channel. Mode: for each
// channel separately, its most frequent level (ties go to the lower level) —
// per channel, because with sensor noise whole BGR triples rarely repeat.
// A click outside the image or a radius outside 0..50 is an InputError.
//
// sample_region() takes a whole drag-selected rectangle: its colour (mean or
// mode, as above) and the tolerance that takes in region_cover_frac of its
// pixels around that colour in the model's own metric (chroma: L-inf linear
// chromaticity beyond the noise widening; tutorial: L-inf raw levels),
// never below the set's tolerance nor above the model's region cap — a
// region over a shaded, highlighted cylinder teaches its spread, not just
// its mean. Pixels too dark to carry colour or with a clipped channel are
// left out of the spread. A rectangle not wholly inside the image, or
// empty, is an InputError.
#pragma once

#include <array>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "vision/colour_model.h"

namespace robocop::vision {

enum class SampleStat { Mean, Mode };
const char* sample_stat_name(SampleStat s);

std::array<double, 3> sample_at(const cv::Mat& bgr, int x, int y, int radius, SampleStat stat);

struct RegionSample {
  std::array<double, 3> bgr{};  // the region's colour, in the image's levels
  double tolerance = 0.0;       // what takes in region_cover_frac of its pixels (the model's units)
  long pixels = 0;              // pixels in the region
  long spread_pixels = 0;       // of them, those the spread was measured on
};
inline constexpr double kRegionCoverFrac = 0.95;  // the share of a region's pixels its tolerance takes in
RegionSample sample_region(const cv::Mat& bgr, const cv::Rect& r, SampleStat stat, const ColourSet& set,
                           const Response& response);

// Adds (or, if `replace`, replaces the samples of that class with) a sample;
// `tolerance` (a region's) overrides the set's for this sample.
void add_sample(ColourSet& set, ColourClass cls, const std::array<double, 3>& bgr, bool replace,
                std::optional<double> tolerance = std::nullopt);

}  // namespace robocop::vision
