// Camera calibration: the intrinsics (fx, fy, cx, cy) and OpenCV's five lens
// distortion coefficients from pictures of a printed chessboard, through
// OpenCV (findChessboardCorners, cornerSubPix, calibrateCamera with its
// default model: k1, k2, p1, p2, k3, no skew), and how a calibration enters
// the robot's camera.
//
// A calibration holds the OpenCV convention (pixel centres at whole numbers),
// as robot.yaml's cx_px / cy_px do (robot/lens.h). It belongs to one image
// size: a camera of another resolution is bad input, not rescaled.
// Failures of the user's making are InputErrors naming what was wrong: images
// of different sizes (the first that differs and both sizes), no board found
// in any image, fewer than kMinCalibrationImages images with a board, a
// calibration of another resolution than the camera's, a lens model that
// folds inside the image. The file format is camera_calibration_file.h's.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "robot/description.h"
#include "vision/camera_model.h"

namespace robocop::vision {

// Fewer views of a planar board leave the principal point and the five
// distortion coefficients poorly fixed (Zhang's method needs 3 for the
// pinhole alone); docs/camera_calibration.md asks for 15–25.
inline constexpr int kMinCalibrationImages = 5;

// A chessboard by its inner corners (where four squares meet) along and
// across, and the side of one square.
struct ChessboardSpec {
  int cols = 9, rows = 6;
  double square_m = 0.025;
};
// "9x6" -> {9, 6}; nullopt unless both are integers in [2, 100].
std::optional<std::array<int, 2>> parse_board_size(const std::string& text);
std::string board_size_text(const ChessboardSpec& board);  // "9x6"

// The board's inner corners found (findChessboardCorners) and refined
// (cornerSubPix, a window of 0.4 of the corners' spacing) in one 8-bit BGR
// image, row by row; nullopt when the board is not found.
std::optional<std::vector<cv::Point2f>> find_chessboard_corners(const cv::Mat& bgr, const ChessboardSpec& board);
// The board's corners on its own plane, in the order found above [m].
std::vector<cv::Point3f> chessboard_points(const ChessboardSpec& board);

struct CameraCalibration {
  int width_px = 0, height_px = 0;            // the images' size
  double fx = 0.0, fy = 0.0;                  // [px]
  double cx = 0.0, cy = 0.0;                  // [px] OpenCV's convention
  std::array<double, 5> distortion{};         // k1, k2, p1, p2, k3
  double rms_px = 0.0;                        // RMS reprojection error of the board corners
  ChessboardSpec board;
  int images_used = 0;
};

struct CalibrationImage {
  std::string name;  // for messages
  cv::Mat bgr;       // 8-bit BGR
};

struct CalibrationRun {
  CameraCalibration calibration;
  std::vector<std::string> skipped;  // images where no board was found, in the given order
};

// Calibrates on the images where the board is found.
CalibrationRun calibrate_camera(std::span<const CalibrationImage> images, const ChessboardSpec& board);

// `camera` with the calibration's intrinsics and distortion, unchecked.
robot::CameraParams camera_with(const CameraCalibration& calibration, robot::CameraParams camera);
// The camera with the calibration's intrinsics and distortion; InputError
// (prefixed by `source`) when the sizes differ or the result breaks a rule of
// the robot file (config::check_camera).
robot::CameraParams with_calibration(robot::CameraParams camera, const CameraCalibration& calibration,
                                     const std::string& source);
// The robot with the calibration file's camera (none: the robot as it is).
robot::RobotDescription calibrated_robot(const robot::RobotDescription& robot,
                                         const std::optional<std::string>& calibration_file);
// The camera model vision uses for this robot and optional calibration file:
// camera_model_of(calibrated_robot(robot, calibration_file)).
CameraModel camera_model_from(const robot::RobotDescription& robot,
                              const std::optional<std::string>& calibration_file);

}  // namespace robocop::vision
