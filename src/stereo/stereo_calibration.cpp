#include "stereo/stereo_calibration.h"

#include <opencv2/calib3d.hpp>

#include "common/errors.h"
#include "robot/lens.h"

namespace robocop::stereo {

namespace {

// stereoCalibrate refines both cameras' intrinsics (started from each one's
// own calibrateCamera) together with R, T.
constexpr int kStereoFlags = cv::CALIB_USE_INTRINSIC_GUESS;
constexpr int kStereoIterations = 100;  // Levenberg-Marquardt steps at most…
constexpr double kStereoEps = 1e-9;     // …or until the error changes less than this (OpenCV's units)

std::string size_text(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

void check_sizes(std::span<const vision::CalibrationImage> left, std::span<const vision::CalibrationImage> right) {
  if (left.size() != right.size())
    throw InputError("stereo calibration: " + std::to_string(left.size()) + " left images but " +
                     std::to_string(right.size()) + " right ones, expected one right image per left one");
  if (left.empty()) throw InputError("stereo calibration: no image pairs");
  const cv::Size first = left.front().bgr.size();
  const auto check = [&](const vision::CalibrationImage& im) {
    if (im.bgr.size() != first)
      throw InputError(im.name + ": the image is " + size_text(im.bgr.size()) + ", the first (" + left.front().name +
                       ") is " + size_text(first) + ": calibrate on pairs of one resolution");
  };
  for (std::size_t i = 0; i < left.size(); ++i) {
    check(left[i]);
    check(right[i]);
  }
}

cv::Matx33d matrix_of(const robot::Lens& lens) {
  return {lens.fx, 0.0, robot::to_opencv_cx(lens.cx), 0.0, lens.fy, robot::to_opencv_cx(lens.cy), 0.0, 0.0, 1.0};
}

std::array<double, 5> array_of(const cv::Mat& d) {
  std::array<double, 5> out{};
  for (int i = 0; i < 5 && i < static_cast<int>(d.total()); ++i) out[static_cast<std::size_t>(i)] = d.at<double>(i);
  return out;
}

}  // namespace

StereoCalibration rig_of_camera(const robot::CameraParams& camera) {
  const robot::Lens lens = robot::lens_of(camera);
  StereoCalibration c;
  c.width_px = camera.width_px;
  c.height_px = camera.height_px;
  c.k_left = c.k_right = matrix_of(lens);
  c.d_left = c.d_right = lens.k;
  c.t = cv::Vec3d(-camera.baseline_m, 0.0, 0.0);
  return c;
}

robot::CameraParams camera_of_side(const StereoCalibration& c, bool right, robot::CameraParams camera) {
  const cv::Matx33d& k = right ? c.k_right : c.k_left;
  camera.width_px = c.width_px;
  camera.height_px = c.height_px;
  return robot::with_intrinsics(camera, {k(0, 0), k(1, 1), k(0, 2), k(1, 2)}, right ? c.d_right : c.d_left);
}

StereoCalibrationRun calibrate_stereo(std::span<const vision::CalibrationImage> left,
                                      std::span<const vision::CalibrationImage> right,
                                      const vision::ChessboardSpec& board) {
  check_sizes(left, right);
  StereoCalibrationRun run;
  std::vector<std::vector<cv::Point2f>> found_left, found_right;
  for (std::size_t i = 0; i < left.size(); ++i) {
    auto l = vision::find_chessboard_corners(left[i].bgr, board);
    auto r = vision::find_chessboard_corners(right[i].bgr, board);
    if (l && r) {
      found_left.push_back(std::move(*l));
      found_right.push_back(std::move(*r));
      continue;
    }
    const char* which = !l && !r ? "in neither image" : !l ? "in the left image" : "in the right image";
    run.skipped.push_back(left[i].name + " | " + right[i].name + ": no " + vision::board_size_text(board) +
                          " board " + which);
  }
  const int used = static_cast<int>(found_left.size());
  if (used < kMinStereoCalibrationPairs)
    throw InputError("the chessboard was found in both images of only " + std::to_string(used) + " of the " +
                     std::to_string(left.size()) + " pairs, expected at least " +
                     std::to_string(kMinStereoCalibrationPairs) + " (docs/stereo.md: 15-25 pairs across the field)");
  const std::vector<std::vector<cv::Point3f>> object(found_left.size(), vision::chessboard_points(board));
  const cv::Size size = left.front().bgr.size();
  cv::Mat k1, d1, k2, d2, r, t, e, f;
  std::vector<cv::Mat> rvecs, tvecs;
  cv::calibrateCamera(object, found_left, size, k1, d1, rvecs, tvecs);
  cv::calibrateCamera(object, found_right, size, k2, d2, rvecs, tvecs);
  StereoCalibration& c = run.calibration;
  c.rms_px = cv::stereoCalibrate(object, found_left, found_right, k1, d1, k2, d2, size, r, t, e, f, kStereoFlags,
                                 cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, kStereoIterations,
                                                  kStereoEps));
  c.width_px = size.width;
  c.height_px = size.height;
  c.k_left = cv::Matx33d(k1);
  c.k_right = cv::Matx33d(k2);
  c.d_left = array_of(d1);
  c.d_right = array_of(d2);
  c.r = cv::Matx33d(r);
  c.t = cv::Vec3d(t);
  c.board = board;
  c.pairs_used = used;
  return run;
}

}  // namespace robocop::stereo
