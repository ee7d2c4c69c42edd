#include "vision/calibration.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/errors.h"

namespace robocop::vision {

namespace {
constexpr int kMaxRadiusPx = 50;       // [px] a larger window is no longer one patch of one colour
constexpr double kMeanScale = 100.0;   // means are rounded to 1/this of a level: short, readable colours files
// A region's tolerance at most this: wider, a chroma class reaches the grey
// of the walls (0.07 is the default; 0.15 still leaves a saturated paint
// nearer its own colour than grey) and a tutorial box half the colour cube.
constexpr double kMaxRegionToleranceChroma = 0.15;
constexpr double kMaxRegionToleranceLevels = 40.0;  // [levels]

// A region's mean (rounded to 1/kMeanScale) or per-channel mode.
std::array<double, 3> region_stat(const cv::Mat& bgr, const cv::Rect& r, SampleStat stat) {
  std::array<double, 3> out{};
  if (stat == SampleStat::Mean) {
    double sum[3] = {0, 0, 0};
    for (int yy = r.y; yy < r.y + r.height; ++yy) {
      const std::uint8_t* p = bgr.ptr<std::uint8_t>(yy);
      for (int xx = r.x; xx < r.x + r.width; ++xx)
        for (int k = 0; k < 3; ++k) sum[k] += p[3 * xx + k];
    }
    const double n = static_cast<double>(r.width) * r.height;
    for (std::size_t k = 0; k < 3; ++k) out[k] = std::round(kMeanScale * sum[k] / n) / kMeanScale;
    return out;
  }
  std::vector<std::array<int, 256>> hist(3, std::array<int, 256>{});
  for (int yy = r.y; yy < r.y + r.height; ++yy) {
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(yy);
    for (int xx = r.x; xx < r.x + r.width; ++xx)
      for (std::size_t k = 0; k < 3; ++k) ++hist[k][p[3 * xx + k]];
  }
  for (std::size_t k = 0; k < 3; ++k)
    out[k] = static_cast<double>(std::max_element(hist[k].begin(), hist[k].end()) - hist[k].begin());
  return out;
}

// For each pixel of `r` that carries colour (bright enough, no channel
// clipped), the tolerance the model needs to take it in around `colour`.
std::vector<double> spread_of(const cv::Mat& bgr, const cv::Rect& r, const std::array<double, 3>& colour,
                              const ColourSet& set, const Response& response) {
  std::vector<double> need;
  need.reserve(static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height));
  double c_lin[3], c_sum = 0.0;
  for (std::size_t k = 0; k < 3; ++k) c_sum += c_lin[k] = linear_level(response, colour[k]);
  std::array<double, 256> lin{};  // raw level -> linear level, decoded once
  for (std::size_t v = 0; v < 256; ++v) lin[v] = linear_level(response, static_cast<double>(v));
  for (int yy = r.y; yy < r.y + r.height; ++yy) {
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(yy);
    for (int xx = r.x; xx < r.x + r.width; ++xx) {
      const std::uint8_t* q = p + 3 * xx;
      if (std::max({q[0], q[1], q[2]}) >= set.saturation) continue;
      if (set.model == ModelKind::Tutorial) {
        double d = 0.0;
        for (std::size_t k = 0; k < 3; ++k) d = std::max(d, std::abs(q[k] - colour[k]));
        need.push_back(d);
        continue;
      }
      double x[3], sum = 0.0;
      for (std::size_t k = 0; k < 3; ++k) sum += x[k] = lin[q[k]];
      if (std::max({x[0], x[1], x[2]}) < set.min_value || sum <= 0.0 || c_sum <= 0.0) continue;
      double d = 0.0;
      for (std::size_t k = 0; k < 3; ++k) d = std::max(d, std::abs(x[k] / sum - c_lin[k] / c_sum));
      need.push_back(std::max(0.0, d - set.noise_margin / sum));
    }
  }
  return need;
}

}  // namespace

const char* sample_stat_name(SampleStat s) { return s == SampleStat::Mean ? "mean" : "mode"; }

std::array<double, 3> sample_at(const cv::Mat& bgr, int x, int y, int radius, SampleStat stat) {
  if (bgr.type() != CV_8UC3) throw InputError("calibration: expected an 8-bit BGR image");
  if (x < 0 || y < 0 || x >= bgr.cols || y >= bgr.rows)
    throw InputError("click at (" + std::to_string(x) + "," + std::to_string(y) + ") is outside the " +
                     std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                     " image (expected 0 <= x < " + std::to_string(bgr.cols) + ", 0 <= y < " +
                     std::to_string(bgr.rows) + ")");
  if (radius < 0 || radius > kMaxRadiusPx)
    throw InputError("sample radius " + std::to_string(radius) + " is out of range (expected 0.." +
                     std::to_string(kMaxRadiusPx) + ")");
  const int x0 = std::max(x - radius, 0), x1 = std::min(x + radius, bgr.cols - 1);
  const int y0 = std::max(y - radius, 0), y1 = std::min(y + radius, bgr.rows - 1);
  return region_stat(bgr, cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1), stat);
}

RegionSample sample_region(const cv::Mat& bgr, const cv::Rect& r, SampleStat stat, const ColourSet& set,
                           const Response& response) {
  if (bgr.type() != CV_8UC3) throw InputError("calibration: expected an 8-bit BGR image");
  if (r.width <= 0 || r.height <= 0 || r.x < 0 || r.y < 0 || r.x + r.width > bgr.cols || r.y + r.height > bgr.rows)
    throw InputError("region " + std::to_string(r.x) + "," + std::to_string(r.y) + " " + std::to_string(r.width) +
                     "x" + std::to_string(r.height) + " is not inside the " + std::to_string(bgr.cols) + "x" +
                     std::to_string(bgr.rows) + " image (expected a non-empty rectangle within it)");
  RegionSample out;
  out.bgr = region_stat(bgr, r, stat);
  out.pixels = static_cast<long>(r.width) * r.height;
  std::vector<double> need = spread_of(bgr, r, out.bgr, set, response);
  out.spread_pixels = static_cast<long>(need.size());
  const double cap = set.model == ModelKind::Tutorial ? kMaxRegionToleranceLevels : kMaxRegionToleranceChroma;
  double t = set.tolerance;
  if (!need.empty()) {
    const auto k = static_cast<std::size_t>(std::ceil(kRegionCoverFrac * static_cast<double>(need.size()))) - 1;
    std::nth_element(need.begin(), need.begin() + static_cast<std::ptrdiff_t>(k), need.end());
    t = std::max(t, need[k]);
  }
  out.tolerance = std::min(t, std::max(cap, set.tolerance));
  return out;
}

void add_sample(ColourSet& set, ColourClass cls, const std::array<double, 3>& bgr, bool replace,
                std::optional<double> tolerance) {
  if (replace)
    set.samples.erase(std::remove_if(set.samples.begin(), set.samples.end(),
                                     [&](const ColourSample& s) { return s.cls == cls; }),
                      set.samples.end());
  set.samples.push_back(ColourSample{cls, bgr, tolerance, std::nullopt});
}

}  // namespace robocop::vision
