// Stereo calibration on chessboard pairs rendered for a known rig (real
// OpenCV: findChessboardCorners, cornerSubPix, stereoCalibrate), its file
// (strict reader, round trip) and the pairs it skips.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "chessboard_pairs.h"
#include "common/errors.h"
#include "robot/lens.h"
#include "stereo/stereo_file.h"
#include "stereo/triangulation.h"

namespace robocop::stereo {
namespace {

constexpr int kPairs = 12;  // enough for the accuracy below; each pair costs ~0.1 s to render

const StereoCalibrationRun& calibrated() {
  static const StereoCalibrationRun run = [] {
    const auto t0 = std::chrono::steady_clock::now();
    testing::Pairs p = testing::render_pairs(testing::known_rig(), kPairs, 5);
    // A pair with a blank right image is named and skipped.
    p.left.push_back({"leftblank.png", p.left.front().bgr.clone()});
    p.right.push_back({"rightblank.png", cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 90, 90))});
    const StereoCalibrationRun r = calibrate_stereo(p.left, p.right, vision::ChessboardSpec{});
    std::printf("rendered and calibrated %d pairs in %.2f s\n", kPairs,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return r;
  }();
  return run;
}

TEST(StereoCalibration, RecoversTheRenderedRigsBaselineAndFocalLengths) {
  const StereoCalibrationRun& run = calibrated();
  const StereoCalibration& c = run.calibration;
  const double f = robot::lens_of(testing::known_rig()).fx;
  std::printf("rms %.4f px, baseline %.5f m, fx %.3f / %.3f (true %.3f), T = (%.5f, %.5f, %.5f)\n", c.rms_px,
              c.baseline_m(), c.k_left(0, 0), c.k_right(0, 0), f, c.t[0], c.t[1], c.t[2]);
  EXPECT_EQ(c.pairs_used, kPairs);
  // Measured (seed 5): baseline 0.05 % off, focal lengths 0.07 %; asserted within 0.25 %, under the
  // bounds asked for (baseline 1 %, focal length 0.5 %) with room for another OpenCV build.
  EXPECT_NEAR(c.baseline_m() / 0.06, 1.0, 0.0025);
  for (const cv::Matx33d* k : {&c.k_left, &c.k_right}) {
    EXPECT_NEAR((*k)(0, 0) / f, 1.0, 0.0025);
    EXPECT_NEAR((*k)(1, 1) / f, 1.0, 0.0025);
  }
  EXPECT_LT(c.rms_px, 0.2);  // anti-aliased corners, no noise
  EXPECT_LT(std::abs(c.t[1]) + std::abs(c.t[2]), 0.002);  // parallel: T along x
  ASSERT_EQ(run.skipped.size(), 1u);
  EXPECT_EQ(run.skipped[0], "leftblank.png | rightblank.png: no 9x6 board in the right image");
}

TEST(StereoCalibration, TheFileRoundTrips) {
  // A calibration with every field set (no rendering: ctest runs each test in its own process).
  StereoCalibration c = rig_of_camera(testing::known_rig());
  c.k_right(0, 0) = 551.25;
  c.d_right = {-0.11, 0.02, 1e-4, -2e-4, 0.003};
  c.r = rig_rotation(0.01, -0.002, 0.003);
  c.t = -(c.r * cv::Vec3d(0.0601, 0.0002, -0.0001));
  c.rms_px = 0.0625;
  c.pairs_used = 12;
  const StereoCalibration back = parse_stereo_calibration(stereo_calibration_to_yaml(c), "mem");
  EXPECT_EQ(back.width_px, c.width_px);
  EXPECT_EQ(back.k_left, c.k_left);
  EXPECT_EQ(back.d_right, c.d_right);
  EXPECT_EQ(back.r, c.r);
  EXPECT_EQ(back.t, c.t);
  EXPECT_EQ(back.pairs_used, c.pairs_used);
  // The simulator's designed rig is a file too.
  const StereoCalibration rig = rig_of_camera(testing::known_rig());
  EXPECT_EQ(parse_stereo_calibration(stereo_calibration_to_yaml(rig), "mem").t, rig.t);
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

void expect_rejected(const std::string& text, const std::string& cause) {
  try {
    parse_stereo_calibration(text, "s.yaml");
    ADD_FAILURE() << "accepted, expected: " << cause;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(cause), std::string::npos) << e.what();
  }
}

TEST(StereoCalibration, TheFileReaderIsStrict) {
  const std::string good = stereo_calibration_to_yaml(rig_of_camera(testing::known_rig()));
  expect_rejected("", "s.yaml: not an OpenCV FileStorage YAML file");
  expect_rejected("%YAML:1.0\n[1, 2]\n", "expected a map of the keys in docs/stereo.md");
  expect_rejected(replaced(good, "image_width", "image_wide"), "s.yaml: image_wide: unknown key");
  expect_rejected(replaced(good, "pairs_used: 0", ""), "s.yaml: pairs_used: missing");
  expect_rejected(replaced(good, "translation: !!opencv-matrix\n   rows: 3", "translation: !!opencv-matrix\n   rows: 2"),
                  "s.yaml: translation: got 3 numbers in data, expected rows x cols = 2");
  expect_rejected(replaced(good, "data: [ -5.9999999999999998e-02, 0., 0. ]", "data: [ 0., 0., 0. ]"),
                  "s.yaml: translation: got a baseline of 0 m, expected one in (0, 10] m");
  expect_rejected(replaced(good, "rotation: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 1.,",
                           "rotation: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 2.,"),
                  "s.yaml: rotation: not a rotation");
  expect_rejected(replaced(good, "image_width: 640", "image_width: 100"),
                  "s.yaml: camera_matrix_left cx: got 319.5, expected a number in (0, 100]");
}

}  // namespace
}  // namespace robocop::stereo
