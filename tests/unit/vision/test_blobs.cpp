// Blobs against cv::connectedComponentsWithStats on random multi-class masks.
#include <algorithm>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "common/rng.h"
#include "vision/blobs.h"

using namespace robocop;
using namespace robocop::vision;

namespace {

struct Stat {
  int x, y, w, h, area;
  double cx, cy;
  bool operator<(const Stat& o) const { return std::tie(y, x, w, h, area) < std::tie(o.y, o.x, o.w, o.h, o.area); }
};

// A random class image: blobs of rectangles and ellipses of random classes
// over salt noise, so shapes touch diagonally, nest and merge.
cv::Mat random_classes(Rng& rng, int w, int h) {
  cv::Mat m(h, w, CV_8UC1, cv::Scalar(0));
  const int shapes = rng.uniform_int(0, 30);
  for (int i = 0; i < shapes; ++i) {
    const auto bit = static_cast<std::uint8_t>(1u << rng.uniform_int(0, 3));
    const cv::Point c(rng.uniform_int(0, w - 1), rng.uniform_int(0, h - 1));
    const cv::Size s(rng.uniform_int(1, w / 3 + 1), rng.uniform_int(1, h / 3 + 1));
    if (rng.chance(0.5))
      cv::rectangle(m, cv::Rect(c, s), cv::Scalar(bit), -1);
    else
      cv::ellipse(m, c, s, rng.uniform(0, 180), 0, 360, cv::Scalar(bit), -1);
  }
  const double salt = rng.uniform(0.0, 0.3);
  for (int y = 0; y < h; ++y) {
    auto* p = m.ptr<std::uint8_t>(y);
    for (int x = 0; x < w; ++x)
      if (rng.chance(salt)) p[x] = static_cast<std::uint8_t>(rng.chance(0.3) ? 0 : 1u << rng.uniform_int(0, 3));
  }
  return m;
}

std::vector<Stat> opencv_blobs(const cv::Mat& classes, std::uint8_t bit, int min_area) {
  cv::Mat mask = (classes == bit), labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<Stat> out;
  for (int i = 1; i < n; ++i) {
    const int* s = stats.ptr<int>(i);
    if (s[cv::CC_STAT_AREA] < min_area) continue;
    out.push_back({s[cv::CC_STAT_LEFT], s[cv::CC_STAT_TOP], s[cv::CC_STAT_WIDTH], s[cv::CC_STAT_HEIGHT],
                   s[cv::CC_STAT_AREA], centroids.at<double>(i, 0), centroids.at<double>(i, 1)});
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Stat> our_blobs(const Segmenter& seg, std::uint8_t bit) {
  std::vector<Stat> out;
  for (const Blob& b : seg.blobs())
    if (class_bit(b.cls) == bit) out.push_back({b.x, b.y, b.w, b.h, b.area, b.cx, b.cy});
  std::sort(out.begin(), out.end());
  return out;
}

void expect_same(const std::vector<Stat>& got, const std::vector<Stat>& want, int trial) {
  ASSERT_EQ(got.size(), want.size()) << "trial " << trial;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].x, want[i].x) << "trial " << trial << " blob " << i;
    EXPECT_EQ(got[i].y, want[i].y);
    EXPECT_EQ(got[i].w, want[i].w);
    EXPECT_EQ(got[i].h, want[i].h);
    EXPECT_EQ(got[i].area, want[i].area);
    EXPECT_NEAR(got[i].cx, want[i].cx, 1e-9);
    EXPECT_NEAR(got[i].cy, want[i].cy, 1e-9);
  }
}

}  // namespace

TEST(Blobs, MatchConnectedComponentsOnRandomMasks) {
  Rng rng(42);
  Segmenter seg;
  for (int trial = 0; trial < 300; ++trial) {
    const int w = rng.uniform_int(1, 120), h = rng.uniform_int(1, 90);
    const cv::Mat classes = random_classes(rng, w, h);
    const int min_area = rng.chance(0.5) ? 1 : rng.uniform_int(1, 20);
    seg.process_classes(classes, {min_area, false});
    for (int c = 0; c < kNumClasses; ++c) {
      const auto bit = class_bit(static_cast<ColourClass>(c));
      expect_same(our_blobs(seg, bit), opencv_blobs(classes, bit, min_area), trial);
    }
  }
}

TEST(Blobs, BlobsComeInRasterOrderWithTheirRuns) {
  Rng rng(7);
  Segmenter seg;
  const cv::Mat classes = random_classes(rng, 200, 150);
  seg.process_classes(classes, {1, false});
  int prev = -1;
  long pixels = 0;
  for (const Blob& b : seg.blobs()) {
    const auto runs = seg.runs_of(b);
    ASSERT_FALSE(runs.empty());
    const int first = runs[0].y * 200 + runs[0].x0;
    EXPECT_GT(first, prev);
    prev = first;
    int area = 0;
    for (const vision::Run& r : runs) {
      EXPECT_EQ(r.bit, class_bit(b.cls));
      area += r.x1 - r.x0;
    }
    EXPECT_EQ(area, b.area);
    pixels += area;
  }
  EXPECT_EQ(pixels, cv::countNonZero(classes));
}

TEST(Blobs, OpeningEqualsMorphologyExPerClass) {
  Rng rng(3);
  Segmenter seg;
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  for (int trial = 0; trial < 100; ++trial) {
    const int w = rng.uniform_int(1, 100), h = rng.uniform_int(1, 80);
    const cv::Mat classes = random_classes(rng, w, h);
    seg.process_classes(classes, {1, true});
    cv::Mat expected(h, w, CV_8UC1, cv::Scalar(0));
    for (int c = 0; c < kNumClasses; ++c) {
      const auto bit = class_bit(static_cast<ColourClass>(c));
      cv::Mat mask = (classes == bit), opened;
      cv::morphologyEx(mask, opened, cv::MORPH_OPEN, kernel);
      expected.setTo(cv::Scalar(bit), opened);
    }
    ASSERT_EQ(cv::countNonZero(seg.classes() != expected), 0) << "trial " << trial;
    for (int c = 0; c < kNumClasses; ++c) {
      const auto bit = class_bit(static_cast<ColourClass>(c));
      expect_same(our_blobs(seg, bit), opencv_blobs(expected, bit, 1), trial);
    }
  }
}

TEST(Blobs, FusedPassOnAFrameEqualsLabellingItsClassImage) {
  ColourSet set = default_colours();
  ColourLut lut(set);
  Rng rng(11);
  cv::Mat frame(97, 131, CV_8UC3);
  for (int y = 0; y < frame.rows; ++y) {
    auto* p = frame.ptr<std::uint8_t>(y);
    for (int i = 0; i < 3 * frame.cols; ++i) p[i] = static_cast<std::uint8_t>(rng.uniform_int(0, 255));
  }
  cv::rectangle(frame, cv::Rect(10, 10, 30, 50), cv::Scalar(40, 40, 200), -1);
  Segmenter fused, plain;
  fused.process(frame, lut, {1, false});
  cv::Mat classes;
  lut.classify_image(frame, classes);
  plain.process_classes(classes, {1, false});
  ASSERT_EQ(fused.blobs().size(), plain.blobs().size());
  EXPECT_EQ(cv::countNonZero(fused.classes() != classes), 0);
}

TEST(Blobs, FusedPassSkippingLonePixelsMatchesConnectedComponents) {
  // Dark frames with lone coloured specks, pairs of touching specks, empty
  // rows and a cylinder: with min_area >= 2 the fused pass skips pixels that
  // have no neighbour of their class, and every blob of 2 pixels or more
  // still matches OpenCV's, while the class image keeps the specks.
  const ColourLut lut(default_colours());
  Rng rng(17);
  Segmenter seg;
  for (int trial = 0; trial < 60; ++trial) {
    const int w = rng.uniform_int(2, 140), h = rng.uniform_int(2, 100);
    cv::Mat frame(h, w, CV_8UC3, cv::Scalar(3, 3, 3));
    const cv::Scalar colours[] = {{40, 40, 200}, {40, 200, 40}, {220, 220, 220}};
    for (int k = rng.uniform_int(0, w * h / 8); k > 0; --k) {
      const cv::Point at(rng.uniform_int(0, w - 1), rng.uniform_int(0, h - 1));
      const cv::Scalar& c = colours[rng.uniform_int(0, 2)];
      frame.at<cv::Vec3b>(at) = cv::Vec3b(static_cast<std::uint8_t>(c[0]), static_cast<std::uint8_t>(c[1]),
                                          static_cast<std::uint8_t>(c[2]));
      if (rng.chance(0.3)) {  // a touching neighbour, diagonal or straight
        const cv::Point next(std::clamp(at.x + rng.uniform_int(-1, 1), 0, w - 1),
                             std::clamp(at.y + rng.uniform_int(-1, 1), 0, h - 1));
        frame.at<cv::Vec3b>(next) = frame.at<cv::Vec3b>(at);
      }
    }
    if (rng.chance(0.5)) cv::rectangle(frame, cv::Rect(w / 4, h / 4, w / 3 + 1, h / 2 + 1), colours[0], -1);
    if (h > 4) frame.rowRange(h / 2, h / 2 + 2).setTo(cv::Scalar(3, 3, 3));  // two empty rows
    const int min_area = rng.uniform_int(2, 6);
    seg.process(frame, lut, {min_area, false});
    cv::Mat classes;
    lut.classify_image(frame, classes);
    ASSERT_EQ(cv::countNonZero(seg.classes() != classes), 0) << "trial " << trial;
    for (int c = 0; c < kNumClasses; ++c) {
      const auto bit = class_bit(static_cast<ColourClass>(c));
      expect_same(our_blobs(seg, bit), opencv_blobs(classes, bit, min_area), trial);
    }
  }
}

TEST(Blobs, EmptyAndFullImages) {
  Segmenter seg;
  seg.process_classes(cv::Mat(5, 7, CV_8UC1, cv::Scalar(0)), {1, false});
  EXPECT_TRUE(seg.blobs().empty());
  seg.process_classes(cv::Mat(5, 7, CV_8UC1, cv::Scalar(2)), {1, false});
  ASSERT_EQ(seg.blobs().size(), 1u);
  EXPECT_EQ(seg.blobs()[0].area, 35);
  EXPECT_EQ(seg.blobs()[0].cls, ColourClass::Hostage);
  EXPECT_DOUBLE_EQ(seg.blobs()[0].cx, 3.0);
  EXPECT_DOUBLE_EQ(seg.blobs()[0].cy, 2.0);
}
