#include "vision/image_io.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "common/errors.h"
#include "config/atomic_file.h"

namespace robocop::vision {

namespace {

std::string depth_name(int depth) {
  switch (depth) {
    case CV_8U: return "8-bit unsigned";
    case CV_8S: return "8-bit signed";
    case CV_16U: return "16-bit unsigned";
    case CV_16S: return "16-bit signed";
    case CV_32S: return "32-bit integer";
    case CV_32F: return "32-bit float";
    case CV_64F: return "64-bit float";
    default: return "depth " + std::to_string(depth);
  }
}

// A camera's JPEG or PNG is far below this; a larger file is refused unread.
constexpr std::uintmax_t kMaxImageBytes = 64u * 1024 * 1024;
// JPEG's end-of-image marker must stand within this many bytes of the end
// (some writers pad a few bytes after it).
constexpr std::size_t kJpegTailBytes = 64;

std::uint32_t crc32(const unsigned char* data, std::size_t n) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;  // PNG's CRC-32 polynomial
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) c = table[(c ^ data[i]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

// "" when a PNG's chunks are whole, their CRCs right, and IEND ends them.
std::string png_problem(const std::vector<unsigned char>& b) {
  std::size_t at = 8;
  while (at + 12 <= b.size()) {
    const std::uint32_t len = be32(&b[at]);
    if (len > b.size() - at - 12) return "a chunk runs past the end of the file (truncated?)";
    if (crc32(&b[at + 4], len + 4) != be32(&b[at + 8 + len])) return "a chunk's CRC is wrong (corrupt)";
    if (std::memcmp(&b[at + 4], "IEND", 4) == 0) return "";
    at += 12 + len;
  }
  return "it ends before its IEND chunk (truncated?)";
}

// Libraries decode damaged JPEGs and PNGs to a grey or partial picture with
// only a warning; here an incomplete file is an error.
void check_complete(const std::vector<unsigned char>& b, const std::string& path) {
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() >= 8 && std::memcmp(b.data(), kPng, 8) == 0) {
    if (const std::string p = png_problem(b); !p.empty()) throw InputError(path + ": a damaged PNG: " + p);
  } else if (b.size() >= 2 && b[0] == 0xFF && b[1] == 0xD8) {
    const std::size_t from = b.size() > kJpegTailBytes ? b.size() - kJpegTailBytes : 0;
    bool eoi = false;
    for (std::size_t i = from; i + 1 < b.size(); ++i) eoi = eoi || (b[i] == 0xFF && b[i + 1] == 0xD9);
    if (!eoi) throw InputError(path + ": a damaged JPEG: it ends without its end-of-image marker (truncated?)");
  }
}

std::vector<unsigned char> read_bytes(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": no such image file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory, expected an image file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxImageBytes)
    throw InputError(path + ": the image file is " + std::to_string(size) + " bytes, expected at most " +
                     std::to_string(kMaxImageBytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the image file");
  std::vector<unsigned char> bytes(static_cast<std::size_t>(ec ? 0 : size));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (in.bad() || static_cast<std::size_t>(in.gcount()) != bytes.size()) throw InputError(path + ": cannot read the image file");
  if (bytes.empty()) throw InputError(path + ": the image file is empty");
  return bytes;
}

cv::Mat read(const std::string& path) {
  const std::vector<unsigned char> bytes = read_bytes(path);
  check_complete(bytes, path);
  cv::Mat img;
  try {
    img = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw InputError(path + ": cannot decode the image (" + e.msg + ")");
  }
  if (img.empty()) throw InputError(path + ": cannot decode the image (not a format OpenCV reads, or corrupt)");
  return img;
}

}  // namespace

void check_bgr_image(const cv::Mat& image, const std::string& what) {
  if (image.empty() || image.cols <= 0 || image.rows <= 0) throw InputError(what + ": the image is empty");
  if (image.dims != 2) throw InputError(what + ": expected a 2-D image");
  if (image.depth() != CV_8U)
    throw InputError(what + ": the image is " + depth_name(image.depth()) + ", expected 8-bit unsigned per channel");
  if (image.channels() != 3)
    throw InputError(what + ": the image has " + std::to_string(image.channels()) +
                     " channel(s), expected 3 (BGR colour)");
}

cv::Mat load_bgr_image(const std::string& path) {
  cv::Mat img = read(path);
  check_bgr_image(img, path);
  return img;
}

cv::Mat load_grey_or_bgr_image(const std::string& path) {
  cv::Mat img = read(path);
  if (img.depth() != CV_8U)
    throw InputError(path + ": the image is " + depth_name(img.depth()) + ", expected 8-bit unsigned per channel");
  if (img.channels() != 1 && img.channels() != 3)
    throw InputError(path + ": the image has " + std::to_string(img.channels()) +
                     " channels, expected 1 (grey) or 3 (BGR colour)");
  return img;
}

void save_image(const cv::Mat& image, const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  std::vector<unsigned char> bytes;
  bool ok = false;
  try {
    ok = !ext.empty() && cv::imencode(ext, image, bytes);
  } catch (const cv::Exception& e) {
    throw InputError(path + ": cannot encode the image (" + e.msg + ")");
  }
  if (!ok) throw InputError(path + ": cannot encode the image (expected a name ending in .png, .jpg, .bmp, ...)");
  config::write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace robocop::vision
