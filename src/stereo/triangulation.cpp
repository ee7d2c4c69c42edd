#include "stereo/triangulation.h"

#include <cmath>

namespace robocop::stereo {

namespace {

Range unranged(const char* why) { return Range{false, why, {}}; }

bool finite(ImagePoint p) { return std::isfinite(p.x) && std::isfinite(p.y); }

bool valid_rig(double baseline_m, double focal_px) {
  return std::isfinite(baseline_m) && std::isfinite(focal_px) && baseline_m > 0.0 && focal_px > 0.0;
}

// Z from a disparity-like denominator b·f / denominator, and X, Y from the left point.
Range from_denominator(ImagePoint left, double denominator_px, double baseline_m, double focal_px) {
  if (!std::isfinite(denominator_px)) return unranged("not a finite disparity");
  if (!(denominator_px > 0.0)) return unranged("zero or negative disparity (at infinity or behind the cameras)");
  const double z = baseline_m * focal_px / denominator_px;
  if (!std::isfinite(z)) return unranged("disparity too small to range");
  return Range{true, "", {left.x * z / focal_px, left.y * z / focal_px, z}};
}

}  // namespace

Range triangulate_parallel(ImagePoint left, double x_right_px, double baseline_m, double focal_px) {
  if (!finite(left) || !std::isfinite(x_right_px) || !valid_rig(baseline_m, focal_px))
    return unranged("not a finite point or rig");
  return from_denominator(left, left.x - x_right_px, baseline_m, focal_px);
}

Range triangulate_verged(ImagePoint left, double x_right_px, double baseline_m, double focal_px, double phi_rad) {
  if (!finite(left) || !std::isfinite(x_right_px) || !valid_rig(baseline_m, focal_px) || !std::isfinite(phi_rad))
    return unranged("not a finite point or rig");
  // f·b / Zo with Zo = b / tan φ; φ = 0 is the parallel rig (Zo at infinity).
  const double fixation_term_px = focal_px * std::tan(phi_rad);
  Range r = from_denominator(left, left.x - x_right_px + fixation_term_px, baseline_m, focal_px);
  // In front of the right camera too: its axis is (−sin φ, 0, cos φ) from (b, 0, 0).
  if (r.ranged && -(r.p.x - baseline_m) * std::sin(phi_rad) + r.p.z * std::cos(phi_rad) <= 0.0)
    return unranged("behind the right camera");
  return r;
}

double verged_error_bound_px(double focal_px, double phi_rad, double off_axis_rad) {
  // Exactly, in the horizontal plane (y does not enter xR): xR = f·tan(α + φ),
  // the paraxial form takes f·(tan α + tan φ).
  return std::abs(focal_px * (std::tan(off_axis_rad + phi_rad) - std::tan(off_axis_rad) - std::tan(phi_rad)));
}

Derotated derotate_right(ImagePoint right, const cv::Matx33d& r, double focal_px) {
  const cv::Vec3d v = r.t() * cv::Vec3d(right.x, right.y, focal_px);
  if (!(v[2] > 0.0)) return Derotated{{}, true};
  return Derotated{{focal_px * v[0] / v[2], focal_px * v[1] / v[2]}, false};
}

Range triangulate_rotated(ImagePoint left, ImagePoint right, const cv::Matx33d& r, double baseline_m,
                          double focal_px) {
  if (!finite(left) || !finite(right) || !valid_rig(baseline_m, focal_px)) return unranged("not a finite point or rig");
  const Derotated d = derotate_right(right, r, focal_px);
  if (d.behind) return unranged("the right camera's ray points away from the left camera's view");
  Range out = triangulate_parallel(left, d.p.x, baseline_m, focal_px);
  if (out.ranged && (r * (cv::Vec3d(out.p.x, out.p.y, out.p.z) - cv::Vec3d(baseline_m, 0.0, 0.0)))[2] <= 0.0)
    return unranged("behind the right camera");
  return out;
}

cv::Matx33d rig_rotation(double verge_rad, double pitch_rad, double roll_rad) {
  const double cv_ = std::cos(verge_rad), sv = std::sin(verge_rad);
  const double cp = std::cos(pitch_rad), sp = std::sin(pitch_rad);
  const double cr = std::cos(roll_rad), sr = std::sin(roll_rad);
  const cv::Matx33d about_y(cv_, 0, sv, 0, 1, 0, -sv, 0, cv_);  // the verge: axis (−sin φ, 0, cos φ) → (0, 0, 1)
  const cv::Matx33d about_x(1, 0, 0, 0, cp, -sp, 0, sp, cp);
  const cv::Matx33d about_z(cr, -sr, 0, sr, cr, 0, 0, 0, 1);
  return about_z * about_x * about_y;
}

double depth_sigma_m(double z_m, double disparity_sigma_px, double baseline_m, double focal_px) {
  return z_m * z_m * disparity_sigma_px / (baseline_m * focal_px);
}

}  // namespace robocop::stereo
