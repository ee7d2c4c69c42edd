#include "vision/camera_model.h"

#include <cmath>
#include <limits>

namespace robocop::vision {

namespace {
constexpr double kPi = 3.14159265358979323846;
double rad(double deg) { return deg * kPi / 180.0; }
}  // namespace

double CameraModel::focal_px() const { return (width_px / 2.0) / std::tan(rad(hfov_deg) / 2.0); }

std::optional<double> CameraModel::row_of(double dist_m, double z_m) const {
  if (!(dist_m > 0.0)) return std::nullopt;
  const double below_axis = std::atan((height_m - z_m) / dist_m) - rad(tilt_deg);
  if (std::abs(below_axis) >= kPi / 2 - 1e-6) return std::nullopt;
  return cy() + focal_px() * std::tan(below_axis);
}

std::optional<double> CameraModel::distance_from_floor(double y) const {
  const double depression = std::atan((y - cy()) / focal_px()) + rad(tilt_deg);
  if (depression <= 1e-6) return std::nullopt;
  return height_m / std::tan(depression);
}

std::optional<double> CameraModel::distance_from_top(double y) const {
  // row_of(near, H) = cy + f·tan(−atan((H − h_c)/near) − tilt)
  //   ⇒  near = (H − h_c) / tan(−tilt − atan((y − cy)/f))
  const double rise = target_height_m - height_m;
  const double elevation = -rad(tilt_deg) - std::atan((y - cy()) / focal_px());
  if (rise <= 0.0 || elevation <= 1e-6) return std::nullopt;
  return rise / std::tan(elevation);
}

double CameraModel::height_rows_at(double near_m) const {
  const auto top = row_of(near_m, target_height_m);
  const auto bottom = row_of(near_m, 0.0);
  if (!top || !bottom) return 0.0;
  return *bottom - *top;
}

std::optional<double> CameraModel::distance_from_height(double height_rows) const {
  if (!(height_rows > 0.0)) return std::nullopt;
  // height_rows_at() decreases with distance: bisect on a log scale.
  double lo = 0.05, hi = 100.0;
  if (height_rows_at(hi) > height_rows) return std::nullopt;
  if (height_rows_at(lo) < height_rows) return lo;
  for (int i = 0; i < 32; ++i) {  // log-scale: ratio error 2000^(2^-32)
    const double mid = std::sqrt(lo * hi);
    (height_rows_at(mid) > height_rows ? lo : hi) = mid;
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
  return width_rows_at(near_m) * std::sqrt(1.0 + level * level) + height_rows * std::abs(u) * std::sin(rad(tilt_deg));
}

double CameraModel::bearing(double x) const { return std::atan((cx() - x) / focal_px()); }

double CameraModel::vanishing_row() const {
  const double t = std::tan(rad(tilt_deg));
  if (std::abs(t) < 1e-9) return std::numeric_limits<double>::infinity();
  return cy() + focal_px() / t;
}

double CameraModel::lean_scale_from(double vanishing, double y, double ref_row) {
  if (!std::isfinite(vanishing)) return 1.0;
  const double from = vanishing - y, to = vanishing - ref_row;
  if (std::abs(from) < 1e-6 || to / from <= 0.0) return 1.0;  // the vanishing point lies in between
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
