// Synthetic frames for the perception tests: upright 0.25 × 0.10 m cylinders
// drawn where the camera model (camera_model.h) puts them, shaded across
// their width as the headlight at the camera lights them, optionally with a
// glossy highlight stripe, on a dark floor.
//
// A cylinder whose near surface is `near_m` ahead fills, on each row from its
// rim's row to its foot's, the columns between its two sides; the sides are
// a cylinder's width apart along the foot row and lean towards the verticals'
// vanishing point (as test_perception.cpp's draw_cylinder). Shading: the
// headlight sits at the camera, so the surface facing it is the brightest —
// the level falls with the cosine of the normal's angle to the view, from 1
// in the middle to `flank` at the sides. Its true distance to the axis is
// near_m + diameter / 2 (targets.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include <opencv2/core.hpp>

#include "common/rng.h"
#include "vision/camera_model.h"

namespace robocop::vision::drawn {

// A glossy highlight: a vertical stripe of colour `bgr`, `width_frac` of the
// cylinder's width (at least min_px) wide, centred at `centre_frac` of it
// (0 its left side, 1 its right), with one pixel on each side blended half
// and half with the shaded colour when `blend`.
struct Highlight {
  cv::Scalar bgr{255, 255, 255};
  double width_frac = 0.2;
  int min_px = 1;
  double centre_frac = 0.5;
  bool blend = true;
};

inline constexpr double kFlankLevel = 0.4;  // the shaded sides keep this of the middle's level

inline cv::Vec3b scaled(const cv::Scalar& c, double k) {
  return {static_cast<std::uint8_t>(std::clamp(std::lround(c[0] * k), 0L, 255L)),
          static_cast<std::uint8_t>(std::clamp(std::lround(c[1] * k), 0L, 255L)),
          static_cast<std::uint8_t>(std::clamp(std::lround(c[2] * k), 0L, 255L))};
}

inline cv::Vec3b half_and_half(const cv::Vec3b& a, const cv::Scalar& b) {
  return {static_cast<std::uint8_t>((a[0] + static_cast<int>(b[0])) / 2),
          static_cast<std::uint8_t>((a[1] + static_cast<int>(b[1])) / 2),
          static_cast<std::uint8_t>((a[2] + static_cast<int>(b[2])) / 2)};
}

// Draws the cylinder (shaded, with the highlight if given); returns its
// bounding box.
inline cv::Rect draw_shaded_cylinder(cv::Mat& img, const CameraModel& cam, double near_m, double centre_x,
                                     const cv::Scalar& bgr, const std::optional<Highlight>& highlight = std::nullopt,
                                     double flank = kFlankLevel) {
  const double top = *cam.row_of(near_m, cam.target_height_m), bottom = *cam.row_of(near_m, 0.0);
  const double w = cam.width_rows_at(near_m);
  const double left = std::round(centre_x - w / 2), right = left + std::round(w);
  const int y0 = static_cast<int>(std::lround(top)), y1 = static_cast<int>(std::lround(bottom));
  cv::Rect box;
  for (int y = std::max(0, y0); y < std::min(y1, img.rows); ++y) {
    const int a = static_cast<int>(std::lround(cam.column_on_row(left, y + 0.5, bottom)));
    const int e = static_cast<int>(std::lround(cam.column_on_row(right, y + 0.5, bottom)));
    if (e <= a) continue;
    int s0 = e, s1 = e;  // the stripe's columns on this row
    if (highlight) {
      const int sw = std::max(highlight->min_px, static_cast<int>(std::lround(highlight->width_frac * (e - a))));
      s0 = a + static_cast<int>(std::lround(highlight->centre_frac * (e - a) - sw / 2.0));
      s1 = s0 + sw;
    }
    auto* row = img.ptr<cv::Vec3b>(y);
    for (int x = std::max(a, 0); x < std::min(e, img.cols); ++x) {
      const double s = 2.0 * (x + 0.5 - a) / (e - a) - 1.0;  // −1 at the left side, +1 at the right
      const cv::Vec3b shaded = scaled(bgr, flank + (1.0 - flank) * std::sqrt(std::max(0.0, 1.0 - s * s)));
      if (x >= s0 && x < s1) row[x] = scaled(highlight->bgr, 1.0);
      else if (highlight && highlight->blend && (x == s0 - 1 || x == s1)) row[x] = half_and_half(shaded, highlight->bgr);
      else row[x] = shaded;
    }
    const cv::Rect r(a, y, e - a, 1);
    box = box.area() ? (box | r) : r;
  }
  return box;
}

inline void add_noise(cv::Mat& img, Rng& rng, double sigma) {
  for (int y = 0; y < img.rows; ++y) {
    auto* p = img.ptr<std::uint8_t>(y);
    for (int i = 0; i < 3 * img.cols; ++i)
      p[i] = static_cast<std::uint8_t>(std::clamp(p[i] + std::lround(rng.normal(0.0, sigma)), 0L, 255L));
  }
}

// The camera of the simulated robot at another frame size (the field of
// view kept): 640×480 for vision-eval, 320×240 for the mission.
inline CameraModel camera_of_size(int width_px, int height_px) {
  CameraModel cam;
  cam.width_px = width_px;
  cam.height_px = height_px;
  return cam;
}

}  // namespace robocop::vision::drawn
