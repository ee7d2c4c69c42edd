#include "vision/camera_model.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace robocop::vision {

namespace {
// [rad] how near ±90° off the axis (or 0° of depression) counts as reached;
// compared with the sine or cosine of the angle, which equal it to 1e-19 there.
constexpr double kEdge = 1e-6;
constexpr double kHeightNearestM = 0.05;   // [m] distance_from_height's bracket: a target nearer fills the frame…
constexpr double kHeightFarthestM = 100.0; // [m] …and one farther is a few pixels tall
constexpr int kBisectionSteps = 32;        // log-scale: ratio error 2000^(2^-32)
constexpr double kLevelTan = 1e-9;         // a tilt whose tangent is smaller is level: verticals stay upright
constexpr double kAtVanishingRows = 1e-6;  // [rows] a row this near the vanishing point has no lean scale
double rad(double deg) { return deg * std::numbers::pi / 180.0; }

// The angles below are sums of atan(a) and the tilt: with T = tan(tilt),
// tan(atan a ± tilt) = (a ± T) / (1 ∓ a·T), and the sum's sine and cosine are
// (a ± T) and (1 ∓ a·T) over √((1 + a²)(1 + T²)) — no trigonometric call
// per evaluation (they were 5 % of a frame's perception, most of it in the
// bisection of distance_from_height).
double norm(double a, double T) { return std::sqrt((1.0 + a * a) * (1.0 + T * T)); }

// Row below the principal point (in focal lengths) of a ray `a` = drop/run
// below the horizontal, for a camera pitched down by atan(T); nullopt where
// the ray is ±90° off the optical axis.
std::optional<double> ray_row(double a, double T) {
  if ((1.0 + a * T) / norm(a, T) <= kEdge) return std::nullopt;
  return (a - T) / (1.0 + a * T);
}

// The rows an upright target whose near surface is `near` ahead spans
// (bottom row − top row), with f and T = tan(tilt) worked out once.
struct HeightRows {
  double f, T, h, H;
  double operator()(double near) const {
    const auto bottom = ray_row(h / near, T), top = ray_row((h - H) / near, T);
    return bottom && top ? f * (*bottom - *top) : 0.0;
  }
};
}  // namespace

CameraModel camera_model_of(const robot::RobotDescription& robot) {
  CameraModel cam;
  cam.width_px = robot.camera.width_px;
  cam.height_px = robot.camera.height_px;
  cam.hfov_deg = robot.camera.hfov_deg;
  cam.height_m = robot.camera.height_m;
  cam.tilt_deg = robot.camera.tilt_deg;
  cam.target_height_m = robot.course.target_height_m;
  cam.target_diameter_m = robot.course.target_diameter_m;
  // Given intrinsics in the model's continuous coordinates; 0 stays derived.
  const robot::CameraParams& c = robot.camera;
  cam.fx_px = c.fx_px;
  cam.fy_px = c.fy_px;
  cam.cx_px = c.cx_px > 0.0 ? robot::from_opencv_cx(c.cx_px) : 0.0;
  cam.cy_px = c.cy_px > 0.0 ? robot::from_opencv_cx(c.cy_px) : 0.0;
  cam.distortion = {c.k1, c.k2, c.p1, c.p2, c.k3};
  cam.response = {c.srgb, c.gamma};
  return cam;
}

double CameraModel::focal_px() const {
  return fx_px > 0.0 ? fx_px : (width_px / 2.0) / std::tan(rad(hfov_deg) / 2.0);
}

robot::Lens CameraModel::lens() const {
  robot::Lens l;
  l.width_px = width_px;
  l.height_px = height_px;
  l.fx = focal_px();
  l.fy = focal_rows_px();
  l.cx = cx();
  l.cy = cy();
  l.k = distortion;
  return l;
}

std::optional<double> CameraModel::row_of(double dist_m, double z_m) const {
  if (!(dist_m > 0.0)) return std::nullopt;
  const auto r = ray_row((height_m - z_m) / dist_m, std::tan(rad(tilt_deg)));
  if (!r) return std::nullopt;
  return cy() + focal_rows_px() * *r;
}

std::optional<double> CameraModel::distance_from_floor(double y) const {
  // Depression below the horizontal: atan(v) + tilt, v = (y − cy)/f.
  const double v = (y - cy()) / focal_rows_px(), T = std::tan(rad(tilt_deg));
  if ((v + T) / norm(v, T) <= kEdge) return std::nullopt;
  return height_m * (1.0 - v * T) / (v + T);
}

std::optional<double> CameraModel::distance_from_top(double y) const {
  // row_of(near, H) = cy + f·tan(−atan((H − h_c)/near) − tilt)
  //   ⇒  near = (H − h_c) / tan(−tilt − atan((y − cy)/f))
  const double rise = target_height_m - height_m;
  const double v = (y - cy()) / focal_rows_px(), T = std::tan(rad(tilt_deg));
  // Elevation −tilt − atan(v): sine −(v + T)/norm, tangent −(v + T)/(1 − v·T).
  if (rise <= 0.0 || -(v + T) / norm(v, T) <= kEdge) return std::nullopt;
  return rise * (1.0 - v * T) / -(v + T);
}

double CameraModel::height_rows_at(double near_m) const {
  if (!(near_m > 0.0)) return 0.0;
  return HeightRows{focal_rows_px(), std::tan(rad(tilt_deg)), height_m, target_height_m}(near_m);
}

std::optional<double> CameraModel::distance_from_height(double height_rows) const {
  if (!(height_rows > 0.0)) return std::nullopt;
  const HeightRows rows{focal_rows_px(), std::tan(rad(tilt_deg)), height_m, target_height_m};
  // The height decreases with distance: bisect on a log scale.
  double lo = kHeightNearestM, hi = kHeightFarthestM;
  if (rows(hi) > height_rows) return std::nullopt;
  if (rows(lo) < height_rows) return lo;
  for (int i = 0; i < kBisectionSteps; ++i) {
    const double mid = std::sqrt(lo * hi);
    (rows(mid) > height_rows ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

double CameraModel::width_rows_at(double near_m) const {
  // Depth along the optical axis of the cylinder's axis at mid-height.
  const double axis = near_m + target_diameter_m / 2.0;
  const double t = rad(tilt_deg);
  const double depth = axis * std::cos(t) + (height_m - target_height_m / 2.0) * std::sin(t);
  return depth > 0.0 ? focal_px() * target_diameter_m / depth : 0.0;
}

double CameraModel::box_width_at(double near_m, double x, double height_rows) const {
  const double u = (x - cx()) / focal_px();
  const double level = u * std::cos(rad(tilt_deg));  // tan of the bearing
  // The lean is in rows over fy, shown in columns over fx.
  const double lean_rows = height_rows * (focal_px() / focal_rows_px());
  return width_rows_at(near_m) * std::sqrt(1.0 + level * level) + lean_rows * std::abs(u) * std::sin(rad(tilt_deg));
}

double CameraModel::bearing(double x) const { return std::atan((cx() - x) / focal_px()); }

double CameraModel::vanishing_row() const {
  const double t = std::tan(rad(tilt_deg));
  if (std::abs(t) < kLevelTan) return std::numeric_limits<double>::infinity();
  return cy() + focal_rows_px() / t;
}

double CameraModel::lean_scale_from(double vanishing, double y, double ref_row) {
  if (!std::isfinite(vanishing)) return 1.0;
  const double from = vanishing - y, to = vanishing - ref_row;
  if (std::abs(from) < kAtVanishingRows || to / from <= 0.0) return 1.0;  // the vanishing point lies in between
  return to / from;
}

double CameraModel::lean_scale(double y, double ref_row) const {
  return lean_scale_from(vanishing_row(), y, ref_row);
}

double CameraModel::upright_x(double x, double y, double ref_row) const {
  return cx() + (x - cx()) * lean_scale(y, ref_row);
}

double CameraModel::column_on_row(double upright, double y, double ref_row) const {
  return cx() + (upright - cx()) / lean_scale(y, ref_row);
}

}  // namespace robocop::vision
