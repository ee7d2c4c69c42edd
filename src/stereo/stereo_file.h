// The stereo calibration file (`robocop stereo-calibrate --out stereo.yaml`):
// OpenCV FileStorage YAML, so OpenCV programs read it as it is.
//
//   %YAML:1.0
//   ---
//   image_width: 640                          # [px] the images calibrated on
//   image_height: 480
//   camera_matrix_left: !!opencv-matrix       # [fx 0 cx; 0 fy cy; 0 0 1], px, OpenCV's convention
//   distortion_left: !!opencv-matrix          # 1x5: k1, k2, p1, p2, k3
//   camera_matrix_right: !!opencv-matrix
//   distortion_right: !!opencv-matrix
//   rotation: !!opencv-matrix                 # 3x3 R: left frame -> right frame
//   translation: !!opencv-matrix              # 3x1 T [m]: p_right = R p_left + T
//   rms_px: 0.12                              # RMS reprojection error of the board corners
//   board: "9x6"                              # inner corners
//   square_m: 0.025
//   pairs_used: 18                            # 0: a designed rig (rig_of_camera), not calibrated
//
// The reader is strict (vision/file_storage.h): a missing, unreadable or
// unparsable file, an unknown or missing key, a value of the wrong type or
// shape, a non-finite number or one out of range, a rotation that is not one
// (RᵀR = I and det R = +1 within kRotationTolerance), a baseline |T| outside
// (0, kMaxBaselineM], and a lens model that folds inside the image are
// InputErrors "<file>: <key>: <what was wrong>, expected <what>". The writer
// writes atomically; reading a written file gives back the same calibration.
#pragma once

#include <string>

#include "stereo/stereo_calibration.h"

namespace robocop::stereo {

inline constexpr double kRotationTolerance = 1e-6;  // of RᵀR − I's entries and det R − 1: a written double rounds far less
inline constexpr double kMaxBaselineM = 10.0;       // [m] no robot's eyes are farther apart

std::string stereo_calibration_to_yaml(const StereoCalibration& calibration);
// Throws InputError when the file cannot be written.
void save_stereo_calibration(const StereoCalibration& calibration, const std::string& path);
StereoCalibration parse_stereo_calibration(const std::string& text, const std::string& source_name);
StereoCalibration load_stereo_calibration(const std::string& path);

}  // namespace robocop::stereo
