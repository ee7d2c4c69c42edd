// `robocop camera-calibrate`: the camera's intrinsics and lens distortion
// from pictures of a printed chessboard (vision/camera_calibration.h), written
// as an OpenCV FileStorage YAML file (vision/camera_calibration_file.h) that
// `detect --camera-calib` and `vision-eval --camera-calib` read.
//
//   robocop camera-calibrate --images 'shots/*.png' --board 9x6 --square 0.025 --out camera.yaml
//
// Bad input exits 2 before anything is written: a pattern matching no file,
// an unreadable image, images of different sizes, no board found anywhere,
// fewer than kMinCalibrationImages images with a board, a bad --board or
// --square, an output folder that does not exist.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "apps/calibration_flags.h"
#include "apps/output_paths.h"
#include "common/errors.h"
#include "vision/camera_calibration.h"
#include "vision/camera_calibration_file.h"
#include "vision/image_io.h"

namespace robocop::cli {

namespace {

struct CalibrateArgs {
  std::vector<std::string> images;
  std::string board = "9x6";
  double square_m = 0.0;
  std::string out;
};

void run(const CalibrateArgs& a) {
  const vision::ChessboardSpec board = board_of_flags(a.board, a.square_m);
  require_writable_target(a.out, "calibration file");
  std::vector<vision::CalibrationImage> images;
  for (const std::string& path : expand_globs(a.images, "--images")) images.push_back({path, vision::load_bgr_image(path)});
  const vision::CalibrationRun result = vision::calibrate_camera(images, board);
  const vision::CameraCalibration& c = result.calibration;
  vision::save_camera_calibration(c, a.out);
  if (!result.skipped.empty())
    std::printf("skipped %zu image(s), no %s board found: %s\n", result.skipped.size(), a.board.c_str(),
                joined(result.skipped).c_str());
  std::printf("calibrated on %d of %zu images (%dx%d): RMS reprojection error %.3f px\n", c.images_used, images.size(),
              c.width_px, c.height_px, c.rms_px);
  std::printf("fx %.2f fy %.2f cx %.2f cy %.2f px; k1 %.5f k2 %.5f p1 %.5f p2 %.5f k3 %.5f\n", c.fx, c.fy, c.cx, c.cy,
              c.distortion[0], c.distortion[1], c.distortion[2], c.distortion[3], c.distortion[4]);
  std::printf("wrote %s\n", a.out.c_str());
}

}  // namespace

void add_camera_calibrate_command(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = root.add_subcommand(
      "camera-calibrate",
      "Calibrate the camera (focal lengths, principal point, lens distortion) from pictures of a\n"
      "printed chessboard at angles across the field (docs/camera_calibration.md).\n"
      "  robocop camera-calibrate --images 'shots/*.png' --board 9x6 --square 0.025 --out camera.yaml\n"
      "Prints the RMS reprojection error and the images where no board was found.");
  cmd->add_option("--images", args->images, "Image files or quoted glob patterns (8-bit BGR), all of one size")
      ->required()
      ->expected(1, -1);
  add_board_flags(*cmd, args->board, args->square_m, args->out);
  cmd->callback([args, &exit_code] {
    run(*args);
    exit_code = 0;
  });
}

ROBOCOP_COMMAND(add_camera_calibrate_command);

}  // namespace robocop::cli
