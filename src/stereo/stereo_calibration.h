// A calibrated stereo rig: both cameras' intrinsics and lens distortion and
// where the right camera is relative to the left, as OpenCV's stereoCalibrate
// gives them, and the calibration itself from pictures of a chessboard
// (findChessboardCorners and cornerSubPix on each image, as
// vision/camera_calibration.h does; then stereoCalibrate on the pairs where
// both images show the board).
//
// Conventions: pixel centres at whole numbers (OpenCV's), metres; R, T map a
// point p of the left camera's frame to R·p + T in the right one's, so the
// right camera's centre is −Rᵀ·T and the baseline |T|. A calibration belongs
// to one image size. Failures of the user's making are InputErrors naming
// what was wrong: left and right counts that differ, images of different
// sizes (the first that differs, both sizes), fewer than
// kMinStereoCalibrationPairs pairs with the board in both images. Pairs where
// either image lacks the board are returned by name (skipped), not dropped
// silently.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "robot/description.h"
#include "vision/camera_calibration.h"

namespace robocop::stereo {

// Each camera's own intrinsics need views across the field
// (vision::kMinCalibrationImages); stereoCalibrate fits them with R, T.
inline constexpr int kMinStereoCalibrationPairs = vision::kMinCalibrationImages;

struct StereoCalibration {
  int width_px = 0, height_px = 0;  // the images' size
  cv::Matx33d k_left = cv::Matx33d::eye(), k_right = cv::Matx33d::eye();  // [fx 0 cx; 0 fy cy; 0 0 1] px
  std::array<double, 5> d_left{}, d_right{};  // k1, k2, p1, p2, k3
  cv::Matx33d r = cv::Matx33d::eye();         // left frame -> right frame
  cv::Vec3d t{0.0, 0.0, 0.0};                 // [m]
  double rms_px = 0.0;                        // RMS reprojection error of the board corners, both images
  vision::ChessboardSpec board;
  int pairs_used = 0;

  double baseline_m() const { return cv::norm(t); }
};

// The rig the simulator renders for a robot camera with `stereo` set: two
// copies of its lens, parallel, the right eye `baseline_m` to the right of
// the left one (sim/simulation.cpp: eyes at ± baseline / 2).
StereoCalibration rig_of_camera(const robot::CameraParams& camera);

// A calibration's camera as the robot description holds it: `camera` with
// the left (or right) camera's intrinsics and distortion.
robot::CameraParams camera_of_side(const StereoCalibration& calibration, bool right, robot::CameraParams camera);

struct StereoCalibrationRun {
  StereoCalibration calibration;
  std::vector<std::string> skipped;  // "left | right: why" for each pair not used, in order
};

// Calibrates on the pairs (left[i], right[i]) where both show the board.
StereoCalibrationRun calibrate_stereo(std::span<const vision::CalibrationImage> left,
                                      std::span<const vision::CalibrationImage> right,
                                      const vision::ChessboardSpec& board);

}  // namespace robocop::stereo
