#include "vision/calibration_report.h"

#include <algorithm>
#include <cmath>
#include <limits>


namespace robocop::vision {

namespace {

// A sample's distance to another in the model's metric.
double sample_distance(const ColourSet& set, const ColourSample& p, const ColourSample& q) {
  double d = 0.0;
  if (set.model == ModelKind::Tutorial) {
    for (std::size_t k = 0; k < 3; ++k) d = std::max(d, std::abs(p.bgr[k] - q.bgr[k]));
    return d;
  }
  double x[3], y[3], sx = 0.0, sy = 0.0;
  for (std::size_t k = 0; k < 3; ++k) {
    sx += x[k] = linear_level(set.samples_response(), p.bgr[k]);
    sy += y[k] = linear_level(set.samples_response(), q.bgr[k]);
  }
  if (sx <= 0.0 || sy <= 0.0) return 0.0;
  for (std::size_t k = 0; k < 3; ++k) d = std::max(d, std::abs(x[k] / sx - y[k] / sy));
  return d;
}

}  // namespace

std::vector<Separation> class_separation(const ColourSet& set) {
  std::vector<Separation> out;
  if (set.model == ModelKind::Bands) return out;
  for (int a = 0; a < kNumClasses; ++a)
    for (int b = a + 1; b < kNumClasses; ++b) {
      double best = std::numeric_limits<double>::infinity();
      for (const ColourSample& p : set.samples)
        for (const ColourSample& q : set.samples) {
          if (static_cast<int>(p.cls) != a || static_cast<int>(q.cls) != b) continue;
          const double tol = p.tolerance.value_or(set.tolerance) + q.tolerance.value_or(set.tolerance);
          best = std::min(best, tol > 0.0 ? sample_distance(set, p, q) / tol : std::numeric_limits<double>::infinity());
        }
      if (std::isfinite(best)) out.push_back({static_cast<ColourClass>(a), static_cast<ColourClass>(b), best});
    }
  return out;
}

Coverage coverage(const ColourLut& lut, const cv::Mat& bgr, const cv::Rect& r) {
  Coverage c;
  const cv::Rect in = r & cv::Rect(0, 0, bgr.cols, bgr.rows);
  for (int y = in.y; y < in.y + in.height; ++y) {
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(y);
    for (int x = in.x; x < in.x + in.width; ++x) {
      const std::uint8_t bits = lut.lookup(p[3 * x], p[3 * x + 1], p[3 * x + 2]);
      int slot = 0;
      for (int k = 0; k < kNumClasses; ++k)
        if (bits & class_bit(static_cast<ColourClass>(k))) slot = 1 + k;
      ++c.by_class[static_cast<std::size_t>(slot)];
      ++c.pixels;
    }
  }
  return c;
}

}  // namespace robocop::vision
