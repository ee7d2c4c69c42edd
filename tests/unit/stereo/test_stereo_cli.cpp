// `robocop stereo-calibrate` and `robocop stereo` end to end (ROBOCOP_EXE):
// a rig calibrated from rendered chessboard pairs ranges a rendered pair of
// cylinders; bad input of each kind exits 2 with its cause named and nothing
// written.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "chessboard_pairs.h"
#include "common/cli_run.h"
#include "common/temp_dir.h"
#include "rendered_pair.h"
#include "stereo/stereo_file.h"

namespace robocop::stereo {
namespace {

#ifdef ROBOCOP_EXE

using robocop::testing::CliRun;

constexpr int kPairs = 8;  // enough for the command; a few more than kMinStereoCalibrationPairs

class StereoCli : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    dir_ = new robocop::testing::TempDir("robocop_stereo_cli");
    std::filesystem::create_directories(path("left"));
    std::filesystem::create_directories(path("right"));
    const testing::RenderedPair scene = testing::render_pair({{1.2, 0.1}, {2.4, -0.35, sim::TargetKind::Hostage}});
    cv::imwrite(path("scene_left.png"), scene.left);
    cv::imwrite(path("scene_right.png"), scene.right);
    const testing::Pairs boards = testing::render_pairs(scene.robot.camera, kPairs, 9);
    for (int i = 0; i < kPairs; ++i) {
      cv::imwrite(path("left/p" + std::to_string(i) + ".png"), boards.left[static_cast<std::size_t>(i)].bgr);
      cv::imwrite(path("right/p" + std::to_string(i) + ".png"), boards.right[static_cast<std::size_t>(i)].bgr);
    }
    cv::imwrite(path("left/q.png"), boards.left[0].bgr);  // its right image shows a wall
    cv::imwrite(path("right/q.png"), cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 90, 90)));
    cv::imwrite(path("small.png"), cv::Mat(240, 320, CV_8UC3, cv::Scalar(0, 0, 0)));
    std::ofstream(path("garbled.yaml")) << "%YAML:1.0\nimage_width: [\n";
    StereoCalibration small = rig_of_camera(scene.robot.camera);
    small.width_px = 320;
    small.height_px = 240;
    small.k_left(0, 2) = small.k_right(0, 2) = 159.5;
    small.k_left(1, 2) = small.k_right(1, 2) = 119.5;
    save_stereo_calibration(small, path("small.yaml"));
  }
  static void TearDownTestSuite() { delete dir_; }
  static CliRun run(const std::string& args) { return robocop::testing::run_cli(ROBOCOP_EXE, args); }
  static std::string path(const std::string& name) { return dir_->path(name); }
  static std::string q(const std::string& name) { return dir_->quoted(name); }
  static robocop::testing::TempDir* dir_;
};
robocop::testing::TempDir* StereoCli::dir_ = nullptr;

TEST_F(StereoCli, CalibratesThenRangesTheRenderedPair) {
  const CliRun cal = run("stereo-calibrate --left " + q("left/*.png") + " --right " + q("right/*.png") +
                         " --board 9x6 --square 0.025 --out " + q("stereo.yaml"));
  ASSERT_EQ(cal.exit_code, 0) << cal.output;
  std::printf("%s", cal.output.c_str());
  EXPECT_NE(cal.output.find("skipped " + path("left/q.png") + " | " + path("right/q.png") +
                            ": no 9x6 board in the right image"),
            std::string::npos);
  EXPECT_NE(cal.output.find("calibrated on 8 of 9 pairs (640x480): RMS reprojection error"), std::string::npos);
  EXPECT_NE(cal.output.find("baseline 0.0"), std::string::npos);
  const StereoCalibration c = load_stereo_calibration(path("stereo.yaml"));
  EXPECT_NEAR(c.baseline_m(), 0.06, 0.0006);

  const CliRun r = run("stereo " + q("scene_left.png") + " " + q("scene_right.png") + " --calib " + q("stereo.yaml") +
                       " --response linear --json --out " + q("pair.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::printf("%s", r.output.c_str());
  const nlohmann::json j = nlohmann::json::parse(r.output);
  ASSERT_EQ(j["targets"].size(), 2u) << r.output;
  for (const auto& t : j["targets"]) {
    ASSERT_TRUE(t["ranged"].get<bool>()) << t.dump();
    const double want = t["kind"] == "hostage" ? 2.4 : 1.2;
    // Ranged through a calibration from 8 pairs: within 2 % (measured: under 1 %).
    EXPECT_NEAR(t["forward_m"].get<double>() / want, 1.0, 0.02) << t.dump();
  }
  const cv::Mat pair = cv::imread(path("pair.png"));
  EXPECT_EQ(pair.cols, 1280);
  EXPECT_EQ(pair.rows, 480);
  const CliRun table = run("stereo " + q("scene_left.png") + " " + q("scene_right.png") + " --calib " +
                           q("stereo.yaml") + " --response linear");
  EXPECT_EQ(table.exit_code, 0);
  EXPECT_NE(table.output.find("criminal X"), std::string::npos) << table.output;
}

TEST_F(StereoCli, DetectTakesTheRightCamera) {
  const CliRun r = run("detect " + q("scene_left.png") + " --camera-right " + q("scene_right.png") +
                       " --response linear --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  ASSERT_EQ(j["stereo"].size(), 2u) << r.output;
  for (const auto& t : j["stereo"]) {
    const double want = t["kind"] == "hostage" ? 2.4 : 1.2;
    EXPECT_NEAR(t["stereo_m"].get<double>() / want, 1.0, 0.02) << t.dump();
    EXPECT_NEAR(t["fused_m"].get<double>() / want, 1.0, 0.02) << t.dump();
    EXPECT_LT(t["sigma_fused_m"].get<double>(), t["sigma_stereo_m"].get<double>());
  }
  const CliRun size = run("detect " + q("scene_left.png") + " --camera-right " + q("small.png"));
  EXPECT_EQ(size.exit_code, 2);
  EXPECT_NE(size.output.find("a stereo pair is of one size"), std::string::npos) << size.output;
  const CliRun calib = run("detect " + q("scene_left.png") + " --camera-right " + q("scene_right.png") +
                           " --stereo-calib " + q("small.yaml"));
  EXPECT_EQ(calib.exit_code, 2);
  EXPECT_NE(calib.output.find("the calibration is of 320x240 images"), std::string::npos) << calib.output;
}

TEST_F(StereoCli, BadInputExitsTwoWithItsCauseAndWritesNothing) {
  const auto expect_bad = [](const std::string& args, const std::string& cause) {
    std::filesystem::remove(path("bad.png"));
    const CliRun r = run(args + " --out " + q("bad.png"));
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(cause), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(path("bad.png"))) << args;
  };
  const std::string pair = "stereo " + q("scene_left.png") + " " + q("scene_right.png");
  expect_bad("stereo " + q("scene_left.png") + " " + q("small.png") + " --calib " + q("small.yaml"),
             "the image is 320x240, the left one (" + path("scene_left.png") + ") is 640x480: a stereo pair is of one size");
  expect_bad(pair + " --calib " + q("garbled.yaml"), path("garbled.yaml") + ": not an OpenCV FileStorage YAML file");
  expect_bad(pair + " --calib " + q("no-such.yaml"), "no such calibration file");
  expect_bad(pair + " --calib " + q("small.yaml"),
             "the calibration is of 320x240 images, the pair's are 640x480");
  expect_bad(pair + " --calib " + q("small.yaml") + " --robot " + q("no-such-robot.yaml"), "no-such-robot.yaml");
  const CliRun few = run("stereo-calibrate --left " + q("left/q.png") + " --right " + q("right/q.png") +
                         " --square 0.025 --out " + q("few.yaml"));
  EXPECT_EQ(few.exit_code, 2);
  EXPECT_NE(few.output.find("found in both images of only 0 of the 1 pairs"), std::string::npos) << few.output;
  const CliRun uneven = run("stereo-calibrate --left " + q("left/*.png") + " --right " + q("right/q.png") +
                            " --square 0.025 --out " + q("few.yaml"));
  EXPECT_EQ(uneven.exit_code, 2);
  EXPECT_NE(uneven.output.find("9 left images but 1 right ones"), std::string::npos) << uneven.output;
  EXPECT_FALSE(std::filesystem::exists(path("few.yaml")));
}

#endif

}  // namespace
}  // namespace robocop::stereo
