// A hidden foot (targets.h, BlobSurroundings::foot_hidden): a criminal whose
// bottom rows are covered by something nearer — a grey box, a door jamb, a
// hostage lying on the floor in front — is ranged from its top row, checked
// against its width, and says so (DistanceSource::Top). A short red thing
// over a lit band that ends above where its foot would be, or painted on a
// wall whose floor line is where its foot would be, is no target.
// Frames drawn with drawn_cylinders.h; the occluder is drawn where the camera
// model puts it: from the row of the criminal's point at the hidden height
// (the occluder's top edge lies on that ray) down to its own floor contact.
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "drawn_cylinders.h"
#include "vision/perception.h"

using namespace robocop;
using namespace robocop::vision;

namespace {

const cv::Scalar kFloor(8, 8, 8);
const cv::Scalar kRed(20, 22, 160), kGreen(30, 140, 35), kGrey(110, 110, 110), kDoor(184, 97, 20);

// Covers the criminal (near surface near_m ahead, centred on centre_x) up to
// `hidden` of its height with an occluder `ahead_m` nearer, `width_m` wide.
void draw_occluder(cv::Mat& img, const CameraModel& cam, double near_m, double centre_x, double hidden,
                   double ahead_m, double width_m, const cv::Scalar& colour) {
  const double top = *cam.row_of(near_m, hidden * cam.target_height_m);
  const double foot = *cam.row_of(near_m - ahead_m, 0.0);
  const double half = cam.focal_px() * width_m / (near_m - ahead_m) / 2.0;
  const int y0 = static_cast<int>(std::lround(top)), y1 = std::min(img.rows, static_cast<int>(std::lround(foot)));
  const int x0 = std::max(0, static_cast<int>(std::lround(centre_x - half)));
  const int x1 = std::min(img.cols, static_cast<int>(std::lround(centre_x + half)));
  img(cv::Rect(x0, y0, x1 - x0, y1 - y0)).setTo(colour);
}

std::string name_of(int width, double near, double hidden, const char* by) {
  char s[128];
  std::snprintf(s, sizeof s, "%dpx wide, criminal at %.1f m, bottom %.0f %% hidden by %s", width, near, 100 * hidden, by);
  return s;
}

}  // namespace

TEST(HiddenFoot, ACriminalBehindANearerBoxOrDoorJambIsRangedFromItsTop) {
  Rng rng(51);
  double worst = 0.0;
  int cases = 0;
  for (const auto& [width, height] : {std::pair{640, 480}, std::pair{320, 240}}) {
    const CameraModel cam = drawn::camera_of_size(width, height);
    Perception perception(default_colours(), cam);
    for (const double near : {1.0, 1.5, 2.5}) {
      for (const double hidden : {0.3, 0.45, 0.6}) {
        for (const auto& [by, colour, width_m] : {std::tuple{"a grey box", kGrey, 0.3}, std::tuple{"a door jamb", kDoor, 0.2}}) {
          cv::Mat img(height, width, CV_8UC3, kFloor);
          const double x = 0.4 * width;
          drawn::draw_shaded_cylinder(img, cam, near, x, kRed);
          draw_occluder(img, cam, near, x, hidden, 0.25, width_m, colour);
          drawn::add_noise(img, rng, 2.0);
          const std::string what = name_of(width, near, hidden, by);
          const auto targets = perception.process(img);
          ASSERT_EQ(targets.size(), 1u) << what;
          const Target& t = targets[0];
          EXPECT_EQ(t.kind, ColourClass::Criminal) << what;
          EXPECT_EQ(t.distance_source, DistanceSource::Top) << what;
          const double truth = near + cam.target_diameter_m / 2.0;
          worst = std::max(worst, std::abs(t.distance_m - truth) / truth);
          // Measured at most 2.20 % off (at 320×240 and 2.5 m one row of
          // its top is about 2 % of the distance); margin 2.8 points.
          EXPECT_NEAR(t.distance_m, truth, 0.05 * truth) << what;
          ++cases;
        }
      }
    }
  }
  std::printf("  %d criminals with a hidden foot: worst distance error %.2f %%\n", cases, 100.0 * worst);
}

TEST(HiddenFoot, ACriminalBehindAHostageLyingInFrontIsRangedFromItsTop) {
  // A hostage knocked over lies 0.10 m high across the floor in front: at
  // two thirds of the criminal's distance its top edge hides the criminal's
  // lowest 30 %. The lying hostage is no upright cylinder (too wide).
  Rng rng(52);
  for (const auto& [width, height] : {std::pair{640, 480}, std::pair{320, 240}}) {
    const CameraModel cam = drawn::camera_of_size(width, height);
    Perception perception(default_colours(), cam);
    for (const double near : {1.2, 2.0}) {
      const double lying = near * 2.0 / 3.0, hidden = (cam.height_m - (cam.height_m - 0.10) * near / lying) / 0.25;
      cv::Mat img(height, width, CV_8UC3, kFloor);
      const double x = 0.55 * width;
      drawn::draw_shaded_cylinder(img, cam, near, x, kRed);
      draw_occluder(img, cam, near, x, hidden, near - lying, cam.target_height_m, kGreen);
      drawn::add_noise(img, rng, 2.0);
      const std::string what = name_of(width, near, hidden, "a lying hostage");
      const auto targets = perception.process(img);
      ASSERT_EQ(targets.size(), 1u) << what;
      EXPECT_EQ(targets[0].kind, ColourClass::Criminal) << what;
      EXPECT_EQ(targets[0].distance_source, DistanceSource::Top) << what;
      const double truth = near + cam.target_diameter_m / 2.0;
      EXPECT_NEAR(targets[0].distance_m, truth, 0.05 * truth) << what;  // as above
    }
  }
}

TEST(HiddenFoot, NothingNearerBelowMeansNoHiddenFoot) {
  // The top 55 % of a criminal at 1.5 m, then: a lit band that ends well
  // above where its foot would be (dark floor below: nothing stands in front
  // down to the foot), or a lit wall whose floor line is where its foot
  // would be (a patch painted on a wall, with nothing nearer).
  Rng rng(53);
  const CameraModel cam;
  Perception perception(default_colours(), cam);
  const double near = 1.5, x = 300;
  const int foot = static_cast<int>(std::lround(*cam.row_of(near, 0.0)));
  const int cut = static_cast<int>(std::lround(*cam.row_of(near, 0.45 * cam.target_height_m)));
  for (const bool to_the_foot : {false, true}) {
    cv::Mat img(480, 640, CV_8UC3, kFloor);
    const cv::Rect box = drawn::draw_shaded_cylinder(img, cam, near, x, kRed);
    const int band_end = to_the_foot ? foot : cut + (foot - cut) / 3;
    img(cv::Rect(0, to_the_foot ? 0 : cut, 640, band_end - (to_the_foot ? 0 : cut))).setTo(kGrey);
    drawn::draw_shaded_cylinder(img, cam, near, x, kRed);
    img(cv::Rect(box.x - 2, cut, box.width + 4, band_end - cut)).setTo(kGrey);
    drawn::add_noise(img, rng, 2.0);
    EXPECT_EQ(perception.process(img).size(), 0u) << (to_the_foot ? "a patch on a wall" : "a band ending above the foot");
  }
}
