#include "robot/lens.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

namespace robocop::robot {

namespace {
constexpr int kMaxNewtonSteps = 50;        // Newton converges in 3–6 steps on a monotone lens; 50 is "does not"
constexpr double kNewtonTolerance = 1e-12; // [normalised] |residual| accepted: 1e-9 px at f = 1000 px
constexpr double kMinJacobian = 1e-12;     // a smaller determinant: the lens folds there
constexpr int kFoldSamples = 1000;         // radii sampled from the centre to the farthest corner
}  // namespace

std::array<double, 2> Lens::distort(double x, double y) const {
  const auto [k1, k2, p1, p2, k3] = k;
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  return {x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
          y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y};
}

std::optional<std::array<double, 2>> Lens::undistort(double xd, double yd) const {
  const auto [k1, k2, p1, p2, k3] = k;
  double x = xd, y = yd;
  for (int step = 0; step < kMaxNewtonSteps; ++step) {
    const auto d = distort(x, y);
    const double ex = d[0] - xd, ey = d[1] - yd;
    if (!(std::abs(ex) + std::abs(ey) >= kNewtonTolerance)) {
      if (std::isfinite(x) && std::isfinite(y)) return std::array<double, 2>{x, y};
      return std::nullopt;
    }
    // The Jacobian of distort() at (x, y).
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double dr = 2.0 * k1 + r2 * (4.0 * k2 + 6.0 * k3 * r2);  // d radial / d(x or y) over x or y
    const double xx = radial + dr * x * x + 2.0 * p1 * y + 6.0 * p2 * x;
    const double xy = dr * x * y + 2.0 * p1 * x + 2.0 * p2 * y;
    const double yy = radial + dr * y * y + 6.0 * p1 * y + 2.0 * p2 * x;
    const double det = xx * yy - xy * xy;
    if (!(std::abs(det) > kMinJacobian)) return std::nullopt;
    x -= (yy * ex - xy * ey) / det;
    y -= (xx * ey - xy * ex) / det;
  }
  return std::nullopt;
}

std::optional<std::array<double, 2>> Lens::ray_of_pixel(double u, double v) const {
  return undistort((u - cx) / fx, (v - cy) / fy);
}

std::array<double, 2> Lens::pixel_of_ray(double x, double y) const {
  const auto d = distort(x, y);
  return {cx + fx * d[0], cy + fy * d[1]};
}

double focal_from_hfov(int width_px, double hfov_deg) {
  constexpr double kDegToRad = std::numbers::pi / 180.0;  // the renderer's expression, for the same double
  return (width_px / 2.0) / std::tan(hfov_deg * kDegToRad / 2.0);
}

Lens lens_of(const CameraParams& c) {
  Lens lens;
  lens.width_px = c.width_px;
  lens.height_px = c.height_px;
  lens.fx = c.fx_px > 0.0 ? c.fx_px : focal_from_hfov(c.width_px, c.hfov_deg);
  lens.fy = c.fy_px > 0.0 ? c.fy_px : lens.fx;
  lens.cx = c.cx_px > 0.0 ? from_opencv_cx(c.cx_px) : c.width_px / 2.0;
  lens.cy = c.cy_px > 0.0 ? from_opencv_cx(c.cy_px) : c.height_px / 2.0;
  lens.k = {c.k1, c.k2, c.p1, c.p2, c.k3};
  return lens;
}

CameraParams with_intrinsics(CameraParams camera, const std::array<double, 4>& f, const std::array<double, 5>& k) {
  std::tie(camera.fx_px, camera.fy_px, camera.cx_px, camera.cy_px) = std::tuple(f[0], f[1], f[2], f[3]);
  std::tie(camera.k1, camera.k2, camera.p1, camera.p2, camera.k3) = std::tuple(k[0], k[1], k[2], k[3], k[4]);
  return camera;
}

CameraParams with_lens_of(CameraParams camera, const CameraParams& lens) {
  return with_intrinsics(camera, {lens.fx_px, lens.fy_px, lens.cx_px, lens.cy_px},
                         {lens.k1, lens.k2, lens.p1, lens.p2, lens.k3});
}

std::optional<std::string> lens_issue(const Lens& lens) {
  if (!lens.distorted()) return std::nullopt;
  // The ideal radius of the farthest image corner.
  double r_max = 0.0;
  for (const double u : {0.0, static_cast<double>(lens.width_px)})
    for (const double v : {0.0, static_cast<double>(lens.height_px)}) {
      const auto ray = lens.ray_of_pixel(u, v);
      if (!ray) return "the image corner (" + std::to_string(static_cast<int>(u)) + ", " +
                       std::to_string(static_cast<int>(v)) + ") does not undistort: the lens folds back inside the image";
      r_max = std::max(r_max, std::hypot((*ray)[0], (*ray)[1]));
    }
  // The radial map r -> r · radial(r) must rise all the way out to it.
  const double k1 = lens.k[0], k2 = lens.k[1], k3 = lens.k[4];
  for (int i = 1; i <= kFoldSamples; ++i) {
    const double r2 = std::pow(r_max * i / kFoldSamples, 2);
    if (1.0 + r2 * (3.0 * k1 + r2 * (5.0 * k2 + r2 * 7.0 * k3)) <= 0.0)
      return "the radial distortion (k1, k2, k3) turns back at " + std::to_string(100 * i / kFoldSamples) +
             " % of the way to the image's corners";
  }
  return std::nullopt;
}

}  // namespace robocop::robot
