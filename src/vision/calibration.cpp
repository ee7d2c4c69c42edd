#include "vision/calibration.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"

namespace robocop::vision {

namespace {
constexpr int kMaxRadiusPx = 50;       // [px] a larger window is no longer one patch of one colour
constexpr double kMeanScale = 100.0;   // means are rounded to 1/this of a level: short, readable colours files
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
  std::array<double, 3> out{};
  if (stat == SampleStat::Mean) {
    double sum[3] = {0, 0, 0};
    long n = 0;
    for (int yy = y0; yy <= y1; ++yy) {
      const std::uint8_t* p = bgr.ptr<std::uint8_t>(yy);
      for (int xx = x0; xx <= x1; ++xx, ++n)
        for (int k = 0; k < 3; ++k) sum[k] += p[3 * xx + k];
    }
    for (int k = 0; k < 3; ++k) out[static_cast<std::size_t>(k)] = std::round(kMeanScale * sum[k] / static_cast<double>(n)) / kMeanScale;
  } else {
    int hist[3][256] = {};
    for (int yy = y0; yy <= y1; ++yy) {
      const std::uint8_t* p = bgr.ptr<std::uint8_t>(yy);
      for (int xx = x0; xx <= x1; ++xx)
        for (int k = 0; k < 3; ++k) ++hist[k][p[3 * xx + k]];
    }
    for (int k = 0; k < 3; ++k)
      out[static_cast<std::size_t>(k)] = static_cast<double>(std::max_element(hist[k], hist[k] + 256) - hist[k]);
  }
  return out;
}

void add_sample(ColourSet& set, ColourClass cls, const std::array<double, 3>& bgr, bool replace) {
  if (replace)
    set.samples.erase(std::remove_if(set.samples.begin(), set.samples.end(),
                                     [&](const ColourSample& s) { return s.cls == cls; }),
                      set.samples.end());
  set.samples.push_back(ColourSample{cls, bgr, std::nullopt, std::nullopt});
}

}  // namespace robocop::vision
