// The tutorial's edge detector against a brute-force reference and OpenCV's
// 3×3 morphological gradient.
#include <algorithm>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "common/rng.h"
#include "vision/edges.h"

using namespace robocop;
using namespace robocop::vision;

namespace {
cv::Mat random_grey(Rng& rng, int w, int h) {
  cv::Mat g(h, w, CV_8UC1);
  const int smooth = rng.uniform_int(0, 2);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) g.ptr<std::uint8_t>(y)[x] = static_cast<std::uint8_t>(rng.uniform_int(0, 255));
  if (smooth) cv::GaussianBlur(g, g, {5, 5}, smooth * 1.5);
  return g;
}
}  // namespace

TEST(Edges, Square3x3EqualsThresholdedMorphologicalGradient) {
  Rng rng(5);
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  for (int trial = 0; trial < 200; ++trial) {
    const cv::Mat g = random_grey(rng, rng.uniform_int(1, 70), rng.uniform_int(1, 50));
    const int t = rng.uniform_int(0, 255);
    cv::Mat grad, expected, got;
    cv::morphologyEx(g, grad, cv::MORPH_GRADIENT, kernel);
    cv::threshold(grad, expected, t, 255, cv::THRESH_BINARY);
    detect_edges(g, t, got, EdgeNeighbourhood::Square3x3);
    ASSERT_EQ(cv::countNonZero(got != expected), 0) << "trial " << trial << " threshold " << t;
  }
}

TEST(Edges, Ring8IsTheTutorialsEightNeighbours) {
  Rng rng(6);
  for (int trial = 0; trial < 100; ++trial) {
    const cv::Mat g = random_grey(rng, rng.uniform_int(1, 40), rng.uniform_int(1, 30));
    const int t = rng.uniform_int(0, 120);
    cv::Mat got, square;
    detect_edges(g, t, got, EdgeNeighbourhood::Ring8);
    detect_edges(g, t, square, EdgeNeighbourhood::Square3x3);
    for (int y = 0; y < g.rows; ++y)
      for (int x = 0; x < g.cols; ++x) {
        int lo = 256, hi = -1;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            if (!dx && !dy) continue;
            const int yy = y + dy, xx = x + dx;
            if (yy < 0 || xx < 0 || yy >= g.rows || xx >= g.cols) continue;
            const int v = g.at<std::uint8_t>(yy, xx);
            lo = std::min(lo, v);
            hi = std::max(hi, v);
          }
        const int want = (hi >= 0 && hi - lo > t) ? 255 : 0;
        ASSERT_EQ(got.at<std::uint8_t>(y, x), want) << x << "," << y;
        // Leaving the centre out can only shrink the range.
        if (want) {
          EXPECT_EQ(square.at<std::uint8_t>(y, x), 255);
        }
      }
  }
}

TEST(Edges, StepEdgeIsFoundOnBothSides) {
  cv::Mat g(10, 10, CV_8UC1, cv::Scalar(20));
  g.colRange(5, 10).setTo(200);
  cv::Mat e;
  detect_edges(g, 50, e);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) EXPECT_EQ(e.at<std::uint8_t>(y, x), (x == 4 || x == 5) ? 255 : 0);
  detect_edges(g, 180, e);
  EXPECT_EQ(cv::countNonZero(e), 0);
}
