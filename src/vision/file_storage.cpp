#include "vision/file_storage.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "common/errors.h"
#include "config/format.h"

namespace robocop::vision {

namespace {

// OpenCV writes this first line; YAML parsers other than OpenCV's refuse it.
constexpr const char* kFileStorageHeader = "%YAML:1.0";
constexpr double kMaxFocalPx = 100000.0;   // the robot file's camera.fx_px / fy_px bound
constexpr double kMaxRadial = 100.0;       // the robot file's camera.k1, k2, k3 bound
constexpr double kMaxTangential = 1.0;     // the robot file's camera.p1, p2 bound

// Keys are lower-case names, values printable ASCII: what OpenCV writes.
bool is_name(const YAML::Node& n) {
  if (!n.IsScalar() || n.Scalar().empty()) return false;
  for (const char ch : n.Scalar())
    if (!((ch >= 'a' && ch <= 'z') || ch == '_')) return false;
  return true;
}
bool printable(const YAML::Node& n) {
  for (const char ch : n.Scalar())
    if (ch < 0x20 || ch > 0x7e) return false;
  return true;
}
bool flat(const YAML::Node& n) {
  if (n.IsScalar()) return printable(n);
  if (!n.IsSequence()) return false;
  for (const YAML::Node& e : n)
    if (!e.IsScalar() || !printable(e)) return false;
  return true;
}

void check_file_storage_shape(const std::string& text, const std::string& source, const std::string& doc) {
  std::string body = text;
  if (body.rfind(kFileStorageHeader, 0) == 0) body.erase(0, std::strlen(kFileStorageHeader));
  YAML::Node root;
  try {
    root = YAML::Load(body);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": not an OpenCV FileStorage YAML file (" + e.msg + ")");
  }
  const auto bad = [&] {
    throw InputError(source + ": not an OpenCV FileStorage YAML file, expected a map of the keys in " + doc);
  };
  if (!root.IsMap()) bad();
  for (const auto& kv : root) {
    if (!is_name(kv.first)) bad();
    if (kv.second.IsMap()) {
      for (const auto& m : kv.second)
        if (!is_name(m.first) || !flat(m.second)) bad();
    } else if (!kv.second.IsScalar() || !printable(kv.second)) {
      bad();
    }
  }
}

}  // namespace

cv::FileStorage open_file_storage(const std::string& text, const std::string& source, const std::string& doc) {
  check_file_storage_shape(text, source, doc);
  cv::FileStorage fs;
  try {
    fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  } catch (const cv::Exception& e) {
    throw InputError(source + ": not an OpenCV FileStorage YAML file (" + e.msg + ")");
  }
  if (!fs.isOpened() || !fs.root().isMap())
    throw InputError(source + ": not an OpenCV FileStorage YAML file, expected a map of the keys in " + doc);
  return fs;
}

std::string read_calibration_text(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": no such calibration file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a folder, expected a calibration file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the calibration file");
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().empty()) throw InputError(path + ": the calibration file is empty");
  return text.str();
}

void FileStorageReader::fail(const std::string& key, const std::string& message) const {
  throw InputError(source + ": " + key + ": " + message);
}

void FileStorageReader::reject_unknown_keys(std::span<const char* const> keys) const {
  std::string list;
  for (const char* k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
  for (const std::string& key : root.keys()) {
    bool known = false;
    for (const char* k : keys) known = known || key == k;
    if (!known) fail(key, "unknown key, expected one of " + list);
  }
}

cv::FileNode FileStorageReader::node(const char* key) const {
  const cv::FileNode n = root[key];
  if (n.empty() || n.isNone()) fail(key, "missing");
  return n;
}

int FileStorageReader::integer(const char* key, int lo, int hi) const {
  const cv::FileNode n = node(key);
  if (!n.isInt()) fail(key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  const int v = static_cast<int>(n);
  if (v < lo || v > hi)
    fail(key, "got " + std::to_string(v) + ", expected an integer in [" + std::to_string(lo) + ", " +
                  std::to_string(hi) + "]");
  return v;
}

double FileStorageReader::number(const char* key, double lo, double hi, bool lo_open) const {
  const cv::FileNode n = node(key);
  if (!n.isReal() && !n.isInt()) fail(key, "expected a number");
  return checked(key, static_cast<double>(n), lo, hi, lo_open);
}

double FileStorageReader::checked(const std::string& key, double v, double lo, double hi, bool lo_open) const {
  const std::string got = config::num9(v);
  if (!std::isfinite(v)) fail(key, config::concat({"got ", got, ", expected a finite number"}));
  if ((lo_open ? !(v > lo) : !(v >= lo)) || !(v <= hi))
    fail(key, config::concat({"got ", got, ", expected a number in ", lo_open ? "(" : "[", config::num9(lo), ", ",
                              config::num9(hi), "]"}));
  return v;
}

void FileStorageReader::check_matrix_shape(const char* key, const cv::FileNode& n) const {
  const cv::FileNode rows = n["rows"], cols = n["cols"], data = n["data"];
  if (!rows.isInt() || !cols.isInt() || !data.isSeq() || !n["dt"].isString())
    fail(key, "expected an !!opencv-matrix (rows, cols, dt, data)");
  const int r = static_cast<int>(rows), c = static_cast<int>(cols);
  constexpr int side = kMaxFileStorageMatrixSide;
  if (r < 1 || c < 1 || r > side || c > side)
    fail(key, "got a " + std::to_string(r) + "x" + std::to_string(c) + " matrix, expected at most " +
                  std::to_string(side) + "x" + std::to_string(side));
  if (data.size() != static_cast<std::size_t>(r) * static_cast<std::size_t>(c))
    fail(key, "got " + std::to_string(data.size()) + " numbers in data, expected rows x cols = " +
                  std::to_string(r * c));
}

cv::Mat FileStorageReader::matrix(const char* key) const {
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

Intrinsics FileStorageReader::camera_matrix(const char* key, int width_px, int height_px) const {
  const cv::Mat k = matrix(key);
  const std::string name = key;
  if (k.rows != 3 || k.cols != 3)
    fail(key, "got a " + std::to_string(k.rows) + "x" + std::to_string(k.cols) + " matrix, expected 3x3");
  const auto at = [&k](int i, int j) { return k.at<double>(i, j); };
  if (at(0, 1) != 0.0) fail(key, "got skew " + config::num9(at(0, 1)) + ", expected 0 (no skew)");
  if (at(1, 0) != 0.0 || at(2, 0) != 0.0 || at(2, 1) != 0.0 || at(2, 2) != 1.0)
    fail(key, "expected the form [fx 0 cx; 0 fy cy; 0 0 1]");
  Intrinsics c;
  c.fx = checked(name + " fx", at(0, 0), 0.0, kMaxFocalPx, true);
  c.fy = checked(name + " fy", at(1, 1), 0.0, kMaxFocalPx, true);
  c.cx = checked(name + " cx", at(0, 2), 0.0, width_px, true);
  c.cy = checked(name + " cy", at(1, 2), 0.0, height_px, true);
  if (c.cx >= width_px) fail(name + " cx", "got " + config::num9(c.cx) + ", expected less than image_width");
  if (c.cy >= height_px) fail(name + " cy", "got " + config::num9(c.cy) + ", expected less than image_height");
  return c;
}

std::array<double, 5> FileStorageReader::distortion(const char* key) const {
  const cv::Mat d = matrix(key);
  if (d.total() != 5 || (d.rows != 1 && d.cols != 1))
    fail(key, "got " + std::to_string(d.rows) + "x" + std::to_string(d.cols) +
                  ", expected 1x5: k1, k2, p1, p2, k3 (OpenCV's default model)");
  const char* names[] = {"k1", "k2", "p1", "p2", "k3"};
  std::array<double, 5> out{};
  for (int i = 0; i < 5; ++i) {
    const double bound = (i == 2 || i == 3) ? kMaxTangential : kMaxRadial;
    out[static_cast<std::size_t>(i)] = checked(std::string(key) + " " + names[i], d.at<double>(i), -bound, bound, false);
  }
  return out;
}

}  // namespace robocop::vision
