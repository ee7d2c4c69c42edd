// The camera's sensor and encoder (camera_sensor.h) and the renderer's
// highlights and paints: what a real camera does to the light, each part
// checked where it shows.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/core.hpp>

#include "common/colour_space.h"
#include "sim/camera_renderer.h"
#include "sim/camera_sensor.h"
#include "sim_fixtures.h"

namespace robocop::sim {
namespace {

using testing::empty_room;
using testing::room_centre;

// One row of n pixels, all at `level` (B = G = R), with no noise.
std::vector<std::uint8_t> quantise_flat(CameraSensor& s, float level, int n = 8) {
  std::vector<float> lin(static_cast<size_t>(3 * n), level), noise(static_cast<size_t>(3 * n), 0.0f);
  std::vector<std::uint8_t> out(static_cast<size_t>(3 * n));
  s.quantise_row(lin.data(), noise.data(), out.data(), 3 * n);
  return out;
}

TEST(CameraSensor, LinearResponseRoundsAsTheOldRenderer) {
  robot::CameraParams cam;  // linear by default
  CameraSensor s(cam, Lighting{});
  for (float l : {0.0f, 0.49f, 0.5f, 17.3f, 254.6f, 300.0f, -4.0f}) {
    const int want = static_cast<int>(std::clamp(l + 0.5f, 0.0f, 255.0f));
    EXPECT_EQ(quantise_flat(s, l)[0], want) << l;
  }
}

TEST(CameraSensor, SrgbResponseEncodesEachLevel) {
  robot::CameraParams cam;
  cam.srgb = true;
  CameraSensor s(cam, Lighting{});
  // Middle grey (18 % of full scale) encodes to 118 in sRGB; black and white stay.
  EXPECT_EQ(quantise_flat(s, 0.18f * 255.0f)[0], static_cast<int>(std::lround(255.0 * srgb_encode(0.18))));
  EXPECT_EQ(quantise_flat(s, 0.0f)[0], 0);
  EXPECT_EQ(quantise_flat(s, 255.0f)[0], 255);
  int prev = -1;  // monotone
  for (float l = 0.0f; l <= 255.0f; l += 0.25f) {
    const int v = quantise_flat(s, l)[0];
    EXPECT_GE(v, prev);
    prev = v;
  }
}

TEST(CameraSensor, AutoExposureReachesMiddleGreyWithItsLag) {
  robot::CameraParams cam;
  cam.auto_exposure = true;
  cam.rate_hz = 30.0;
  cam.exposure_lag_s = 0.5;
  CameraSensor s(cam, Lighting{});
  const float dark = 10.0f;  // a dim scene: middle grey wants 4.6x
  const int n = 8;
  (void)quantise_flat(s, dark, n);
  s.end_frame(n);
  // After one frame at 30 Hz with a 0.5 s lag, the gain moved 1 - exp(-1/15) of the way (in log).
  const double want = 0.18 * 255.0 / dark;
  EXPECT_NEAR(std::log(s.exposure_gain()), (1.0 - std::exp(-1.0 / 15.0)) * std::log(want), 1e-9);
  for (int f = 0; f < 300; ++f) {
    (void)quantise_flat(s, dark, n);
    s.end_frame(n);
  }
  EXPECT_NEAR(s.exposure_gain(), want, 1e-3 * want);
  EXPECT_NEAR(quantise_flat(s, dark, n)[0], 0.18 * 255.0, 1.0);
}

TEST(CameraSensor, GreyWorldWhiteBalanceEvensTheChannels) {
  robot::CameraParams cam;
  cam.auto_white_balance = true;
  cam.white_balance_lag_s = 0.0;  // at once
  CameraSensor s(cam, Lighting{});
  std::vector<float> lin{40.0f, 80.0f, 120.0f}, noise(3, 0.0f);  // B G R: a warm cast
  std::vector<std::uint8_t> out(3);
  s.quantise_row(lin.data(), noise.data(), out.data(), 3);
  s.end_frame(1);
  s.quantise_row(lin.data(), noise.data(), out.data(), 3);
  EXPECT_EQ(out[0], 80);
  EXPECT_EQ(out[1], 80);
  EXPECT_EQ(out[2], 80);
}

TEST(CameraSensor, MotionBlurSpreadsAnEdgeAlongTheRows) {
  robot::CameraParams cam;
  cam.exposure_time_s = 1.0 / 30.0;
  CameraSensor s(cam, Lighting{});
  cv::Mat img(4, 64, CV_8UC3, cv::Scalar::all(0));
  img.colRange(32, 64).setTo(cv::Scalar::all(240));
  cv::Mat still = img.clone();
  s.finish(still, 0.0, 300.0);
  EXPECT_EQ(cv::norm(still, img, cv::NORM_INF), 0.0);  // no turning, no blur
  s.finish(img, 3.0, 300.0);  // 3 rad/s · 1/30 s · 300 px = 30 px
  const auto* row = img.ptr<std::uint8_t>(1);
  EXPECT_GT(row[3 * 24], 0);         // light reaches back across the edge
  EXPECT_LT(row[3 * 40], 240);
  EXPECT_EQ(row[3 * 2], 0);          // but not beyond half the blur's length
}

TEST(CameraSensor, JpegChangesTheFrameLikeAStream) {
  robot::CameraParams cam;
  cam.jpeg_quality = 80;
  CameraSensor s(cam, Lighting{});
  cv::Mat img(48, 64, CV_8UC3);
  cv::randu(img, 0, 255);
  cv::Mat copy = img.clone();
  s.finish(copy, 0.0, 300.0);
  EXPECT_GT(cv::norm(copy, img, cv::NORM_L1), 0.0);
  EXPECT_EQ(copy.size(), img.size());
}

// A cylinder 0.8 m ahead in a lit empty room, glossy or matte.
cv::Mat cylinder_frame(bool glossy, cv::Mat* labels) {
  Arena a = empty_room();
  a.lighting.ambient = 0.0;  // the headlight alone: its highlight stands out
  const World world(a);
  const Vec2 c = room_centre(a);
  const Pose pose{c.x - 1.0, c.y, 0.0};
  std::vector<TargetInstance> t{{{pose.x_m + a.robot.camera.forward_m + 0.8, c.y}, TargetKind::Criminal, false, glossy}};
  CameraRenderer cam(world, a.robot.camera);
  Rng rng(3);
  cv::Mat bgr;
  cam.render(pose, t, rng, bgr, labels);
  return bgr;
}

TEST(Renderer, GlossyCylinderCarriesADesaturatedHighlightFacingTheLight) {
  cv::Mat labels;
  const cv::Mat matte = cylinder_frame(false, &labels), glossy = cylinder_frame(true, nullptr);
  // Along the row where the cylinder is widest: the glossy one is brighter at
  // its centre column (facing the headlight at the camera) and less saturated there.
  int v = 0, left = -1, right = -1;
  for (int y = 0; y < labels.rows; ++y) {
    int l = -1, r = -1;
    for (int u = 0; u < labels.cols; ++u)
      if (labels.at<std::uint8_t>(y, u) == 1) {
        if (l < 0) l = u;
        r = u;
      }
    if (r - l > right - left) v = y, left = l, right = r;
  }
  ASSERT_GT(right - left, 10);
  const cv::Vec3b m = matte.at<cv::Vec3b>(v, (left + right) / 2), g = glossy.at<cv::Vec3b>(v, (left + right) / 2);
  EXPECT_GT(g[0], m[0] + 20);  // blue rises with the uncoloured highlight
  EXPECT_GE(g[2], m[2]);
  const cv::Vec3b edge_m = matte.at<cv::Vec3b>(v, left + 1), edge_g = glossy.at<cv::Vec3b>(v, left + 1);
  EXPECT_NEAR(edge_g[0], edge_m[0], 8);  // at the silhouette's edge the highlight is gone
}

TEST(Renderer, ThePaintIsTheArenasOwn) {
  Arena a = empty_room();
  a.paints.criminal = {0.02, 0.30, 0.60};  // an orange-red
  const World world(a);
  EXPECT_FLOAT_EQ(world.materials().criminal[1], 0.30f);
  EXPECT_FLOAT_EQ(world.materials().red_patch[1], 0.30f);  // patches are painted like the cylinders
}

}  // namespace
}  // namespace robocop::sim
