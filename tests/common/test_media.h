// Camera material for the real robot's tests, made with OpenCV's own writers
// (as a recording would be): MJPG video files and per-frame images that are
// each different (a grey bar three columns further per frame over dark
// noise seeded by the frame's index, so test_frame(i) is the same image every
// time), each carrying its index in a row of twelve black or white squares at
// the bottom (frame_index() reads it back through JPEG), optionally followed
// by copies of the last frame (a frozen camera).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace robocop::testing {

constexpr int kIndexBits = 12;
constexpr int kIndexSquarePx = 16;

inline cv::Mat test_frame(int index, int width, int height) {
  cv::Mat f(height, width, CV_8UC3, cv::Scalar(6, 6, 6));
  cv::Mat noise(height, width, CV_8UC3);
  cv::RNG rng(static_cast<std::uint64_t>(index) + 1);
  rng.fill(noise, cv::RNG::UNIFORM, cv::Scalar::all(0), cv::Scalar::all(4));
  f += noise;
  const int x = (index * 3) % std::max(1, width - 8);
  cv::rectangle(f, cv::Rect(x, height / 4, 8, height / 2), cv::Scalar(60, 60, 60), cv::FILLED);
  for (int b = 0; b < kIndexBits; ++b) {
    const cv::Scalar level = ((index >> b) & 1) ? cv::Scalar::all(255) : cv::Scalar::all(0);
    cv::rectangle(f, cv::Rect(b * kIndexSquarePx, height - kIndexSquarePx, kIndexSquarePx, kIndexSquarePx), level,
                  cv::FILLED);
  }
  return f;
}

// The index test_frame() drew into `f` (the squares' centres, thresholded at mid-grey).
inline int frame_index(const cv::Mat& f) {
  int index = 0;
  for (int b = 0; b < kIndexBits; ++b) {
    const cv::Vec3b c = f.at<cv::Vec3b>(f.rows - kIndexSquarePx / 2, b * kIndexSquarePx + kIndexSquarePx / 2);
    if (c[1] > 128) index |= 1 << b;
  }
  return index;
}

// `distinct` different frames, then `frozen` copies of the last one, at fps.
inline void write_test_video(const std::filesystem::path& path, int distinct, int frozen, double fps, int width = 320,
                             int height = 240) {
  cv::VideoWriter w(path.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, cv::Size(width, height));
  if (!w.isOpened()) throw std::runtime_error("cannot write " + path.string());
  cv::Mat last;
  for (int i = 0; i < distinct; ++i) {
    last = test_frame(i, width, height);
    w.write(last);
  }
  for (int i = 0; i < frozen; ++i) w.write(last);
}

}  // namespace robocop::testing
