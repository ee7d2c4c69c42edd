#include "vision/edges.h"

#include <algorithm>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace robocop::vision {

void detect_edges(const cv::Mat& grey, int threshold, cv::Mat& out, EdgeNeighbourhood hood) {
  if (grey.type() != CV_8UC1) throw std::invalid_argument("detect_edges: expected a CV_8UC1 image");
  const int w = grey.cols, h = grey.rows;
  out.create(h, w, CV_8UC1);
  const bool ring = hood == EdgeNeighbourhood::Ring8;
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* up = y > 0 ? grey.ptr<std::uint8_t>(y - 1) : nullptr;
    const std::uint8_t* mid = grey.ptr<std::uint8_t>(y);
    const std::uint8_t* dn = y + 1 < h ? grey.ptr<std::uint8_t>(y + 1) : nullptr;
    std::uint8_t* o = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < w; ++x) {
      int lo = 255, hi = 0;
      const int xa = std::max(x - 1, 0), xb = std::min(x + 1, w - 1);
      for (int xx = xa; xx <= xb; ++xx) {
        if (up) {
          lo = std::min(lo, int{up[xx]});
          hi = std::max(hi, int{up[xx]});
        }
        if (dn) {
          lo = std::min(lo, int{dn[xx]});
          hi = std::max(hi, int{dn[xx]});
        }
        if (xx != x || !ring) {
          lo = std::min(lo, int{mid[xx]});
          hi = std::max(hi, int{mid[xx]});
        }
      }
      o[x] = (hi >= lo && hi - lo > threshold) ? 255 : 0;
    }
  }
}

void edges_bgr(const cv::Mat& bgr, int threshold, cv::Mat& grey_scratch, cv::Mat& out,
               EdgeNeighbourhood hood) {
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("edges_bgr: expected a CV_8UC3 image");
  cv::cvtColor(bgr, grey_scratch, cv::COLOR_BGR2GRAY);
  detect_edges(grey_scratch, threshold, out, hood);
}

}  // namespace robocop::vision
