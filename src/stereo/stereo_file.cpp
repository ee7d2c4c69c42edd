#include "stereo/stereo_file.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/core/persistence.hpp>

#include "common/errors.h"
#include "config/atomic_file.h"
#include "config/format.h"
#include "robot/lens.h"
#include "vision/camera_calibration_file.h"
#include "vision/file_storage.h"

namespace robocop::stereo {

namespace {

constexpr double kMaxRmsPx = 4096.0;    // [px] no reprojection error is larger than the image
constexpr int kMaxPairsUsed = 1000000;  // a count, bounded only to stay an int
constexpr const char* kDoc = "docs/stereo.md";

const char* const kKeys[] = {"image_width", "image_height", "camera_matrix_left", "distortion_left",
                             "camera_matrix_right", "distortion_right", "rotation", "translation",
                             "rms_px", "board", "square_m", "pairs_used"};

using Reader = vision::FileStorageReader;

cv::Matx33d camera_matrix(const Reader& r, const char* key, int w, int h) {
  const vision::Intrinsics k = r.camera_matrix(key, w, h);
  return {k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0};
}

cv::Matx33d rotation(const Reader& r) {
  const cv::Mat m = r.matrix("rotation");
  if (m.rows != 3 || m.cols != 3)
    r.fail("rotation", "got a " + std::to_string(m.rows) + "x" + std::to_string(m.cols) + " matrix, expected 3x3");
  const cv::Matx33d rot(m);
  for (int i = 0; i < 9; ++i)
    if (!std::isfinite(rot.val[i])) r.fail("rotation", "got a non-finite entry, expected a rotation matrix");
  const cv::Matx33d off = rot.t() * rot - cv::Matx33d::eye();
  double worst = std::abs(cv::determinant(rot) - 1.0);
  for (int i = 0; i < 9; ++i) worst = std::max(worst, std::abs(off.val[i]));
  if (!(worst <= kRotationTolerance))
    r.fail("rotation", "not a rotation (RtR - I or det R - 1 off by " + config::num9(worst) +
                           "), expected an orthonormal matrix of determinant +1");
  return rot;
}

cv::Vec3d translation(const Reader& r) {
  const cv::Mat m = r.matrix("translation");
  if (m.total() != 3 || (m.rows != 1 && m.cols != 1))
    r.fail("translation", "got a " + std::to_string(m.rows) + "x" + std::to_string(m.cols) + " matrix, expected 3x1 [m]");
  const cv::Vec3d t(m.at<double>(0), m.at<double>(1), m.at<double>(2));
  const double b = cv::norm(t);
  if (!std::isfinite(b) || !(b > 0.0) || b > kMaxBaselineM)
    r.fail("translation", "got a baseline of " + config::num9(b) + " m, expected one in (0, " +
                              config::num9(kMaxBaselineM) + "] m");
  return t;
}

void check_lens(const Reader& r, const StereoCalibration& c, bool right) {
  const robot::CameraParams cam = camera_of_side(c, right, robot::CameraParams{});
  if (const auto why = robot::lens_issue(robot::lens_of(cam)))
    r.fail(right ? "distortion_right" : "distortion_left", *why + ", expected a lens model that rises across the image");
}

cv::Mat row_of(const std::array<double, 5>& d) { return (cv::Mat_<double>(1, 5) << d[0], d[1], d[2], d[3], d[4]); }

}  // namespace

std::string stereo_calibration_to_yaml(const StereoCalibration& c) {
  cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  fs << "image_width" << c.width_px << "image_height" << c.height_px;
  fs << "camera_matrix_left" << cv::Mat(c.k_left) << "distortion_left" << row_of(c.d_left);
  fs << "camera_matrix_right" << cv::Mat(c.k_right) << "distortion_right" << row_of(c.d_right);
  fs << "rotation" << cv::Mat(c.r) << "translation" << cv::Mat(c.t);
  fs << "rms_px" << c.rms_px << "board" << vision::board_size_text(c.board) << "square_m" << c.board.square_m
     << "pairs_used" << c.pairs_used;
  return fs.releaseAndGetString();
}

void save_stereo_calibration(const StereoCalibration& calibration, const std::string& path) {
  try {
    config::write_file_atomically(path, stereo_calibration_to_yaml(calibration));
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
}

StereoCalibration parse_stereo_calibration(const std::string& text, const std::string& source) {
  const cv::FileStorage fs = vision::open_file_storage(text, source, kDoc);
  const Reader r{source, fs.root()};
  r.reject_unknown_keys(kKeys);
  StereoCalibration c;
  c.width_px = r.integer("image_width", 1, vision::kMaxCalibrationImagePx);
  c.height_px = r.integer("image_height", 1, vision::kMaxCalibrationImagePx);
  c.k_left = camera_matrix(r, "camera_matrix_left", c.width_px, c.height_px);
  c.d_left = r.distortion("distortion_left");
  c.k_right = camera_matrix(r, "camera_matrix_right", c.width_px, c.height_px);
  c.d_right = r.distortion("distortion_right");
  c.r = rotation(r);
  c.t = translation(r);
  c.rms_px = r.number("rms_px", 0.0, kMaxRmsPx, false);
  c.board = vision::read_board(r);
  c.pairs_used = r.integer("pairs_used", 0, kMaxPairsUsed);
  check_lens(r, c, false);
  check_lens(r, c, true);
  return c;
}

StereoCalibration load_stereo_calibration(const std::string& path) {
  return parse_stereo_calibration(vision::read_calibration_text(path), path);
}

}  // namespace robocop::stereo
