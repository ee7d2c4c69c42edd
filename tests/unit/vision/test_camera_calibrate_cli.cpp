// `robocop camera-calibrate`, `detect --camera-calib` and `vision-eval
// --lens/--camera-calib` end to end (ROBOCOP_EXE): a calibration from
// rendered chessboards, and bad input of each kind exiting 2 with its cause
// named and nothing written.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "../../common/cli_run.h"
#include "../../common/temp_dir.h"
#include "sim/chessboard.h"
#include "vision/camera_calibration_file.h"

namespace robocop::vision {
namespace {

#ifdef ROBOCOP_EXE

using robocop::testing::CliRun;

constexpr int kBoards = 8;  // enough views for the command, few enough to render quickly

// Rendered boards (and a plain wall among them), grey pictures and a small one.
class CameraCalibrateCli : public ::testing::Test {
protected:
  CameraCalibrateCli() : dir_("robocop_camcal_cli") {
    std::filesystem::create_directories(path("boards"));
    robot::CameraParams cam;
    cam.width_px = 640;
    cam.height_px = 480;
    cam.k1 = -0.2;
    const sim::ChessboardScene scene;
    int i = 0;
    cv::Mat img;
    for (const sim::ChessboardView& v : sim::calibration_views(cam, scene, kBoards, 11)) {
      sim::render_chessboard(cam, scene, v, img);
      cv::imwrite(path("boards/b" + std::to_string(i++) + ".png"), img);
    }
    cv::imwrite(path("boards/wall.png"), cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 90, 90)));
    cv::imwrite(path("grey1.png"), cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 90, 90)));
    cv::imwrite(path("grey2.png"), cv::Mat(480, 640, CV_8UC3, cv::Scalar(60, 60, 60)));
    cv::imwrite(path("small.png"), cv::Mat(240, 320, CV_8UC3, cv::Scalar(60, 60, 60)));
  }
  static CliRun run(const std::string& args) { return robocop::testing::run_cli(ROBOCOP_EXE, args); }
  std::string path(const std::string& name) const { return dir_.path(name); }
  std::string q(const std::string& name) const { return dir_.quoted(name); }
  robocop::testing::TempDir dir_;
};

TEST_F(CameraCalibrateCli, CalibratesNamesTheSkippedAndFeedsDetect) {
  const CliRun r = run("camera-calibrate --images " + q("boards/*.png") + " --board 9x6 --square 0.025 --out " +
                       q("cam.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::printf("%s", r.output.c_str());
  EXPECT_NE(r.output.find("RMS reprojection error"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("skipped 1 image(s), no 9x6 board found: " + path("boards/wall.png")), std::string::npos)
      << r.output;
  const CameraCalibration c = load_camera_calibration(path("cam.yaml"));
  EXPECT_EQ(c.width_px, 640);
  EXPECT_NEAR(c.distortion[0], -0.2, 0.02);
  const CliRun d = run("detect " + q("grey1.png") + " --camera-calib " + q("cam.yaml") + " --out " + q("ann.png"));
  EXPECT_EQ(d.exit_code, 0) << d.output;
  EXPECT_TRUE(std::filesystem::exists(path("ann.png")));
  const CliRun size = run("detect " + q("small.png") + " --camera-calib " + q("cam.yaml"));
  EXPECT_EQ(size.exit_code, 2);
  EXPECT_NE(size.output.find("the calibration is of 640x480 images, the camera's are 320x240"), std::string::npos)
      << size.output;
  const CliRun eval = run("vision-eval --frames 2 --levels 1 --width 320 --height 240 --camera-calib " + q("cam.yaml"));
  EXPECT_EQ(eval.exit_code, 2);
  EXPECT_NE(eval.output.find("the calibration is of 640x480 images"), std::string::npos) << eval.output;
}

TEST_F(CameraCalibrateCli, BadInputExitsTwoWithItsCauseAndWritesNothing) {
  const auto expect_bad = [this](const std::string& args, const std::string& cause) {
    const CliRun r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(cause), std::string::npos) << args << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(path("out.yaml"))) << args;
  };
  const std::string out = " --square 0.025 --out " + q("out.yaml");
  expect_bad("camera-calibrate --images " + q("grey*.png") + out,
             "no chessboard of 9x6 inner corners found in any of the 2 images");
  expect_bad("camera-calibrate --images " + q("boards/b0.png") + " " + q("small.png") + out,
             "small.png: the image is 320x240, the first (" + path("boards/b0.png") + ") is 640x480");
  expect_bad("camera-calibrate --images " + q("boards/b[0-2].png") + out,
             "the chessboard was found in only 3 of the 3 images, expected at least 5");
  expect_bad("camera-calibrate --images " + q("nothing*.png") + out, "no file matches");
  expect_bad("camera-calibrate --images " + q("boards/*.png") + " --board 9" + out, "--board '9'");
  expect_bad("camera-calibrate --images " + q("boards/*.png") + " --board 9x" + out, "--board '9x'");
  expect_bad("camera-calibrate --images " + q("boards/*.png") + " --board 0x6" + out, "--board '0x6'");
  expect_bad("camera-calibrate --images " + q("boards/*.png") + " --square 0 --out " + q("out.yaml"), "--square");
  expect_bad("camera-calibrate --images " + q("boards/*.png") + " --square -0.025 --out " + q("out.yaml"),
             "--square: got -0.025");
  expect_bad("camera-calibrate --images " + q("boards/*.png") + " --square 0.025 --out " + q("no/such/out.yaml"),
             "does not exist");
  std::ofstream(path("broken.yaml")) << "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n";
  expect_bad("detect " + q("grey1.png") + " --camera-calib " + q("broken.yaml"), "broken.yaml: camera_matrix: missing");
  expect_bad("detect " + q("grey1.png") + " --camera-calib " + q("none.yaml"), "none.yaml: no such calibration file");
  std::ofstream(path("garbled.yaml")) << "image_width: [640\n";
  expect_bad("detect " + q("grey1.png") + " --camera-calib " + q("garbled.yaml"),
             "garbled.yaml: not an OpenCV FileStorage YAML file");
  expect_bad("vision-eval --frames 2 --lens -0.25,x", "--lens '-0.25,x': expected up to five numbers");
  expect_bad("vision-eval --frames 2 --lens -1", "camera.k1: the radial distortion (k1, k2, k3) turns back");
  expect_bad("vision-eval --frames 2 --correct pixels", "--correct must be");
}

#endif  // ROBOCOP_EXE

}  // namespace
}  // namespace robocop::vision
