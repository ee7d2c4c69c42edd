#include "vision/camera_calibration.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "common/errors.h"
#include "config/robot_schema.h"
#include "robot/lens.h"
#include "vision/camera_calibration_file.h"

namespace robocop::vision {

namespace {

constexpr int kMinBoardCorners = 2;    // along either side: fewer is no grid
constexpr int kMaxBoardCorners = 100;  // more than any printable board
// cornerSubPix's half window, as a fraction of the spacing of neighbouring
// corners: the window stays inside the four squares around its corner.
constexpr double kSubPixWindowFrac = 0.4;
constexpr int kSubPixMinHalfPx = 2;    // [px] a smaller window sees too little of the edges
constexpr int kSubPixMaxHalfPx = 11;   // [px] OpenCV's samples' window: enough for any board
constexpr int kSubPixIterations = 40;  // refinement steps at most…
constexpr double kSubPixEpsPx = 1e-3;  // […or until a step moves the corner less than this [px]
constexpr int kFindFlags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE;

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// The smallest distance between neighbouring corners of the found grid [px].
double corner_spacing(const std::vector<cv::Point2f>& c, int cols) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < c.size(); ++i) {
    const int col = static_cast<int>(i) % cols;
    if (col + 1 < cols) best = std::min(best, static_cast<double>(cv::norm(c[i + 1] - c[i])));
    if (i + static_cast<std::size_t>(cols) < c.size())
      best = std::min(best, static_cast<double>(cv::norm(c[i + static_cast<std::size_t>(cols)] - c[i])));
  }
  return best;
}

void check_same_size(std::span<const CalibrationImage> images) {
  const cv::Size first = images.front().bgr.size();
  for (const CalibrationImage& im : images)
    if (im.bgr.size() != first)
      throw InputError(im.name + ": the image is " + size_text(im.bgr.cols, im.bgr.rows) + ", the first (" +
                       images.front().name + ") is " + size_text(first.width, first.height) +
                       ": calibrate on pictures of one resolution");
}

}  // namespace

std::optional<std::array<int, 2>> parse_board_size(const std::string& text) {
  const auto x = text.find('x');
  if (x == std::string::npos || x == 0 || x + 1 == text.size()) return std::nullopt;
  const auto digits = [](const std::string& s) { return s.find_first_not_of("0123456789") == std::string::npos; };
  const std::string a = text.substr(0, x), b = text.substr(x + 1);
  if (!digits(a) || !digits(b) || a.size() > 3 || b.size() > 3) return std::nullopt;
  const int cols = std::stoi(a), rows = std::stoi(b);
  if (cols < kMinBoardCorners || rows < kMinBoardCorners || cols > kMaxBoardCorners || rows > kMaxBoardCorners)
    return std::nullopt;
  return std::array<int, 2>{cols, rows};
}

std::string board_size_text(const ChessboardSpec& board) { return size_text(board.cols, board.rows); }

std::optional<std::vector<cv::Point2f>> find_chessboard_corners(const cv::Mat& bgr, const ChessboardSpec& board) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  std::vector<cv::Point2f> corners;
  if (!cv::findChessboardCorners(grey, cv::Size(board.cols, board.rows), corners, kFindFlags)) return std::nullopt;
  const int half = std::clamp(static_cast<int>(kSubPixWindowFrac * corner_spacing(corners, board.cols)),
                              kSubPixMinHalfPx, kSubPixMaxHalfPx);
  cv::cornerSubPix(grey, corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, kSubPixIterations, kSubPixEpsPx));
  return corners;
}

std::vector<cv::Point3f> chessboard_points(const ChessboardSpec& board) {
  std::vector<cv::Point3f> points;
  for (int r = 0; r < board.rows; ++r)
    for (int c = 0; c < board.cols; ++c)
      points.emplace_back(static_cast<float>(c * board.square_m), static_cast<float>(r * board.square_m), 0.0f);
  return points;
}


CalibrationRun calibrate_camera(std::span<const CalibrationImage> images, const ChessboardSpec& board) {
  if (images.empty()) throw InputError("camera calibration: no images");
  check_same_size(images);
  CalibrationRun run;
  std::vector<std::vector<cv::Point2f>> found;
  for (const CalibrationImage& im : images) {
    if (auto corners = find_chessboard_corners(im.bgr, board)) found.push_back(std::move(*corners));
    else run.skipped.push_back(im.name);
  }
  const std::string total = std::to_string(images.size());
  if (found.empty())
    throw InputError("no chessboard of " + board_size_text(board) + " inner corners found in any of the " + total +
                     " images (--board counts the inner corners, where four squares meet)");
  if (static_cast<int>(found.size()) < kMinCalibrationImages)
    throw InputError("the chessboard was found in only " + std::to_string(found.size()) + " of the " + total +
                     " images, expected at least " + std::to_string(kMinCalibrationImages) +
                     " (docs/camera_calibration.md: 15-25 pictures at angles across the field)");
  const std::vector<std::vector<cv::Point3f>> object(found.size(), chessboard_points(board));
  cv::Mat k, d;
  std::vector<cv::Mat> rvecs, tvecs;
  const cv::Size size = images.front().bgr.size();
  CameraCalibration& c = run.calibration;
  c.rms_px = cv::calibrateCamera(object, found, size, k, d, rvecs, tvecs);
  c.width_px = size.width;
  c.height_px = size.height;
  c.fx = k.at<double>(0, 0);
  c.fy = k.at<double>(1, 1);
  c.cx = k.at<double>(0, 2);
  c.cy = k.at<double>(1, 2);
  for (int i = 0; i < 5; ++i) c.distortion[static_cast<std::size_t>(i)] = d.at<double>(i);
  c.board = board;
  c.images_used = static_cast<int>(found.size());
  return run;
}

robot::CameraParams camera_with(const CameraCalibration& c, robot::CameraParams camera) {
  return robot::with_intrinsics(camera, {c.fx, c.fy, c.cx, c.cy}, c.distortion);
}

robot::CameraParams with_calibration(robot::CameraParams camera, const CameraCalibration& c,
                                     const std::string& source) {
  if (c.width_px != camera.width_px || c.height_px != camera.height_px)
    throw InputError(source + ": the calibration is of " + size_text(c.width_px, c.height_px) +
                     " images, the camera's are " + size_text(camera.width_px, camera.height_px) +
                     " (camera.width_px, camera.height_px): calibrate at the camera's resolution");
  camera = camera_with(c, camera);
  if (const auto issue = config::check_camera(camera, "camera"))
    throw InputError(source + ": as the robot's camera, " + issue->path + ": " + issue->message);
  return camera;
}

robot::RobotDescription calibrated_robot(const robot::RobotDescription& robot,
                                         const std::optional<std::string>& calibration_file) {
  robot::RobotDescription r = robot;
  if (calibration_file) r.camera = with_calibration(r.camera, load_camera_calibration(*calibration_file), *calibration_file);
  return r;
}

CameraModel camera_model_from(const robot::RobotDescription& robot, const std::optional<std::string>& calibration_file) {
  return camera_model_of(calibrated_robot(robot, calibration_file));
}

}  // namespace robocop::vision
