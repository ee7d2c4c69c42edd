#include "vision/camera_calibration_file.h"

#include <stdexcept>

#include <opencv2/core/persistence.hpp>

#include "common/errors.h"
#include "config/atomic_file.h"
#include "robot/lens.h"
#include "vision/file_storage.h"

namespace robocop::vision {

namespace {

constexpr double kMaxSquareM = 1.0;        // [m] a printed board's square is smaller
constexpr double kMaxRmsPx = 4096.0;       // [px] no reprojection error is larger than the image
constexpr int kMaxImagesUsed = 1000000;    // a count, bounded only to stay an int
constexpr const char* kDoc = "docs/camera_calibration.md";

const char* const kKeys[] = {"image_width", "image_height", "camera_matrix", "distortion_coefficients",
                             "rms_px", "board", "square_m", "images_used"};

using Reader = FileStorageReader;

}  // namespace

ChessboardSpec read_board(const FileStorageReader& r) {
  const cv::FileNode b = r.node("board");
  if (!b.isString()) r.fail("board", "expected a string such as \"9x6\" (inner corners)");
  const auto size = parse_board_size(static_cast<std::string>(b));
  if (!size) r.fail("board", "got '" + static_cast<std::string>(b) + "', expected inner corners such as \"9x6\"");
  return ChessboardSpec{(*size)[0], (*size)[1], r.number("square_m", 0.0, kMaxSquareM, true)};
}

std::string camera_calibration_to_yaml(const CameraCalibration& c) {
  cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  const cv::Mat k = (cv::Mat_<double>(3, 3) << c.fx, 0.0, c.cx, 0.0, c.fy, c.cy, 0.0, 0.0, 1.0);
  const cv::Mat d = (cv::Mat_<double>(1, 5) << c.distortion[0], c.distortion[1], c.distortion[2], c.distortion[3],
                     c.distortion[4]);
  fs << "image_width" << c.width_px << "image_height" << c.height_px << "camera_matrix" << k
     << "distortion_coefficients" << d << "rms_px" << c.rms_px << "board" << board_size_text(c.board) << "square_m"
     << c.board.square_m << "images_used" << c.images_used;
  return fs.releaseAndGetString();
}

void save_camera_calibration(const CameraCalibration& calibration, const std::string& path) {
  try {
    config::write_file_atomically(path, camera_calibration_to_yaml(calibration));
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
}

CameraCalibration parse_camera_calibration(const std::string& text, const std::string& source) {
  const cv::FileStorage fs = open_file_storage(text, source, kDoc);
  const Reader r{source, fs.root()};
  r.reject_unknown_keys(kKeys);
  CameraCalibration c;
  c.width_px = r.integer("image_width", 1, kMaxCalibrationImagePx);
  c.height_px = r.integer("image_height", 1, kMaxCalibrationImagePx);
  const Intrinsics k = r.camera_matrix("camera_matrix", c.width_px, c.height_px);
  c.fx = k.fx;
  c.fy = k.fy;
  c.cx = k.cx;
  c.cy = k.cy;
  c.distortion = r.distortion("distortion_coefficients");
  c.rms_px = r.number("rms_px", 0.0, kMaxRmsPx, false);
  c.board = read_board(r);
  c.images_used = r.integer("images_used", 1, kMaxImagesUsed);
  robot::CameraParams size;
  size.width_px = c.width_px;
  size.height_px = c.height_px;
  const robot::CameraParams cam = camera_with(c, size);
  if (const auto why = robot::lens_issue(robot::lens_of(cam)))
    r.fail("distortion_coefficients", *why + ", expected a lens model that rises across the image");
  return c;
}

CameraCalibration load_camera_calibration(const std::string& path) {
  return parse_camera_calibration(read_calibration_text(path), path);
}

}  // namespace robocop::vision
