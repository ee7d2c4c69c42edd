#include "stereo/disparity.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <limits>

namespace robocop::stereo {

double DisparityRefiner::cost(const cv::Mat& left, const cv::Mat& right, int offset, int row_step) const {
  // Left column u compares right column u + offset.
  const int u0 = std::max(0, -offset), u1 = std::min(left.cols, right.cols - offset);
  if (2 * (u1 - u0) < left.cols) return std::numeric_limits<double>::infinity();
  const int ch = left.channels();
  long sum = 0, count = 0;
  for (int y = 0; y < left.rows; y += row_step) {
    const std::uint8_t* l = left.ptr<std::uint8_t>(y);
    const std::uint8_t* r = right.ptr<std::uint8_t>(y) + offset * ch;
    int row = 0;
    for (int i = u0 * ch; i < u1 * ch; ++i) row += std::abs(static_cast<int>(l[i]) - static_cast<int>(r[i]));
    sum += row;
    count += (u1 - u0) * ch;
  }
  return static_cast<double>(sum) / static_cast<double>(count);
}

DisparityResult DisparityRefiner::refine(const cv::Mat& left, int left_x, const cv::Mat& right,
                                                        int right_x, int s_lo, int s_hi) {
  if (left.empty() || right.empty() || left.rows != right.rows || left.type() != right.type() ||
      left.depth() != CV_8U || s_hi - s_lo < 2)
    return {false, "no patches to compare", 0.0, 0.0};
  const int row_step = std::max(1, left.rows / std::max(1, options_.max_rows));  // the caller bounds the rows
  costs_.resize(static_cast<std::size_t>(s_hi - s_lo + 1));
  int best = -1;
  for (int s = s_lo; s <= s_hi; ++s) {
    // Left column u is rectified column left_x + u; shifted by s it is right column left_x + u − s − right_x.
    const double c = cost(left, right, left_x - s - right_x, row_step);
    costs_[static_cast<std::size_t>(s - s_lo)] = c;
    if (c < std::numeric_limits<double>::infinity() && (best < 0 || c < costs_[static_cast<std::size_t>(best)]))
      best = s - s_lo;
  }
  if (best <= 0 || best >= s_hi - s_lo) return {false, "no disparity minimum within the search", 0.0, 0.0};
  const double cm = costs_[static_cast<std::size_t>(best - 1)], c0 = costs_[static_cast<std::size_t>(best)],
               cp = costs_[static_cast<std::size_t>(best + 1)];
  if (cm == std::numeric_limits<double>::infinity() || cp == std::numeric_limits<double>::infinity())
    return {false, "no disparity minimum within the search", 0.0, 0.0};
  if (!(c0 <= options_.max_cost_levels)) return {false, "the boxes differ (occluded in one view)", 0.0, c0};
  // Equiangular fit: a mean absolute difference is V-shaped about its
  // minimum, so two lines of opposite slope through the three costs meet there.
  const double rise = std::max(cm, cp) - c0;
  const double offset = rise > 0.0 ? 0.5 * (cm - cp) / rise : 0.0;
  return DisparityResult{true, "", s_lo + best + offset, c0};
}

}  // namespace robocop::stereo
