#include "vision/camera_calibration_file.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <opencv2/core/persistence.hpp>
#include <yaml-cpp/yaml.h>

#include "common/errors.h"
#include "config/atomic_file.h"
#include "config/format.h"
#include "robot/lens.h"

namespace robocop::vision {

namespace {

constexpr int kMaxImagePx = 4096;          // [px] image_width / height: no camera is larger (the robot file takes up to 1920x1080)
constexpr double kMaxFocalPx = 100000.0;   // the robot file's camera.fx_px / fy_px bound
constexpr double kMaxRadial = 100.0;       // the robot file's camera.k1, k2, k3 bound
constexpr double kMaxTangential = 1.0;     // the robot file's camera.p1, p2 bound
constexpr double kMaxSquareM = 1.0;        // [m] a printed board's square is smaller
constexpr double kMaxRmsPx = 4096.0;       // [px] no reprojection error is larger than the image
constexpr int kMaxImagesUsed = 1000000;    // a count, bounded only to stay an int

const char* const kKeys[] = {"image_width", "image_height", "camera_matrix", "distortion_coefficients",
                             "rms_px", "board", "square_m", "images_used"};

// OpenCV writes this first line; YAML parsers other than OpenCV's refuse it.
constexpr const char* kFileStorageHeader = "%YAML:1.0";

// The largest matrix the file holds: the 3x3 camera matrix, the 1x5 distortion.
constexpr int kMaxMatrixSide = 5;

// One file being read: its name for messages and its root.
struct Reader {
  const std::string& source;
  cv::FileNode root;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw InputError(source + ": " + key + ": " + message);
  }
  cv::FileNode node(const char* key) const {
    const cv::FileNode n = root[key];
    if (n.empty() || n.isNone()) fail(key, "missing");
    return n;
  }
  int integer(const char* key, int lo, int hi) const {
    const cv::FileNode n = node(key);
    if (!n.isInt()) fail(key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    const int v = static_cast<int>(n);
    if (v < lo || v > hi)
      fail(key, "got " + std::to_string(v) + ", expected an integer in [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
    return v;
  }
  double number(const char* key, double lo, double hi, bool lo_open) const {
    const cv::FileNode n = node(key);
    if (!n.isReal() && !n.isInt()) fail(key, "expected a number");
    return checked(key, static_cast<double>(n), lo, hi, lo_open);
  }
  double checked(const std::string& key, double v, double lo, double hi, bool lo_open) const {
    const std::string got = config::num9(v);
    if (!std::isfinite(v)) fail(key, config::concat({"got ", got, ", expected a finite number"}));
    if ((lo_open ? !(v > lo) : !(v >= lo)) || !(v <= hi))
      fail(key, config::concat({"got ", got, ", expected a number in ", lo_open ? "(" : "[", config::num9(lo), ", ",
                                config::num9(hi), "]"}));
    return v;
  }
  // The matrix node's rows, cols and data are checked before OpenCV reads
  // it: OpenCV allocates rows x cols as given (a garbled "rows" asked it for
  // gigabytes).
  void check_matrix_shape(const char* key, const cv::FileNode& n) const {
    const cv::FileNode rows = n["rows"], cols = n["cols"], data = n["data"];
    if (!rows.isInt() || !cols.isInt() || !data.isSeq() || !n["dt"].isString())
      fail(key, "expected an !!opencv-matrix (rows, cols, dt, data)");
    const int r = static_cast<int>(rows), c = static_cast<int>(cols);
    if (r < 1 || c < 1 || r > kMaxMatrixSide || c > kMaxMatrixSide)
      fail(key, "got a " + std::to_string(r) + "x" + std::to_string(c) + " matrix, expected at most " +
                    std::to_string(kMaxMatrixSide) + "x" + std::to_string(kMaxMatrixSide));
    if (data.size() != static_cast<std::size_t>(r) * static_cast<std::size_t>(c))
      fail(key, "got " + std::to_string(data.size()) + " numbers in data, expected rows x cols = " +
                    std::to_string(r * c));
  }
  cv::Mat matrix(const char* key) const {
    const cv::FileNode n = node(key);
    cv::Mat m;
    if (n.isMap()) check_matrix_shape(key, n);
    try {
      if (n.isMap()) n >> m;
    } catch (const cv::Exception& e) {
      fail(key, "not a readable !!opencv-matrix (" + e.msg + ")");
    }
    if (m.empty() || m.channels() != 1) fail(key, "expected an !!opencv-matrix of numbers");
    m.convertTo(m, CV_64F);
    return m;
  }
};

void read_camera_matrix(const Reader& r, CameraCalibration& c) {
  const cv::Mat k = r.matrix("camera_matrix");
  if (k.rows != 3 || k.cols != 3)
    r.fail("camera_matrix", "got a " + std::to_string(k.rows) + "x" + std::to_string(k.cols) + " matrix, expected 3x3");
  const auto at = [&k](int i, int j) { return k.at<double>(i, j); };
  if (at(0, 1) != 0.0) r.fail("camera_matrix", "got skew " + config::num9(at(0, 1)) + ", expected 0 (no skew)");
  if (at(1, 0) != 0.0 || at(2, 0) != 0.0 || at(2, 1) != 0.0 || at(2, 2) != 1.0)
    r.fail("camera_matrix", "expected the form [fx 0 cx; 0 fy cy; 0 0 1]");
  c.fx = r.checked("camera_matrix fx", at(0, 0), 0.0, kMaxFocalPx, true);
  c.fy = r.checked("camera_matrix fy", at(1, 1), 0.0, kMaxFocalPx, true);
  c.cx = r.checked("camera_matrix cx", at(0, 2), 0.0, c.width_px, true);
  c.cy = r.checked("camera_matrix cy", at(1, 2), 0.0, c.height_px, true);
  if (c.cx >= c.width_px) r.fail("camera_matrix cx", "got " + config::num9(c.cx) + ", expected less than image_width");
  if (c.cy >= c.height_px) r.fail("camera_matrix cy", "got " + config::num9(c.cy) + ", expected less than image_height");
}

void read_distortion(const Reader& r, CameraCalibration& c) {
  const cv::Mat d = r.matrix("distortion_coefficients");
  if (d.total() != 5 || (d.rows != 1 && d.cols != 1))
    r.fail("distortion_coefficients", "got " + std::to_string(d.rows) + "x" + std::to_string(d.cols) +
                                          ", expected 1x5: k1, k2, p1, p2, k3 (OpenCV's default model)");
  const char* names[] = {"k1", "k2", "p1", "p2", "k3"};
  for (int i = 0; i < 5; ++i) {
    const double bound = (i == 2 || i == 3) ? kMaxTangential : kMaxRadial;
    c.distortion[static_cast<std::size_t>(i)] =
        r.checked(std::string("distortion_coefficients ") + names[i], d.at<double>(i), -bound, bound, false);
  }
}

void read_board(const Reader& r, CameraCalibration& c) {
  const cv::FileNode b = r.node("board");
  if (!b.isString()) r.fail("board", "expected a string such as \"9x6\" (inner corners)");
  const auto size = parse_board_size(static_cast<std::string>(b));
  if (!size) r.fail("board", "got '" + static_cast<std::string>(b) + "', expected inner corners such as \"9x6\"");
  c.board.cols = (*size)[0];
  c.board.rows = (*size)[1];
  c.board.square_m = r.number("square_m", 0.0, kMaxSquareM, true);
}

}  // namespace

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

namespace {

// The file's shape checked with yaml-cpp before OpenCV's FileStorage parses
// it: OpenCV 4.6's parser aborts the process on some malformed inputs (a
// std::length_error thrown through a noexcept function, found by fuzzing),
// so only a well-formed file of the expected shape reaches it: after the
// "%YAML:1.0" line (OpenCV's, not YAML's own directive), a map of scalars
// and of matrices (maps of scalars and one flat sequence of scalars).
void check_shape(const std::string& text, const std::string& source) {
  std::string body = text;
  if (body.rfind(kFileStorageHeader, 0) == 0) body.erase(0, std::strlen(kFileStorageHeader));
  YAML::Node root;
  try {
    root = YAML::Load(body);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": not an OpenCV FileStorage YAML file (" + e.msg + ")");
  }
  // Keys are lower-case names, values printable ASCII: what OpenCV writes.
  const auto name = [](const YAML::Node& n) {
    if (!n.IsScalar() || n.Scalar().empty()) return false;
    for (const char ch : n.Scalar())
      if (!((ch >= 'a' && ch <= 'z') || ch == '_')) return false;
    return true;
  };
  const auto printable = [](const YAML::Node& n) {
    for (const char ch : n.Scalar())
      if (ch < 0x20 || ch > 0x7e) return false;
    return true;
  };
  const auto flat = [&printable](const YAML::Node& n) {
    if (n.IsScalar()) return printable(n);
    if (!n.IsSequence()) return false;
    for (const YAML::Node& e : n)
      if (!e.IsScalar() || !printable(e)) return false;
    return true;
  };
  const auto bad = [&source] {
    throw InputError(source + ": not an OpenCV FileStorage YAML file, expected a map of the keys in docs/camera_calibration.md");
  };
  if (!root.IsMap()) bad();
  for (const auto& kv : root) {
    if (!name(kv.first)) bad();
    if (kv.second.IsMap()) {
      for (const auto& m : kv.second)
        if (!name(m.first) || !flat(m.second)) bad();
    } else if (!kv.second.IsScalar() || !printable(kv.second)) {
      bad();
    }
  }
}

}  // namespace

CameraCalibration parse_camera_calibration(const std::string& text, const std::string& source) {
  check_shape(text, source);
  cv::FileStorage fs;
  try {
    fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  } catch (const cv::Exception& e) {
    throw InputError(source + ": not an OpenCV FileStorage YAML file (" + e.msg + ")");
  }
  if (!fs.isOpened() || !fs.root().isMap())
    throw InputError(source + ": not an OpenCV FileStorage YAML file, expected a map of the keys in docs/camera_calibration.md");
  const Reader r{source, fs.root()};
  const std::set<std::string> known(std::begin(kKeys), std::end(kKeys));
  for (const std::string& key : r.root.keys())
    if (!known.count(key)) r.fail(key, "unknown key, expected one of image_width, image_height, camera_matrix, "
                                       "distortion_coefficients, rms_px, board, square_m, images_used");
  CameraCalibration c;
  c.width_px = r.integer("image_width", 1, kMaxImagePx);
  c.height_px = r.integer("image_height", 1, kMaxImagePx);
  read_camera_matrix(r, c);
  read_distortion(r, c);
  c.rms_px = r.number("rms_px", 0.0, kMaxRmsPx, false);
  read_board(r, c);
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
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": no such calibration file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a folder, expected a calibration file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the calibration file");
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().empty()) throw InputError(path + ": the calibration file is empty");
  return parse_camera_calibration(text.str(), path);
}

}  // namespace robocop::vision
