// Glossy cylinders (highlight_join.h): the headlight's highlight stripe down a
// glossy cylinder is of no target colour and splits its blob in two; the two
// halves are one target. Two separate cylinders of one colour a few
// centimetres apart, dark floor or a lit grey wall between them, stay two.
// Frames drawn with drawn_cylinders.h at the mission's 320×240 and
// vision-eval's 640×480.
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "drawn_cylinders.h"
#include "vision/perception.h"

using namespace robocop;
using namespace robocop::vision;
using robocop::vision::drawn::Highlight;

namespace {

const cv::Scalar kFloor(8, 8, 8);
const cv::Scalar kRed(20, 22, 160), kGreen(30, 140, 35);

struct Stripe {
  const char* name;
  cv::Scalar bgr;
  double width_frac;
  int min_px;
  double centre_frac;
};

// Clipped white, clipped in one channel, only desaturated; a few pixels to a
// fifth of the width, in the middle and off it.
std::vector<Stripe> stripes_on(const cv::Scalar& base) {
  const bool red = base == kRed;
  const cv::Scalar desaturated = red ? cv::Scalar(200, 190, 230) : cv::Scalar(200, 230, 190);
  const cv::Scalar one_clipped = red ? cv::Scalar(215, 220, 255) : cv::Scalar(215, 255, 220);
  return {{"clipped white, a fifth, middle", {255, 255, 255}, 0.20, 1, 0.5},
          {"clipped white, 3 px, middle", {255, 255, 255}, 0.0, 3, 0.5},
          {"desaturated, a fifth, left of middle", desaturated, 0.20, 1, 0.38},
          {"desaturated, 2 px, right of middle", desaturated, 0.0, 2, 0.62},
          {"one channel clipped, a tenth, middle", one_clipped, 0.10, 1, 0.5}};
}

PerceptionOptions without_join() {
  PerceptionOptions o;
  o.targets.highlight.join = false;
  return o;
}

}  // namespace

TEST(HighlightJoin, AGlossyCylinderSplitByItsHighlightIsOneTarget) {
  Rng rng(41);
  int cases = 0, split_without = 0;
  double worst_error = 0.0, narrowest = 1.0;
  for (const auto& [width, height] : {std::pair{640, 480}, std::pair{320, 240}}) {
    const CameraModel cam = drawn::camera_of_size(width, height);
    Perception perception(default_colours(), cam);
    Perception unjoined(default_colours(), cam, without_join());
    for (const double near : {1.0, 2.5}) {
      for (const cv::Scalar& base : {kRed, kGreen}) {
        for (const Stripe& s : stripes_on(base)) {
          cv::Mat img(height, width, CV_8UC3, kFloor);
          const Highlight h{s.bgr, s.width_frac, s.min_px, s.centre_frac, true};
          const cv::Rect box = drawn::draw_shaded_cylinder(img, cam, near, 0.45 * width, base, h);
          drawn::add_noise(img, rng, 2.0);
          const std::string what = std::to_string(width) + "x" + std::to_string(height) + " at " +
                                   std::to_string(near) + " m, " + s.name + (base == kRed ? " on red" : " on green");
          ++cases;
          split_without += unjoined.process(img).size() >= 2;
          const auto targets = perception.process(img);
          ASSERT_EQ(targets.size(), 1u) << what;
          const Target& t = targets[0];
          EXPECT_EQ(t.kind, base == kRed ? ColourClass::Criminal : ColourClass::Hostage) << what;
          EXPECT_EQ(t.distance_source, DistanceSource::Height) << what;
          const double truth = near + cam.target_diameter_m / 2.0;
          worst_error = std::max(worst_error, std::abs(t.distance_m - truth) / truth);
          narrowest = std::min(narrowest, static_cast<double>(t.w) / box.width);
          // Measured: at most 1.87 % off (a row of a cylinder 2.5 m away at
          // 320×240 is 4 % of its height); margin 3.1 points. The whole width:
          // measured 1.000 of the drawn box at the least; margin 1 px.
          EXPECT_NEAR(t.distance_m, truth, 0.05 * truth) << what;
          EXPECT_GE(t.w, box.width - 1) << what;
        }
      }
    }
  }
  std::printf("  %d glossy cylinders: %d split in two without the join; worst distance error %.2f %%, narrowest box "
              "%.3f of the drawn one\n",
              cases, split_without, 100.0 * worst_error, narrowest);
  // Without the join most of them came out as two targets (measured: 40 of 40).
  EXPECT_GE(split_without, cases * 3 / 4);
}

TEST(HighlightJoin, TwoCylindersWithADarkOrLitGapBetweenThemStayTwo) {
  // Same colour, one distance, 1-5 cm apart; between them the dark floor, or
  // a lit grey wall just behind them — bright and grey as a highlight, but
  // two cylinders side by side are twice as wide as one.
  Rng rng(43);
  for (const auto& [width, height] : {std::pair{640, 480}, std::pair{320, 240}}) {
    const CameraModel cam = drawn::camera_of_size(width, height);
    Perception perception(default_colours(), cam);
    for (const double near : {1.0, 2.5}) {
      for (const double gap_m : {0.01, 0.03, 0.05}) {
        for (const bool wall : {false, true}) {
          cv::Mat img(height, width, CV_8UC3, kFloor);
          const double w = cam.width_rows_at(near);
          const double gap_px = gap_m * w / cam.target_diameter_m;
          const double left_x = 0.45 * width, right_x = left_x + w + gap_px;
          if (wall) {
            // From above the cylinders' tops to its own floor line, 15 cm behind their fronts.
            const int top = static_cast<int>(*cam.row_of(near, cam.target_height_m)) - 10;
            const int foot = static_cast<int>(*cam.row_of(near + 0.15, 0.0));
            img(cv::Rect(0, std::max(0, top), width, foot - std::max(0, top))).setTo(cv::Scalar(100, 100, 100));
          }
          drawn::draw_shaded_cylinder(img, cam, near, left_x, kRed);
          drawn::draw_shaded_cylinder(img, cam, near, right_x, kRed);
          drawn::add_noise(img, rng, 2.0);
          const std::string what = std::to_string(width) + "x" + std::to_string(height) + " at " +
                                   std::to_string(near) + " m, " + std::to_string(gap_m) + " m apart, " +
                                   (wall ? "a lit wall" : "the dark floor") + " between";
          const auto targets = perception.process(img);
          ASSERT_EQ(targets.size(), 2u) << what;
          const double truth = near + cam.target_diameter_m / 2.0;
          for (const Target& t : targets) {
            EXPECT_EQ(t.kind, ColourClass::Criminal) << what;
            EXPECT_NEAR(t.distance_m, truth, 0.05 * truth) << what;  // as above
          }
          EXPECT_NEAR(targets[0].cx, left_x, 0.15 * w) << what;
          EXPECT_NEAR(targets[1].cx, right_x, 0.15 * w) << what;
        }
      }
    }
  }
}
