// Strict reading of OpenCV FileStorage YAML files (the camera calibration
// file, camera_calibration_file.h, and the stereo one, stereo/stereo_file.h):
// one reader so that both files reject bad input the same way.
//
// check_file_storage_shape() parses the text with yaml-cpp before OpenCV
// does: OpenCV 4.6's parser aborts the process on some malformed inputs (a
// std::length_error thrown through a noexcept function, found by fuzzing),
// so only a well-formed file of the expected shape reaches it — after the
// "%YAML:1.0" line (OpenCV's, not YAML's own directive), a map of scalars and
// of matrices (maps of scalars and one flat sequence of scalars), keys of
// lower-case letters and '_', values printable ASCII. FileStorageReader then
// reads keys with their ranges; every failure is an InputError
// "<source>: <key>: <what was wrong>, expected <what>". Matrix nodes are
// checked (at most kMaxFileStorageMatrixSide a side, rows × cols numbers)
// before OpenCV reads them: it allocates rows × cols as given.
#pragma once

#include <array>
#include <span>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/core/persistence.hpp>

namespace robocop::vision {

// [px] a calibration file's image_width / height: no camera is larger (the robot file takes up to 1920x1080).
inline constexpr int kMaxCalibrationImagePx = 4096;
// The largest matrix side the files hold (a 1x5 distortion, a 3x3 matrix).
inline constexpr int kMaxFileStorageMatrixSide = 5;

// Opens `text` for reading once its shape passes (above). `doc` names where
// the keys are documented, for messages.
cv::FileStorage open_file_storage(const std::string& text, const std::string& source, const std::string& doc);

// The whole of a calibration file, InputError when it is missing, a folder, unreadable or empty.
std::string read_calibration_text(const std::string& path);

// Intrinsics of a [fx 0 cx; 0 fy cy; 0 0 1] camera matrix, OpenCV's convention.
struct Intrinsics {
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
};

// One file being read: its name for messages and its root.
struct FileStorageReader {
  const std::string& source;
  cv::FileNode root;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  // InputError naming the first key not in `keys`.
  void reject_unknown_keys(std::span<const char* const> keys) const;
  cv::FileNode node(const char* key) const;
  int integer(const char* key, int lo, int hi) const;
  double number(const char* key, double lo, double hi, bool lo_open) const;
  double checked(const std::string& key, double v, double lo, double hi, bool lo_open) const;
  // A matrix of numbers, as CV_64F.
  cv::Mat matrix(const char* key) const;
  // A camera matrix without skew, its principal point inside width × height.
  Intrinsics camera_matrix(const char* key, int width_px, int height_px) const;
  // OpenCV's five distortion coefficients k1, k2, p1, p2, k3, within the robot file's ranges.
  std::array<double, 5> distortion(const char* key) const;

private:
  void check_matrix_shape(const char* key, const cv::FileNode& n) const;
};

}  // namespace robocop::vision
