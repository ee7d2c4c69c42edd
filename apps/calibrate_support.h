// What `robocop calibrate`'s headless form and its window share: the
// arguments, where a sample is taken (a click's neighbourhood or a
// drag-selected region, on one of several images), turning a pick into a
// sample of the set, and the report printed after each change (how far
// apart the classes are, and what the colours do with each pick's pixels:
// vision/calibration_report.h).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/colour_space.h"
#include "vision/calibration.h"
#include "vision/colour_model.h"

namespace robocop::cli {

struct CalibrateArgs {
  std::vector<std::string> images;
  std::vector<std::string> at;
  std::vector<std::string> cls;
  std::string out = "colours.yaml";
  std::string from;
  std::string model = "chroma";
  std::string stat = "mean";
  int radius = 3;
  std::optional<double> tolerance;
  bool replace = false;
  std::string response = "srgb";  // how the images' camera encoded them
};

Response image_response(const CalibrateArgs& a);

// One sample taken: on image `image` (0-based), the click's neighbourhood or
// a region.
struct Pick {
  vision::ColourClass cls = vision::ColourClass::Criminal;
  std::size_t image = 0;
  cv::Rect rect;
  bool region = false;
  std::array<double, 3> bgr{};           // the image's levels
  std::optional<double> tolerance;       // a region's
};

// Parses --at: "X,Y" or "X,Y,W,H", optionally prefixed "N:" (image N,
// 1-based, of `image_count`). Throws InputError naming what was wrong.
struct Where {
  std::size_t image = 0;
  int x = 0, y = 0, w = 0, h = 0;
  bool region = false;
};
Where parse_where(const std::string& s, std::size_t image_count);

// Samples `images[where.image]` (a region: its colour and spread).
Pick take_pick(const CalibrateArgs& a, const std::vector<cv::Mat>& images, const vision::ColourSet& set,
               vision::ColourClass cls, const Where& where, vision::SampleStat stat);

// Adds the pick to `set` (in the set's samples' levels).
void add_pick(vision::ColourSet& set, const Pick& p, const Response& image, bool replace);

// The starting set: --from's file, or an empty set of --model (never bands).
vision::ColourSet starting_set(const CalibrateArgs& a);

void print_pick(const char* what, const Pick& p);
// The separation of the classes and each pick's coverage by `set`.
void print_report(const vision::ColourSet& set, const Response& image, const std::vector<cv::Mat>& images,
                  const std::vector<Pick>& picks);

}  // namespace robocop::cli
