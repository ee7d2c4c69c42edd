// `robocop stereo-calibrate`: a stereo rig's two cameras and where the right
// one sits relative to the left, from pairs of pictures of a printed
// chessboard (stereo/stereo_calibration.h), written as an OpenCV FileStorage
// YAML file (stereo/stereo_file.h) that `robocop stereo --calib` reads.
//
//   robocop stereo-calibrate --left 'left/*.png' --right 'right/*.png' --board 9x6 --square 0.025 --out stereo.yaml
//
// The two patterns' matches pair up in sorted order. Bad input exits 2 before
// anything is written: a pattern matching no file, an unreadable image, left
// and right counts that differ, images of different sizes, fewer than
// kMinStereoCalibrationPairs pairs with the board in both images, a bad
// --board or --square, an output folder that does not exist. Pairs where
// either image lacks the board are named and skipped.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "apps/calibration_flags.h"
#include "apps/output_paths.h"
#include "common/errors.h"
#include "stereo/stereo_file.h"
#include "vision/image_io.h"

namespace robocop::cli {

namespace {

struct StereoCalibrateArgs {
  std::vector<std::string> left, right;
  std::string board = "9x6";
  double square_m = 0.0;
  std::string out;
};

std::vector<vision::CalibrationImage> load(const std::vector<std::string>& patterns, const std::string& flag) {
  std::vector<vision::CalibrationImage> images;
  for (const std::string& path : expand_globs(patterns, flag)) images.push_back({path, vision::load_bgr_image(path)});
  return images;
}

void print_camera(const char* name, const cv::Matx33d& k, const std::array<double, 5>& d) {
  std::printf("%s: fx %.2f fy %.2f cx %.2f cy %.2f px; k1 %.5f k2 %.5f p1 %.5f p2 %.5f k3 %.5f\n", name, k(0, 0),
              k(1, 1), k(0, 2), k(1, 2), d[0], d[1], d[2], d[3], d[4]);
}

void run(const StereoCalibrateArgs& a) {
  const vision::ChessboardSpec board = board_of_flags(a.board, a.square_m);
  require_writable_target(a.out, "calibration file");
  const auto left = load(a.left, "--left"), right = load(a.right, "--right");
  const stereo::StereoCalibrationRun result = stereo::calibrate_stereo(left, right, board);
  const stereo::StereoCalibration& c = result.calibration;
  stereo::save_stereo_calibration(c, a.out);
  for (const std::string& s : result.skipped) std::printf("skipped %s\n", s.c_str());
  std::printf("calibrated on %d of %zu pairs (%dx%d): RMS reprojection error %.3f px\n", c.pairs_used, left.size(),
              c.width_px, c.height_px, c.rms_px);
  std::printf("baseline %.5f m (T = %.5f %.5f %.5f m)\n", c.baseline_m(), c.t[0], c.t[1], c.t[2]);
  print_camera("left", c.k_left, c.d_left);
  print_camera("right", c.k_right, c.d_right);
  std::printf("wrote %s\n", a.out.c_str());
}

}  // namespace

void add_stereo_calibrate_command(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<StereoCalibrateArgs>();
  CLI::App* cmd = root.add_subcommand(
      "stereo-calibrate",
      "Calibrate a stereo rig (both cameras' intrinsics and lens distortion, the rotation and baseline between\n"
      "them) from pairs of pictures of a printed chessboard (docs/stereo.md).\n"
      "  robocop stereo-calibrate --left 'left/*.png' --right 'right/*.png' --board 9x6 --square 0.025 --out stereo.yaml\n"
      "Prints the RMS reprojection error, the baseline and the focal lengths, and the pairs skipped.");
  cmd->add_option("--left", args->left, "Left camera's images or quoted glob patterns; paired with --right in sorted order")
      ->required()
      ->expected(1, -1);
  cmd->add_option("--right", args->right, "Right camera's images or patterns, as many as --left")->required()->expected(1, -1);
  add_board_flags(*cmd, args->board, args->square_m, args->out);
  cmd->callback([args, &exit_code] {
    run(*args);
    exit_code = 0;
  });
}

ROBOCOP_COMMAND(add_stereo_calibrate_command);

}  // namespace robocop::cli
