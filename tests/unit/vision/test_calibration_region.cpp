// Calibration from drag-selected regions and the separation report
// (vision/calibration.h, vision/calibration_report.h), on drawn images whose
// spread is known.
#include <gtest/gtest.h>

#include "common/errors.h"
#include "common/rng.h"
#include "vision/calibration.h"
#include "vision/calibration_report.h"
#include "vision/colour_lut.h"

using namespace robocop::vision;

namespace {

// A 100x60 image: a red paint whose green channel ramps across the patch
// (shading that moves the chromaticity), on a dark grey floor.
cv::Mat ramped_red() {
  cv::Mat img(60, 100, CV_8UC3, cv::Scalar(20, 20, 20));
  for (int y = 10; y < 50; ++y)
    for (int x = 10; x < 90; ++x) {
      auto* p = img.ptr<std::uint8_t>(y) + 3 * x;
      p[0] = 20;
      p[1] = static_cast<std::uint8_t>(20 + (x - 10) / 2);  // 20..59
      p[2] = 200;
    }
  return img;
}

ColourSet linear_chroma() {
  ColourSet set;
  set.model = ModelKind::Chroma;
  set.tolerance = 0.07;
  return set;
}

}  // namespace

TEST(CalibrationRegion, ToleranceTakesInTheRegionsSpread) {
  const cv::Mat img = ramped_red();
  const ColourSet set = linear_chroma();
  const RegionSample r = sample_region(img, cv::Rect(10, 10, 80, 40), SampleStat::Mean, set, {false, 1.0});
  EXPECT_EQ(r.pixels, 3200);
  EXPECT_EQ(r.spread_pixels, 3200);
  EXPECT_NEAR(r.bgr[1], 39.5, 0.01);  // the mean of 20..59
  // By hand: the mean's green chromaticity is 39.5/259.5 = 0.1522; the 95th
  // percentile pixel (green 57) is at 57/277 = 0.2058, 0.0536 away, and with
  // R alike the L-inf distance is that less the noise widening 6/277 =
  // 0.0217: 0.032 — under the set's 0.07, which therefore stands.
  EXPECT_DOUBLE_EQ(r.tolerance, 0.07);
  // A tight set (0.01) learns the spread instead.
  ColourSet tight = set;
  tight.tolerance = 0.01;
  const RegionSample t = sample_region(img, cv::Rect(10, 10, 80, 40), SampleStat::Mean, tight, {false, 1.0});
  EXPECT_GT(t.tolerance, 0.025);
  EXPECT_LT(t.tolerance, 0.045);
  // Most of the region is then classified as the sample's class: 95 % less
  // the pixels at the tolerance's edge that the colour table's cells (4
  // levels a channel) move out — measured 2880 of 3200 (90 %); margin 2 %.
  add_sample(tight, ColourClass::Criminal, t.bgr, false, t.tolerance);
  const Coverage c = coverage(ColourLut(tight, {false, 1.0}), img, cv::Rect(10, 10, 80, 40));
  EXPECT_EQ(c.pixels, 3200);
  EXPECT_GE(c.by_class[1 + static_cast<int>(ColourClass::Criminal)], 0.88 * 3200);
  EXPECT_EQ(c.by_class[1 + static_cast<int>(ColourClass::Hostage)], 0);
}

TEST(CalibrationRegion, ClippedAndDarkPixelsTeachNoSpread) {
  cv::Mat img(20, 20, CV_8UC3, cv::Scalar(20, 30, 200));
  img(cv::Rect(0, 0, 20, 5)).setTo(cv::Scalar(255, 255, 255));  // a clipped highlight
  img(cv::Rect(0, 15, 20, 5)).setTo(cv::Scalar(1, 2, 3));        // below min_value
  const RegionSample r = sample_region(img, cv::Rect(0, 0, 20, 20), SampleStat::Mode, linear_chroma(), {false, 1.0});
  EXPECT_EQ(r.spread_pixels, 200);
  EXPECT_EQ(r.bgr[2], 200.0);
  EXPECT_DOUBLE_EQ(r.tolerance, 0.07);
}

TEST(CalibrationRegion, RegionOutsideTheImageIsAnInputError) {
  const cv::Mat img = ramped_red();
  const ColourSet set = linear_chroma();
  for (const cv::Rect r : {cv::Rect(90, 10, 20, 10), cv::Rect(-1, 0, 5, 5), cv::Rect(0, 0, 0, 5), cv::Rect(0, 55, 5, 6)})
    EXPECT_THROW(sample_region(img, r, SampleStat::Mean, set, {false, 1.0}), robocop::InputError) << r;
}

TEST(CalibrationRegion, RegionToleranceIsCapped) {
  // Noise of 60 levels: the spread would ask for more than any class should take.
  robocop::Rng rng(3);
  cv::Mat img(40, 40, CV_8UC3);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 120; ++x)
      img.ptr<std::uint8_t>(y)[x] = static_cast<std::uint8_t>(std::clamp(100.0 + rng.normal(0.0, 60.0), 0.0, 250.0));
  ColourSet set = linear_chroma();
  EXPECT_LE(sample_region(img, cv::Rect(0, 0, 40, 40), SampleStat::Mean, set, {false, 1.0}).tolerance, 0.15);
  set.model = ModelKind::Tutorial;
  set.tolerance = 10.0;
  EXPECT_LE(sample_region(img, cv::Rect(0, 0, 40, 40), SampleStat::Mean, set, {false, 1.0}).tolerance, 40.0);
}

TEST(CalibrationReport, SeparationOfTwoClassesAgainstTheirTolerances) {
  ColourSet set = linear_chroma();
  add_sample(set, ColourClass::Criminal, {20, 30, 200}, false);
  add_sample(set, ColourClass::Hostage, {40, 180, 30}, false);
  const auto sep = class_separation(set);
  ASSERT_EQ(sep.size(), 1u);
  EXPECT_EQ(sep[0].a, ColourClass::Criminal);
  EXPECT_EQ(sep[0].b, ColourClass::Hostage);
  // By hand: chromaticities (0.08, 0.12, 0.80) and (0.16, 0.72, 0.12); the
  // L-inf distance 0.68 over 0.07 + 0.07.
  EXPECT_NEAR(sep[0].ratio, (200.0 / 250.0 - 30.0 / 250.0) / 0.14, 1e-9);
  // Two near reds as criminal and hostage overlap: ratio at most 1.
  ColourSet near = linear_chroma();
  add_sample(near, ColourClass::Criminal, {20, 30, 200}, false);
  add_sample(near, ColourClass::Hostage, {25, 40, 200}, false);
  EXPECT_LE(class_separation(near)[0].ratio, 1.0);
}
