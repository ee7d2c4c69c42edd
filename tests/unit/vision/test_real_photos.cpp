// Detection on a real photograph: OpenCV's smarties.png (tests/data/README.md),
// calibrated the tutorial's way by one click on a red and one on a green
// sweet, with positions checked by hand in the image. The photograph and its
// clicks are read as sRGB, as every camera encodes them (`detect` and
// `calibrate` do so by default): read as linear light, the red sweets' whole
// colour comes out 6-9 degrees off the click's, and the object test
// (object_colour.h) rejects two of them.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "common/rng.h"
#include "vision/calibration.h"
#include "vision/image_io.h"
#include "vision/perception.h"

using namespace robocop::vision;

namespace {

// The photograph with its light scaled by `light` and sensor-like noise added
// (Gaussian, `sigma` levels per channel, fixed seed).
cv::Mat dimmed(const cv::Mat& img, double light, double sigma) {
  robocop::Rng rng(7);
  cv::Mat out(img.size(), CV_8UC3);
  for (int y = 0; y < img.rows; ++y) {
    const auto* s = img.ptr<std::uint8_t>(y);
    auto* d = out.ptr<std::uint8_t>(y);
    for (int i = 0; i < 3 * img.cols; ++i)
      d[i] = static_cast<std::uint8_t>(std::clamp(std::lround(s[i] * light + rng.normal(0.0, sigma)), 0l, 255l));
  }
  return out;
}

}  // namespace

TEST(RealPhotos, SmartiesRedAndGreenAfterTwoClicks) {
  const cv::Mat img = load_bgr_image(std::string(ROBOCOP_TEST_DATA) + "/smarties.png");
  ASSERT_EQ(img.cols, 413);
  ASSERT_EQ(img.rows, 356);
  ColourSet set;
  set.model = ModelKind::Chroma;
  set.samples_srgb = true;
  add_sample(set, ColourClass::Criminal, sample_at(img, 33, 228, 4, SampleStat::Mean), false);
  add_sample(set, ColourClass::Hostage, sample_at(img, 268, 117, 4, SampleStat::Mean), false);
  CameraModel cam;
  cam.width_px = img.cols;
  cam.height_px = img.rows;
  cam.response = {true, 1.0};
  PerceptionOptions po;
  po.targets.filter = ShapeFilter::Any;  // sweets are not cylinders
  po.targets.min_area = 1000;            // whole sweets (about 1700-2000 px each)
  Perception perception(set, cam, po);
  const auto found = perception.process(img);
  // Centres read off the image by hand: four red sweets, two whole green ones
  // (the third, cut by the bottom border, is under 1000 px); the blue, brown
  // and orange ones must not appear.
  const struct { ColourClass kind; double x, y; } want[] = {
      {ColourClass::Criminal, 32, 230}, {ColourClass::Criminal, 98, 261}, {ColourClass::Criminal, 218, 306},
      {ColourClass::Hostage, 269, 117}, {ColourClass::Criminal, 285, 214}, {ColourClass::Hostage, 387, 170}};
  ASSERT_EQ(found.size(), std::size(want));
  // Measured at most 1.72 px from the centres read by hand (through the
  // sRGB response the sweets' darkest rims carry less colour); margin 0.48 px.
  for (std::size_t i = 0; i < found.size(); ++i) {
    EXPECT_EQ(found[i].kind, want[i].kind) << i;
    EXPECT_NEAR(found[i].cx, want[i].x, 2.2) << i;
    EXPECT_NEAR(found[i].cy, want[i].y, 2.2) << i;
  }
  // The tutorial's BGR ± 10 box from the same clicks: the shaded and
  // highlighted parts of each sweet fall outside it, so it finds far less of
  // each sweet than the chroma model does.
  ColourSet box = set;
  box.model = ModelKind::Tutorial;
  box.tolerance = 10.0;
  Perception tutorial(box, cam, po);
  tutorial.process(img);
  int chroma_px = 0, box_px = 0;
  for (const auto& b : perception.blobs_of(ColourClass::Criminal)) chroma_px += b.area;
  for (const auto& b : tutorial.blobs_of(ColourClass::Criminal)) box_px += b.area;
  EXPECT_LE(box_px, 0.65 * chroma_px);  // measured 0.614 (5362 of 8736 px); margin 3.6 points
  RecordProperty("criminal_px_chroma", chroma_px);
  RecordProperty("criminal_px_tutorial", box_px);
}

TEST(RealPhotos, SmartiesStillFoundWhenTheLightDims) {
  // Calibrated on the photograph as taken, then shown it at half and a
  // quarter of the light with noise: the chroma model must find the same six
  // sweets in the same places; the tutorial's box from the same clicks finds
  // none of them whole.
  const cv::Mat img = load_bgr_image(std::string(ROBOCOP_TEST_DATA) + "/smarties.png");
  ColourSet set;
  set.model = ModelKind::Chroma;
  set.samples_srgb = true;
  add_sample(set, ColourClass::Criminal, sample_at(img, 33, 228, 4, SampleStat::Mean), false);
  add_sample(set, ColourClass::Hostage, sample_at(img, 268, 117, 4, SampleStat::Mean), false);
  ColourSet box = set;
  box.model = ModelKind::Tutorial;
  box.tolerance = 10.0;
  CameraModel cam;
  cam.width_px = img.cols;
  cam.height_px = img.rows;
  cam.response = {true, 1.0};
  PerceptionOptions po;
  po.targets.filter = ShapeFilter::Any;
  po.targets.min_area = 1000;
  Perception perception(set, cam, po), tutorial(box, cam, po);
  const struct { ColourClass kind; double x, y; } want[] = {
      {ColourClass::Criminal, 32, 230}, {ColourClass::Criminal, 98, 261}, {ColourClass::Criminal, 218, 306},
      {ColourClass::Hostage, 269, 117}, {ColourClass::Criminal, 285, 214}, {ColourClass::Hostage, 387, 170}};
  for (double light : {0.5, 0.25}) {
    const cv::Mat dark = dimmed(img, light, 2.0);
    const auto found = perception.process(dark);
    ASSERT_EQ(found.size(), std::size(want)) << "light " << light;
    // Measured at most 3.57 px (cx) and 6.11 px (cy) from the centres read
    // by hand, at a quarter of the light: the sRGB levels scaled by 1/4 are
    // a twentieth of the light, and each sweet's shaded lower half falls
    // under the colours' min_value, lifting its centroid; margins 0.45 px.
    for (std::size_t i = 0; i < found.size(); ++i) {
      EXPECT_EQ(found[i].kind, want[i].kind) << i << " at light " << light;
      EXPECT_NEAR(found[i].cx, want[i].x, 4.0) << i << " at light " << light;
      EXPECT_NEAR(found[i].cy, want[i].y, 6.6) << i << " at light " << light;
    }
    EXPECT_EQ(tutorial.process(dark).size(), 0u) << "light " << light;
  }
}
