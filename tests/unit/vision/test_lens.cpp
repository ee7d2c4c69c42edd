// The lens model (robot/lens.h) against OpenCV's, which calibration and the
// undistortion map use: the same distortion, an exact inverse, the same
// principal-point convention; the camera model's intrinsics; the
// undistortion map and its nearest-pixel gather (vision/lens_correction.h).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include <opencv2/calib3d.hpp>

#include "common/rng.h"
#include "robot/lens.h"
#include "vision/camera_model.h"
#include "vision/lens_correction.h"
#include "webcam_lens.h"

namespace robocop::vision {
namespace {

robot::Lens webcam_lens() { return robot::lens_of(testing::webcam_camera()); }

TEST(Lens, DistortsAsOpenCVProjectsWithItsPixelCentres) {
  const robot::Lens lens = webcam_lens();
  Rng rng(3);
  std::vector<cv::Point3d> points;
  for (int i = 0; i < 200; ++i) points.emplace_back(rng.uniform(-0.6, 0.6), rng.uniform(-0.45, 0.45), 1.0);
  std::vector<cv::Point2d> cv_px;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), opencv_camera_matrix(lens),
                    opencv_distortion(lens), cv_px);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto ours = lens.pixel_of_ray(points[i].x, points[i].y);
    // OpenCV's pixel centres are at whole numbers, ours at + 0.5.
    EXPECT_NEAR(ours[0] - 0.5, cv_px[i].x, 1e-9);
    EXPECT_NEAR(ours[1] - 0.5, cv_px[i].y, 1e-9);
  }
}

TEST(Lens, UndistortInvertsDistortAcrossTheImage) {
  const robot::Lens lens = webcam_lens();
  double worst = 0.0;
  for (int v = 0; v <= lens.height_px; v += 16)
    for (int u = 0; u <= lens.width_px; u += 16) {
      const auto ray = lens.ray_of_pixel(u, v);
      ASSERT_TRUE(ray) << u << "," << v;
      const auto back = lens.pixel_of_ray((*ray)[0], (*ray)[1]);
      worst = std::max({worst, std::abs(back[0] - u), std::abs(back[1] - v)});
    }
  EXPECT_LT(worst, 1e-8);  // [px] Newton's tolerance is 1e-12 in focal lengths
}

TEST(Lens, DefaultsAreTheFieldOfViewPinholeAndFoldsAreIssues) {
  robot::CameraParams c;  // 320 x 240, 60 deg
  const robot::Lens lens = robot::lens_of(c);
  EXPECT_EQ(lens.fx, 160.0 / std::tan(30.0 * std::numbers::pi / 180.0));
  EXPECT_EQ(lens.fy, lens.fx);
  EXPECT_EQ(lens.cx, 160.0);
  EXPECT_EQ(lens.cy, 120.0);
  EXPECT_FALSE(lens.distorted());
  EXPECT_FALSE(robot::lens_issue(lens));
  const auto ray = lens.ray_of_pixel(10.5, 20.5);
  EXPECT_EQ((*ray)[0], (10.5 - 160.0) / lens.fx);  // exactly the pinhole without distortion
  EXPECT_FALSE(robot::lens_issue(webcam_lens()));
  c.k1 = -1.0;  // turns back before the corners
  EXPECT_TRUE(robot::lens_issue(robot::lens_of(c)));
}

TEST(CameraModel, IntrinsicsGiveRowsByFyAndColumnsByFx) {
  robot::RobotDescription robot;
  robot.camera.width_px = 640;
  robot.camera.height_px = 480;
  robot.camera.fx_px = 500.0;
  robot.camera.fy_px = 520.0;
  robot.camera.cx_px = 330.0;  // OpenCV's: 330.5 in the model's continuous columns
  robot.camera.cy_px = 250.0;
  const CameraModel cam = camera_model_of(robot);
  EXPECT_EQ(cam.focal_px(), 500.0);
  EXPECT_EQ(cam.focal_rows_px(), 520.0);
  EXPECT_EQ(cam.cx(), 330.5);
  EXPECT_EQ(cam.cy(), 250.5);
  EXPECT_NEAR(cam.bearing(330.5 - 500.0), std::numbers::pi / 4, 1e-12);  // one focal length left: 45 deg
  // A floor point straight ahead: its row by fy through the tilt.
  const double t = 15.0 * std::numbers::pi / 180.0, d = 1.2;
  EXPECT_NEAR(*cam.row_of(d, 0.0), 250.5 + 520.0 * std::tan(std::atan(0.15 / d) - t), 1e-9);
  EXPECT_NEAR(*cam.distance_from_floor(*cam.row_of(d, 0.0)), d, 1e-9);
}

TEST(LensCorrection, TheMapTakesEachPixelFromWhereTheLensPutIt) {
  const robot::Lens lens = webcam_lens();
  const std::vector<std::int32_t> map = make_undistort_map(lens);
  ASSERT_EQ(map.size(), static_cast<std::size_t>(640 * 480));
  // A frame whose pixels say where they are: the gather must fetch from the
  // nearest pixel to the lens's image of each undistorted pixel's centre.
  cv::Mat frame(480, 640, CV_8UC3), out;
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) frame.at<cv::Vec3b>(y, x) = {static_cast<uchar>(x & 255), static_cast<uchar>(x >> 8),
                                                               static_cast<uchar>(y & 255)};
  undistort_frame(frame, map, out);
  for (int y = 0; y < 480; y += 7)
    for (int x = 0; x < 640; x += 7) {
      const double nx = (x + 0.5 - lens.cx) / lens.fx, ny = (y + 0.5 - lens.cy) / lens.fy;
      const auto at = lens.pixel_of_ray(nx, ny);  // where the lens puts the ideal pixel's ray
      const double ax = at[0] - 0.5, ay = at[1] - 0.5;  // in OpenCV's pixel coordinates
      constexpr double kTie = 1e-3;  // [px] the map is float: a point this near a tie may round either way
      if (std::abs(ax - std::floor(ax) - 0.5) < kTie || std::abs(ay - std::floor(ay) - 0.5) < kTie) continue;
      const long sx = std::lround(ax), sy = std::lround(ay);
      const cv::Vec3b p = out.at<cv::Vec3b>(y, x);
      if (sx < 0 || sy < 0 || sx >= 640 || sy >= 480) {
        EXPECT_EQ(p, cv::Vec3b(0, 0, 0));
      } else {
        EXPECT_EQ(p[0] + 256 * p[1], sx) << x << "," << y;
        EXPECT_EQ(p[2], sy & 255) << x << "," << y;
      }
    }
}

}  // namespace
}  // namespace robocop::vision
