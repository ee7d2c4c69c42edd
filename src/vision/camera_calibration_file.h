// The camera calibration file (`robocop camera-calibrate --out camera.yaml`):
// OpenCV FileStorage YAML, so OpenCV programs read it as it is.
//
//   %YAML:1.0
//   ---
//   image_width: 640                # [px] the images calibrated on
//   image_height: 480
//   camera_matrix: !!opencv-matrix  # [fx 0 cx; 0 fy cy; 0 0 1], px, OpenCV's convention
//      rows: 3
//      cols: 3
//      dt: d
//      data: [ ... ]
//   distortion_coefficients: !!opencv-matrix  # 1x5: k1, k2, p1, p2, k3
//      ...
//   rms_px: 0.21                    # RMS reprojection error of the board corners
//   board: "9x6"                    # inner corners
//   square_m: 0.025                 # side of a square
//   images_used: 18
//
// The reader is strict: a missing, unreadable or unparsable file, an unknown
// or missing key, a value of the wrong type or shape (a camera matrix with
// skew or not of that form, other than five coefficients), a non-finite
// number or one outside the robot file's range for it (docs/robot.md), and
// a lens model that folds inside the image are InputErrors
// "<file>: <key>: <what was wrong>, expected <what>". The writer writes
// atomically (config/atomic_file.h); reading a written file gives back the
// same calibration.
#pragma once

#include <string>

#include "vision/camera_calibration.h"
#include "vision/file_storage.h"

namespace robocop::vision {

std::string camera_calibration_to_yaml(const CameraCalibration& calibration);
// Throws InputError when the file cannot be written.
void save_camera_calibration(const CameraCalibration& calibration, const std::string& path);
CameraCalibration parse_camera_calibration(const std::string& text, const std::string& source_name);
CameraCalibration load_camera_calibration(const std::string& path);
// The keys "board" ("9x6", inner corners) and "square_m" of a calibration file.
ChessboardSpec read_board(const FileStorageReader& reader);

}  // namespace robocop::vision
