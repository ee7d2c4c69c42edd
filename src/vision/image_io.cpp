#include "vision/image_io.h"

#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "common/errors.h"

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

cv::Mat read(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": no such image file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory, expected an image file");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw InputError(path + ": cannot open the image file");
    if (probe.peek() == std::ifstream::traits_type::eof()) throw InputError(path + ": the image file is empty");
  }
  cv::Mat img;
  try {
    img = cv::imread(path, cv::IMREAD_UNCHANGED);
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
  bool ok = false;
  try {
    ok = cv::imwrite(path, image);
  } catch (const cv::Exception& e) {
    throw InputError(path + ": cannot write the image (" + e.msg + ")");
  }
  if (!ok) throw InputError(path + ": cannot write the image (unknown extension or unwritable path)");
}

}  // namespace robocop::vision
