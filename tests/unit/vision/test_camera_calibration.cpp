// Camera calibration (vision/camera_calibration.h) on chessboards the
// simulator renders through a lens of known intrinsics and distortion
// (sim/chessboard.h): the calibration recovers them; the calibration file
// round-trips and its reader is strict; bad input is an InputError naming it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "common/errors.h"
#include "sim/chessboard.h"
#include "vision/camera_calibration.h"
#include "vision/camera_calibration_file.h"
#include "webcam_lens.h"

namespace robocop::vision {
namespace {

using testing::webcam_camera;
const auto known_camera = webcam_camera;

constexpr int kViews = 16;  // within the 15–25 docs/camera_calibration.md asks for

// kViews boards at angles across the field, rendered once.
const std::vector<CalibrationImage>& board_images() {
  static const std::vector<CalibrationImage> images = [] {
    std::vector<CalibrationImage> out;
    const sim::ChessboardScene scene;
    int i = 0;
    for (const sim::ChessboardView& v : sim::calibration_views(known_camera(), scene, kViews, 7)) {
      CalibrationImage im{"board" + std::to_string(i++) + ".png", {}};
      sim::render_chessboard(known_camera(), scene, v, im.bgr);
      out.push_back(std::move(im));
    }
    return out;
  }();
  return images;
}

const CalibrationRun& calibrated() {
  static const CalibrationRun run = calibrate_camera(board_images(), ChessboardSpec{9, 6, 0.025});
  return run;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CameraCalibration, RecoversTheRenderedLensIntrinsics) {
  const CalibrationRun& run = calibrated();
  const CameraCalibration& c = run.calibration;
  const robot::CameraParams truth = known_camera();
  // One of the 16 views (board5.png) is too oblique
  // for findChessboardCorners: named as skipped.
  EXPECT_EQ(c.images_used + static_cast<int>(run.skipped.size()), kViews);
  EXPECT_GE(c.images_used, kViews - 1);
  EXPECT_EQ(c.width_px, 640);
  EXPECT_EQ(c.height_px, 480);
  std::printf("calibration on %d of %d rendered boards: fx %+.3f %%, fy %+.3f %%, cx %+.3f px, cy %+.3f px, "
              "k1 %+.4f, k2 %+.4f, p1 %+.5f, p2 %+.5f, RMS %.3f px\n",
              c.images_used, kViews, 100 * (c.fx / truth.fx_px - 1), 100 * (c.fy / truth.fy_px - 1), c.cx - truth.cx_px,
              c.cy - truth.cy_px, c.distortion[0] - truth.k1, c.distortion[1] - truth.k2, c.distortion[2] - truth.p1,
              c.distortion[3] - truth.p2, c.rms_px);
  for (const std::string& s : run.skipped) std::printf("  skipped: %s\n", s.c_str());
  // Measured (the renders are deterministic): fx -0.050 %, fy -0.049 %,
  // cx +0.163 px, cy -0.282 px, k1 +0.0013, k2 +0.0024, RMS 0.058 px. The
  // claim is 0.5 % and 2 px; the bounds sit a small margin above the
  // measurement so that a regression shows long before the claim breaks.
  EXPECT_LT(std::abs(c.fx / truth.fx_px - 1), 0.001);
  EXPECT_LT(std::abs(c.fy / truth.fy_px - 1), 0.001);
  EXPECT_LT(std::abs(c.cx - truth.cx_px), 0.3);
  EXPECT_LT(std::abs(c.cy - truth.cy_px), 0.4);
  EXPECT_LT(std::abs(c.distortion[0] - truth.k1), 0.005);
  EXPECT_LT(c.rms_px, 0.1);
}

TEST(CameraCalibration, BadImageSetsAreNamedInputErrors) {
  const auto& boards = board_images();
  const ChessboardSpec board;
  CalibrationImage grey{"grey.png", cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 90, 90))};
  CalibrationImage small{"small.png", cv::Mat(240, 320, CV_8UC3, cv::Scalar(90, 90, 90))};
  const std::vector<CalibrationImage> greys{grey, grey, grey};
  EXPECT_NE(error_of([&] { calibrate_camera(greys, board); })
                .find("no chessboard of 9x6 inner corners found in any of the 3 images"),
            std::string::npos);
  const std::vector<CalibrationImage> sizes{boards[0], small};
  EXPECT_NE(error_of([&] { calibrate_camera(sizes, board); })
                .find("small.png: the image is 320x240, the first (board0.png) is 640x480"),
            std::string::npos);
  const std::vector<CalibrationImage> few{boards[0], boards[1], boards[2], grey};
  EXPECT_NE(error_of([&] { calibrate_camera(few, board); })
                .find("the chessboard was found in only 3 of the 4 images, expected at least 5"),
            std::string::npos);
  const ChessboardSpec other{8, 5, 0.025};  // the board printed is 9x6
  const std::vector<CalibrationImage> some(boards.begin(), boards.begin() + 3);
  EXPECT_NE(error_of([&] { calibrate_camera(some, other); }).find("no chessboard of 8x5"), std::string::npos);
}

TEST(CameraCalibration, TheFileReaderIsStrict) {
  const std::string good = camera_calibration_to_yaml(calibrated().calibration);
  const auto with = [&good](const std::string& from, const std::string& to) {
    std::string text = good;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return error_of([&] { parse_camera_calibration(text, "cam.yaml"); });
  };
  const auto contains = [](const std::string& message, const std::string& part) {
    return message.find(part) != std::string::npos ? ::testing::AssertionSuccess()
                                                   : ::testing::AssertionFailure() << message;
  };
  EXPECT_TRUE(contains(with("image_width: 640", "image_width: 0"), "cam.yaml: image_width: got 0, expected an integer in [1, 4096]"));
  EXPECT_TRUE(contains(with("image_width: 640", "image_wide: 640"), "cam.yaml: image_wide: unknown key"));
  EXPECT_TRUE(contains(with("rms_px:", "rms_pix:"), "cam.yaml: rms_pix: unknown key"));
  EXPECT_TRUE(contains(with("board: \"9x6\"", "board: \"9by6\""), "cam.yaml: board: got '9by6', expected inner corners"));
  EXPECT_TRUE(contains(with("board: \"9x6\"", "board: 9"), "cam.yaml: board: expected a string"));
  EXPECT_TRUE(contains(with("square_m:", "square_m: -1\nx_square_m:"), "unknown key"));
  EXPECT_TRUE(contains(with("   data: [ 5.", "   data: [ -5."), "cam.yaml: camera_matrix fx: got -5"));
  EXPECT_TRUE(contains(with("0., 3.", "1., 3."), "cam.yaml: camera_matrix: got skew 1, expected 0"));
  EXPECT_TRUE(contains(with("   cols: 5", "   cols: 4"), "cam.yaml: distortion_coefficients"));
  EXPECT_TRUE(contains(with("camera_matrix: !!opencv-matrix", "camera_matrix: 5\nunused: !!opencv-matrix"),
                       "unknown key"));
  EXPECT_TRUE(contains(error_of([] { parse_camera_calibration("%YAML:1.0\n---\nimage_width: 640\n", "c.yaml"); }),
                       "c.yaml: image_height: missing"));
  EXPECT_TRUE(contains(error_of([] { parse_camera_calibration("not: [yaml", "c.yaml"); }),
                       "c.yaml: not an OpenCV FileStorage YAML file"));
  EXPECT_TRUE(contains(error_of([] { load_camera_calibration("/nonexistent/cam.yaml"); }),
                       "/nonexistent/cam.yaml: no such calibration file"));
  // A lens that folds back inside the image: a calibration from too few views may give one.
  CameraCalibration folds = calibrated().calibration;
  folds.distortion = {-1.0, 0.0, 0.0, 0.0, 0.0};
  EXPECT_TRUE(contains(error_of([&] { parse_camera_calibration(camera_calibration_to_yaml(folds), "f.yaml"); }),
                       "f.yaml: distortion_coefficients: the radial distortion (k1, k2, k3) turns back"));
}

TEST(CameraCalibration, FileRoundTripsAndTheCameraTakesIt) {
  const CameraCalibration& c = calibrated().calibration;
  const CameraCalibration back = parse_camera_calibration(camera_calibration_to_yaml(c), "c.yaml");
  EXPECT_EQ(back.fx, c.fx);
  EXPECT_EQ(back.cy, c.cy);
  EXPECT_EQ(back.distortion, c.distortion);
  EXPECT_EQ(back.rms_px, c.rms_px);
  EXPECT_EQ(back.board.cols, 9);
  EXPECT_EQ(back.board.square_m, 0.025);
  robot::CameraParams cam;
  cam.width_px = 640;
  cam.height_px = 480;
  const robot::CameraParams with = with_calibration(cam, back, "c.yaml");
  EXPECT_EQ(with.fx_px, c.fx);
  EXPECT_EQ(with.k1, c.distortion[0]);
  cam.width_px = 320;
  cam.height_px = 240;
  EXPECT_NE(error_of([&] { with_calibration(cam, back, "c.yaml"); })
                .find("c.yaml: the calibration is of 640x480 images, the camera's are 320x240"),
            std::string::npos);
}

}  // namespace
}  // namespace robocop::vision
