#include "sim/chessboard.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "common/rng.h"
#include "robot/lens.h"

namespace robocop::sim {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// calibration_views(): the board's image is this part of the image's width…
constexpr double kMinWidthFrac = 0.35, kMaxWidthFrac = 0.7;
// …turned by up to these [deg] (a calibration needs the board at angles)…
constexpr double kMaxYawDeg = 35.0, kMaxPitchDeg = 35.0, kMaxRollDeg = 20.0;
constexpr int kTriesPerView = 2000;  // …and drawn again until it fits; a camera it never fits is an error

struct Vec3 {
  double x, y, z;
};
Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// The board in the camera's frame (x right, y down, z ahead): its centre, its
// axes along the corners' columns and rows, and its normal.
struct Board {
  Vec3 centre, ex, ey, normal;
};

// R = Ry(yaw) · Rx(pitch) · Rz(roll) applied to v.
Vec3 turn(Vec3 v, const ChessboardView& view) {
  const double r = view.roll_deg * kDegToRad, p = view.pitch_deg * kDegToRad, y = view.yaw_deg * kDegToRad;
  v = {v.x * std::cos(r) - v.y * std::sin(r), v.x * std::sin(r) + v.y * std::cos(r), v.z};
  v = {v.x, v.y * std::cos(p) - v.z * std::sin(p), v.y * std::sin(p) + v.z * std::cos(p)};
  return {v.x * std::cos(y) + v.z * std::sin(y), v.y, -v.x * std::sin(y) + v.z * std::cos(y)};
}

Board place(const ChessboardView& view) {
  return {{view.offset_x_m, view.offset_y_m, view.distance_m}, turn({1, 0, 0}, view), turn({0, 1, 0}, view),
          turn({0, 0, 1}, view)};
}

// The level the ray (x, y, 1) sees.
double level(const Board& b, const ChessboardScene& s, double x, double y) {
  const Vec3 d{x, y, 1.0};
  const double den = dot(d, b.normal);
  if (den <= 0.0) return s.background;  // edge-on or from behind
  const double t = dot(b.centre, b.normal) / den;
  if (t <= 0.0) return s.background;
  const Vec3 p = d * t - b.centre;
  // In squares from the board's top-left square's corner.
  const double bx = dot(p, b.ex) / s.square_m + (s.cols + 1) / 2.0;
  const double by = dot(p, b.ey) / s.square_m + (s.rows + 1) / 2.0;
  const double m = s.margin_squares;
  if (bx < -m || by < -m || bx > s.cols + 1 + m || by > s.rows + 1 + m) return s.background;
  if (bx < 0.0 || by < 0.0 || bx >= s.cols + 1 || by >= s.rows + 1) return s.white;
  return (static_cast<int>(std::floor(bx)) + static_cast<int>(std::floor(by))) % 2 == 0 ? s.black : s.white;
}

// A point of the board given in squares from its centre, in the camera's frame.
Vec3 board_point(const Board& b, const ChessboardScene& s, double sx, double sy) {
  return b.centre + b.ex * (sx * s.square_m) + b.ey * (sy * s.square_m);
}

std::optional<cv::Point2d> pixel_of(const robot::Lens& lens, Vec3 p) {
  if (p.z <= 0.0) return std::nullopt;
  const auto px = lens.pixel_of_ray(p.x / p.z, p.y / p.z);
  return cv::Point2d(px[0], px[1]);
}

robot::Lens checked_lens(const robot::CameraParams& camera) {
  const robot::Lens lens = robot::lens_of(camera);
  if (const auto why = robot::lens_issue(lens)) throw std::invalid_argument("render_chessboard: " + *why);
  return lens;
}

// The whole board with its margin lies `border_px` inside the image.
bool fits(const robot::Lens& lens, const ChessboardScene& s, const ChessboardView& view, double border_px) {
  const Board b = place(view);
  if (dot(b.centre, b.normal) <= 0.0) return false;  // seen from behind
  const double hx = (s.cols + 1) / 2.0 + s.margin_squares, hy = (s.rows + 1) / 2.0 + s.margin_squares;
  constexpr int kEdgeSteps = 16;  // along each side: a distorting lens bends the sides
  for (int i = 0; i <= kEdgeSteps; ++i) {
    const double f = -1.0 + 2.0 * i / kEdgeSteps;
    for (const Vec3 p : {board_point(b, s, f * hx, -hy), board_point(b, s, f * hx, hy), board_point(b, s, -hx, f * hy),
                         board_point(b, s, hx, f * hy)}) {
      const auto px = pixel_of(lens, p);
      if (!px || px->x < border_px || px->y < border_px || px->x > lens.width_px - border_px ||
          px->y > lens.height_px - border_px)
        return false;
    }
  }
  return true;
}

}  // namespace

void render_chessboard(const robot::CameraParams& camera, const ChessboardScene& scene, const ChessboardView& view,
                       cv::Mat& bgr) {
  const robot::Lens lens = checked_lens(camera);
  const int w = lens.width_px, h = lens.height_px;
  std::vector<std::array<double, 2>> grid(static_cast<std::size_t>((w + 1) * (h + 1)));
  for (int v = 0; v <= h; ++v)
    for (int u = 0; u <= w; ++u) {
      const auto ray = lens.ray_of_pixel(u, v);
      if (!ray) throw std::invalid_argument("render_chessboard: a pixel corner's ray does not undistort");
      grid[static_cast<std::size_t>(v * (w + 1) + u)] = *ray;
    }
  bgr.create(h, w, CV_8UC3);
  const Board b = place(view);
  constexpr int n = kChessboardSubsamples;
  for (int v = 0; v < h; ++v) {
    std::uint8_t* row = bgr.ptr<std::uint8_t>(v);
    for (int u = 0; u < w; ++u) {
      const auto& r00 = grid[static_cast<std::size_t>(v * (w + 1) + u)];
      const auto& r10 = grid[static_cast<std::size_t>(v * (w + 1) + u + 1)];
      const auto& r01 = grid[static_cast<std::size_t>((v + 1) * (w + 1) + u)];
      const auto& r11 = grid[static_cast<std::size_t>((v + 1) * (w + 1) + u + 1)];
      double sum = 0.0;
      for (int sy = 0; sy < n; ++sy)
        for (int sx = 0; sx < n; ++sx) {
          const double fx = (sx + 0.5) / n, fy = (sy + 0.5) / n;
          const double x = (1 - fy) * ((1 - fx) * r00[0] + fx * r10[0]) + fy * ((1 - fx) * r01[0] + fx * r11[0]);
          const double y = (1 - fy) * ((1 - fx) * r00[1] + fx * r10[1]) + fy * ((1 - fx) * r01[1] + fx * r11[1]);
          sum += level(b, scene, x, y);
        }
      const auto g = static_cast<std::uint8_t>(std::clamp(std::lround(sum / (n * n)), 0L, 255L));
      row[3 * u] = row[3 * u + 1] = row[3 * u + 2] = g;
    }
  }
}

std::optional<cv::Point2d> chessboard_corner_px(const robot::CameraParams& camera, const ChessboardScene& scene,
                                                const ChessboardView& view, int c, int r) {
  const Board b = place(view);
  return pixel_of(robot::lens_of(camera),
                  board_point(b, scene, c + 1 - (scene.cols + 1) / 2.0, r + 1 - (scene.rows + 1) / 2.0));
}

std::vector<ChessboardView> calibration_views(const robot::CameraParams& camera, const ChessboardScene& scene,
                                              int count, std::uint64_t seed, double border_px) {
  const robot::Lens lens = checked_lens(camera);
  const double board_w = (scene.cols + 1 + 2 * scene.margin_squares) * scene.square_m;
  Rng rng(seed);
  std::vector<ChessboardView> views;
  while (static_cast<int>(views.size()) < count) {
    bool placed = false;
    for (int tries = 0; tries < kTriesPerView && !placed; ++tries) {
      ChessboardView v;
      const double frac = rng.uniform(kMinWidthFrac, kMaxWidthFrac);
      v.distance_m = lens.fx * board_w / (frac * lens.width_px);
      // The centre anywhere the board may still fit: up to the rest of the image's width.
      v.offset_x_m = rng.uniform(-0.5, 0.5) * (1.0 - frac) * lens.width_px / lens.fx * v.distance_m;
      v.offset_y_m = rng.uniform(-0.5, 0.5) * lens.height_px / lens.fy * v.distance_m * (1.0 - frac);
      v.yaw_deg = rng.uniform(-kMaxYawDeg, kMaxYawDeg);
      v.pitch_deg = rng.uniform(-kMaxPitchDeg, kMaxPitchDeg);
      v.roll_deg = rng.uniform(-kMaxRollDeg, kMaxRollDeg);
      if (fits(lens, scene, v, border_px)) {
        views.push_back(v);
        placed = true;
      }
    }
    if (!placed) throw std::invalid_argument("calibration_views: the board fits this camera's image in no view tried");
  }
  return views;
}

ChessboardView right_eye_view(const ChessboardView& left_view, double baseline_m) {
  ChessboardView v = left_view;
  v.offset_x_m -= baseline_m;  // the right eye sits baseline_m to the right, turned as the left one
  return v;
}

std::vector<ChessboardView> stereo_calibration_views(const robot::CameraParams& camera, const ChessboardScene& scene,
                                                     int count, std::uint64_t seed, double baseline_m,
                                                     double border_px) {
  const robot::Lens lens = checked_lens(camera);
  std::vector<ChessboardView> views;
  constexpr std::uint64_t kSeedStride = 1000003;  // a prime: one stream of seeds per call's seed
  for (std::uint64_t k = 0; static_cast<int>(views.size()) < count; ++k) {
    if (k > static_cast<std::uint64_t>(count) * kTriesPerView)
      throw std::invalid_argument("stereo_calibration_views: the board fits both eyes in no view tried");
    const ChessboardView v = calibration_views(camera, scene, 1, seed * kSeedStride + k, border_px).front();
    if (fits(lens, scene, right_eye_view(v, baseline_m), border_px)) views.push_back(v);
  }
  return views;
}

}  // namespace robocop::sim
