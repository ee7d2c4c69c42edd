#include "apps/calibrate_support.h"

#include <cstdio>
#include <stdexcept>

#include "common/errors.h"
#include "vision/calibration_report.h"
#include "vision/colour_lut.h"
#include "vision/colours_file.h"

namespace robocop::cli {

namespace {

// A pick's colour in the set's samples' levels (those of the camera they were measured through).
std::array<double, 3> in_set_levels(const vision::ColourSet& set, const Response& image, std::array<double, 3> bgr) {
  const Response to = set.samples_response();
  if (to.srgb == image.srgb && to.gamma == image.gamma) return bgr;
  for (double& c : bgr) c = 255.0 * encode(to, decode(image, c / 255.0));
  return bgr;
}

// Whole decimal integers, comma-separated, as many as `out` holds.
bool parse_ints(const std::string& s, std::vector<int>& out) {
  std::size_t at = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const std::size_t end = i + 1 < out.size() ? s.find(',', at) : s.size();
    if (end == std::string::npos || end == at) return false;
    const std::string part = s.substr(at, end - at);
    if (part.find_first_not_of("-0123456789") != std::string::npos) return false;
    try {
      std::size_t used = 0;
      out[i] = std::stoi(part, &used);
      if (used != part.size()) return false;
    } catch (const std::logic_error&) {
      return false;
    }
    at = end + 1;
  }
  return true;
}

}  // namespace

Response image_response(const CalibrateArgs& a) { return {a.response == "srgb", 1.0}; }

Where parse_where(const std::string& s, std::size_t image_count) {
  const auto bad = [&](const std::string& why) {
    return InputError("calibrate: --at '" + s + "' " + why +
                      " (expected X,Y or X,Y,W,H in pixels, optionally after N: for image N, e.g. 120,80 or "
                      "2:100,60,30,80)");
  };
  Where w;
  std::string rest = s;
  if (const auto colon = s.find(':'); colon != std::string::npos) {
    std::vector<int> n(1);
    if (!parse_ints(s.substr(0, colon), n)) throw bad("has no image number before ':'");
    if (n[0] < 1 || static_cast<std::size_t>(n[0]) > image_count)
      throw bad("names image " + std::to_string(n[0]) + " of " + std::to_string(image_count));
    w.image = static_cast<std::size_t>(n[0] - 1);
    rest = s.substr(colon + 1);
  }
  const auto commas = std::count(rest.begin(), rest.end(), ',');
  std::vector<int> v(commas == 3 ? 4 : 2);
  if ((commas != 1 && commas != 3) || !parse_ints(rest, v)) throw bad("is not a point or a region");
  w.x = v[0];
  w.y = v[1];
  if (commas == 3) {
    w.region = true;
    w.w = v[2];
    w.h = v[3];
    if (w.w <= 0 || w.h <= 0) throw bad("has an empty region");
  }
  return w;
}

Pick take_pick(const CalibrateArgs& a, const std::vector<cv::Mat>& images, const vision::ColourSet& set,
               vision::ColourClass cls, const Where& where, vision::SampleStat stat) {
  const cv::Mat& img = images.at(where.image);
  Pick p;
  p.cls = cls;
  p.image = where.image;
  p.region = where.region;
  if (where.region) {
    p.rect = cv::Rect(where.x, where.y, where.w, where.h);
    const vision::RegionSample r = vision::sample_region(img, p.rect, stat, set, image_response(a));
    p.bgr = r.bgr;
    p.tolerance = r.tolerance;
  } else {
    p.bgr = vision::sample_at(img, where.x, where.y, a.radius, stat);
    p.rect = cv::Rect(where.x - a.radius, where.y - a.radius, 2 * a.radius + 1, 2 * a.radius + 1) &
             cv::Rect(0, 0, img.cols, img.rows);
  }
  return p;
}

void add_pick(vision::ColourSet& set, const Pick& p, const Response& image, bool replace) {
  vision::add_sample(set, p.cls, in_set_levels(set, image, p.bgr), replace, p.tolerance);
}

vision::ColourSet starting_set(const CalibrateArgs& a) {
  const auto no_bands = [](vision::ModelKind m, const std::string& what) {
    if (m == vision::ModelKind::Bands)
      throw InputError("calibrate: " + what + " is the bands model, which takes no clicked samples (its bands are "
                       "built in: robocop detect --model bands); calibrate the chroma or tutorial model");
  };
  if (!a.from.empty()) {
    vision::ColourSet set = vision::load_colours_file(a.from);
    no_bands(set.model, a.from);
    return set;
  }
  const auto model = vision::parse_model(a.model);
  if (!model) throw InputError("calibrate: --model '" + a.model + "' is not known (expected chroma or tutorial)");
  no_bands(*model, "--model bands");
  vision::ColourSet set;
  set.model = *model;
  set.tolerance = vision::default_tolerance(*model);
  set.samples_srgb = image_response(a).srgb;  // clicked samples are in the image's levels
  return set;
}

void print_pick(const char* what, const Pick& p) {
  std::printf("%s %s on image %zu at (%d,%d) %dx%d: B %.2f G %.2f R %.2f", what, vision::class_name(p.cls),
              p.image + 1, p.rect.x, p.rect.y, p.rect.width, p.rect.height, p.bgr[0], p.bgr[1], p.bgr[2]);
  if (p.tolerance) std::printf(", tolerance %.3g (takes in %.0f %% of the region)", *p.tolerance,
                               100.0 * vision::kRegionCoverFrac);
  std::printf("\n");
  std::fflush(stdout);
}

void print_report(const vision::ColourSet& set, const Response& image, const std::vector<cv::Mat>& images,
                  const std::vector<Pick>& picks) {
  const auto sep = vision::class_separation(set);
  if (!sep.empty()) std::printf("separation (nearest samples' distance over their tolerances; above 1: apart):\n");
  for (const auto& s : sep)
    std::printf("  %s - %s: %.2f%s\n", vision::class_name(s.a), vision::class_name(s.b), s.ratio,
                s.ratio <= 1.0 ? "  OVERLAP: pixels between them go to the nearer; click further apart" : "");
  if (picks.empty()) return;
  std::printf("each sample's pixels as the colours classify them:\n");
  const vision::ColourLut lut(set, image);
  for (const Pick& p : picks) {
    const vision::Coverage c = vision::coverage(lut, images.at(p.image), p.rect);
    std::printf("  %s on image %zu at (%d,%d) %dx%d:", vision::class_name(p.cls), p.image + 1, p.rect.x, p.rect.y,
                p.rect.width, p.rect.height);
    for (int k = 0; k <= vision::kNumClasses; ++k) {
      const long n = c.by_class[static_cast<std::size_t>(k)];
      if (n == 0) continue;
      const char* name = k == 0 ? "none" : vision::class_name(static_cast<vision::ColourClass>(k - 1));
      std::printf(" %.1f %% %s", 100.0 * static_cast<double>(n) / static_cast<double>(c.pixels), name);
    }
    std::printf("\n");
  }
  std::fflush(stdout);
}

}  // namespace robocop::cli
