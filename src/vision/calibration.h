// Colour calibration as the tutorial teaches it: click a pixel, take the mean
// or the modal B, G, R of its neighbourhood, and call that a class's colour.
//
// sample_at() looks at the (2·radius+1)² square around (x, y), clipped to the
// image. Mean: the rounded-to-1/100 mean of each channel. Mode: for each
// channel separately, its most frequent level (ties go to the lower level) —
// per channel, because with sensor noise whole BGR triples rarely repeat.
// A click outside the image or a radius outside 0..50 is an InputError.
#pragma once

#include <array>
#include <string>

#include <opencv2/core.hpp>

#include "vision/colour_model.h"

namespace robocop::vision {

enum class SampleStat { Mean, Mode };
const char* sample_stat_name(SampleStat s);

std::array<double, 3> sample_at(const cv::Mat& bgr, int x, int y, int radius, SampleStat stat);

// Adds (or, if `replace`, replaces the samples of that class with) a sample.
void add_sample(ColourSet& set, ColourClass cls, const std::array<double, 3>& bgr, bool replace);

}  // namespace robocop::vision
