#include "vision/lens_correction.h"

#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace robocop::vision {

cv::Mat opencv_camera_matrix(const robot::Lens& lens) {
  return (cv::Mat_<double>(3, 3) << lens.fx, 0.0, robot::to_opencv_cx(lens.cx), 0.0, lens.fy,
          robot::to_opencv_cx(lens.cy), 0.0, 0.0, 1.0);
}

cv::Mat opencv_distortion(const robot::Lens& lens) {
  return (cv::Mat_<double>(1, 5) << lens.k[0], lens.k[1], lens.k[2], lens.k[3], lens.k[4]);
}

std::vector<std::int32_t> make_undistort_map(const robot::Lens& lens) {
  const cv::Mat k = opencv_camera_matrix(lens);
  cv::Mat exact;
  cv::initUndistortRectifyMap(k, opencv_distortion(lens), cv::Mat(), k, cv::Size(lens.width_px, lens.height_px),
                              CV_32FC2, exact, cv::noArray());
  std::vector<std::int32_t> map(static_cast<std::size_t>(lens.width_px) * static_cast<std::size_t>(lens.height_px));
  auto out = map.begin();
  for (int v = 0; v < lens.height_px; ++v)
    for (const cv::Vec2f& p : cv::Mat_<cv::Vec2f>(exact.row(v))) {
      // OpenCV's coordinates: pixel centres at whole numbers, so rounding finds the nearest.
      const long x = std::lround(p[0]), y = std::lround(p[1]);
      *out++ = x >= 0 && y >= 0 && x < lens.width_px && y < lens.height_px
                   ? static_cast<std::int32_t>(y * lens.width_px + x)
                   : -1;
    }
  return map;
}

namespace {
// The gather with the pixel size known to the compiler (memcpy of N bytes
// inlined). Three-byte pixels move as four-byte words (the fourth byte is the
// next pixel's, rewritten next), but for the last pixel of either image.
template <std::size_t N>
void gather(const std::uint8_t* src, const std::vector<std::int32_t>& map, std::uint8_t* dst) {
  constexpr std::size_t kWord = 4;
  const std::int32_t last = static_cast<std::int32_t>(map.size()) - 1;
  const std::size_t words = N == 3 && !map.empty() ? map.size() - 1 : 0;
  std::size_t i = 0;
  for (; i < words; ++i, dst += N) {
    const std::int32_t from = map[i];
    if (from < 0) {
      std::memset(dst, 0, N);
    } else if (from < last) {
      std::uint32_t word;
      std::memcpy(&word, src + static_cast<std::size_t>(from) * N, kWord);
      std::memcpy(dst, &word, kWord);
    } else {
      std::memcpy(dst, src + static_cast<std::size_t>(from) * N, N);
    }
  }
  for (; i < map.size(); ++i, dst += N) {
    if (map[i] < 0) std::memset(dst, 0, N);
    else std::memcpy(dst, src + static_cast<std::size_t>(map[i]) * N, N);
  }
}
}  // namespace

void undistort_frame(const cv::Mat& image, const std::vector<std::int32_t>& map, cv::Mat& out) {
  if ((image.type() != CV_8UC3 && image.type() != CV_8UC1) || !image.isContinuous() || image.total() != map.size())
    throw std::invalid_argument("undistort_frame: expected a continuous 8-bit 1- or 3-channel image of the map's size");
  out.create(image.rows, image.cols, image.type());
  if (image.channels() == 3) gather<3>(image.data, map, out.data);
  else gather<1>(image.data, map, out.data);
}

namespace {
// Sums of the coordinates of the pixels on one side of the box.
struct Middle {
  double sum = 0.0;
  long n = 0;
  void add(double v, long count = 1) {
    sum += v * static_cast<double>(count);
    n += count;
  }
  double at(double fallback) const { return n ? sum / static_cast<double>(n) : fallback; }
};
}  // namespace

MeasuredBox undistorted_box(const Blob& b, std::span<const Run> runs, const robot::Lens& lens) {
  const auto ideal = [&lens](double u, double v) {
    const auto ray = lens.ray_of_pixel(u, v);
    return ray ? std::array<double, 2>{lens.cx + lens.fx * (*ray)[0], lens.cy + lens.fy * (*ray)[1]}
               : std::array<double, 2>{u, v};
  };
  Middle top, bottom, left, right;  // the columns of the top and bottom rows' pixels, the rows at the sides
  for (const Run& r : runs) {
    const long len = r.x1 - r.x0;
    if (r.y == b.y) top.add((r.x0 + r.x1) / 2.0, len);
    if (r.y == b.y + b.h - 1) bottom.add((r.x0 + r.x1) / 2.0, len);
    if (r.x0 == b.x) left.add(r.y + 0.5);
    if (r.x1 == b.x + b.w) right.add(r.y + 0.5);
  }
  const double mid_x = b.x + b.w / 2.0, mid_y = b.y + b.h / 2.0;
  const double x0 = ideal(b.x, left.at(mid_y))[0], x1 = ideal(b.x + b.w, right.at(mid_y))[0];
  const double y0 = ideal(top.at(mid_x), b.y)[1], y1 = ideal(bottom.at(mid_x), b.y + b.h)[1];
  const auto centre = ideal(b.cx + 0.5, b.cy + 0.5);
  return {x0, y0, x1 - x0, y1 - y0, centre[0] - 0.5, centre[1] - 0.5};
}

}  // namespace robocop::vision
