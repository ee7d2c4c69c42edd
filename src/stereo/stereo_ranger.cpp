#include "stereo/stereo_ranger.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "vision/camera_model.h"

namespace robocop::stereo {

namespace {

vision::CameraModel model_of_side(const StereoCalibration& c, Side s, robot::RobotDescription robot) {
  robot.camera = camera_of_side(c, s == Side::Right, robot.camera);
  return vision::camera_model_of(robot);
}

void check_frame(const cv::Mat& bgr, const StereoCalibration& c, const char* which) {
  if (bgr.type() != CV_8UC3 || bgr.cols != c.width_px || bgr.rows != c.height_px)
    throw std::invalid_argument(std::string("StereoRanger: the ") + which +
                                " frame must be CV_8UC3 of the calibration's size");
}

}  // namespace

StereoRanger::StereoRanger(const StereoCalibration& calibration, const robot::RobotDescription& robot,
                           const vision::ColourSet& colours, const vision::PerceptionOptions& perception,
                           const StereoOptions& options)
    : rig_(calibration), options_(options), tilt_rad_(robot.camera.tilt_deg * std::numbers::pi / 180.0),
      left_(colours, model_of_side(calibration, Side::Left, robot), perception),
      right_(colours, model_of_side(calibration, Side::Right, robot), perception), refiner_(options.disparity) {}

std::span<const RangedTarget> StereoRanger::process(const cv::Mat& left_bgr, const cv::Mat& right_bgr) {
  check_frame(left_bgr, rig_.calibration(), "left");
  check_frame(right_bgr, rig_.calibration(), "right");
  const std::span<const vision::Target> l = left_.process(left_bgr);
  const std::span<const vision::Target> r = right_.process(right_bgr);
  return range(left_bgr, right_bgr, l, r);
}

void StereoRanger::rectify(Side s, std::span<const vision::Target> targets, std::vector<RectifiedTarget>& out) {
  // Blob boxes and centroids are continuous (pixel x spans [x, x + 1)); OpenCV's pixel centres are whole.
  points_.clear();
  for (const vision::Target& t : targets) {
    const double x0 = t.x - 0.5, y0 = t.y - 0.5, x1 = t.x + t.w - 0.5, y1 = t.y + t.h - 0.5;
    points_.insert(points_.end(), {{x0, y0}, {x1, y0}, {x0, y1}, {x1, y1}, {t.cx - 0.5, t.cy - 0.5}});
  }
  if (!points_.empty() && !rig_.identity()) {
    const StereoCalibration& c = rig_.calibration();
    cv::undistortPoints(points_, rectified_points_, s == Side::Left ? c.k_left : c.k_right, cv::noArray(),
                        rig_.rectification(s), rig_.projection(s));
    points_.swap(rectified_points_);  // not in place: OpenCV's input and output kept apart
  }
  out.clear();
  const int height = rig_.calibration().height_px;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const cv::Point2d* p = &points_[5 * i];
    RectifiedTarget r;
    r.kind = targets[i].kind;
    r.x0 = std::min(p[0].x, p[2].x) + 0.5;
    r.x1 = std::max(p[1].x, p[3].x) + 0.5;
    r.y0 = std::min(p[0].y, p[1].y) + 0.5;
    r.y1 = std::max(p[2].y, p[3].y) + 0.5;
    r.cx = p[4].x + 0.5;
    r.cy = p[4].y + 0.5;
    r.cut_top = targets[i].y <= 0;
    r.cut_bottom = targets[i].y + targets[i].h >= height;
    r.cut_left = targets[i].x <= 0;
    r.cut_right = targets[i].x + targets[i].w >= rig_.calibration().width_px;
    r.mono_distance_m = targets[i].distance_m;
    out.push_back(r);
  }
}

std::span<const RangedTarget> StereoRanger::range(const cv::Mat& left_bgr, const cv::Mat& right_bgr,
                                                  std::span<const vision::Target> left,
                                                  std::span<const vision::Target> right) {
  check_frame(left_bgr, rig_.calibration(), "left");
  check_frame(right_bgr, rig_.calibration(), "right");
  right_targets_.assign(right.begin(), right.end());
  rectify(Side::Left, left, left_rect_);
  rectify(Side::Right, right, right_rect_);
  out_.assign(left.size(), RangedTarget{});
  for (std::size_t i = 0; i < left.size(); ++i) {
    out_[i].target = left[i];
    out_[i].why = "seen by the left camera only (no right target of its class, rows, size and range)";
  }
  const double bf = rig_.baseline_m() * rig_.focal_px();
  for (const Match& m : match_targets(left_rect_, right_rect_, bf, options_.match)) {
    RangedTarget& t = out_[static_cast<std::size_t>(m.left)];
    t.right = m.right;
    refine(left_bgr, right_bgr, m, t);
    if (t.ranged) place(t);
  }
  return {out_.data(), out_.size()};
}

void StereoRanger::refine(const cv::Mat& left_bgr, const cv::Mat& right_bgr, const Match& m, RangedTarget& out) {
  const RectifiedTarget& l = left_rect_[static_cast<std::size_t>(m.left)];
  const RectifiedTarget& r = right_rect_[static_cast<std::size_t>(m.right)];
  const DisparityOptions& o = options_.disparity;
  const int margin = o.edge_margin_px;
  // Rows both boxes show; columns of the left box and its margins.
  // Rows both boxes show, at most max_rows of them centred on the left
  // centroid's row: with the cameras pitched down, a cylinder's disparity
  // grows up its height (its top is nearer along the axis), so the rows
  // compared must be the rows of the point triangulated.
  int y0 = static_cast<int>(std::ceil(std::max(l.y0, r.y0))), y1 = static_cast<int>(std::floor(std::min(l.y1, r.y1)));
  const int centre = static_cast<int>(std::lround(l.cy));
  y0 = std::max(y0, centre - o.max_rows / 2);
  y1 = std::min(y1, centre + o.max_rows / 2);
  const int x0 = static_cast<int>(std::floor(l.x0)) - margin, x1 = static_cast<int>(std::ceil(l.x1)) + margin;
  const double search = std::max(static_cast<double>(o.search_min_px), o.search_frac * m.disparity_px);
  const int s_lo = std::max(0, static_cast<int>(std::floor(m.disparity_px - search)));
  const int s_hi = static_cast<int>(std::ceil(m.disparity_px + search));
  if (y1 - y0 < 2) {
    out.why = "the boxes share too few rows to compare";
    return;
  }
  const cv::Rect lbox = rig_.rectified_patch(Side::Left, left_bgr, {x0, y0, x1 - x0, y1 - y0}, left_patch_);
  if (lbox.empty()) {
    out.why = "outside the rectified image";
    return;
  }
  const cv::Rect rbox = rig_.rectified_patch(Side::Right, right_bgr, {lbox.x - s_hi, lbox.y, lbox.width + s_hi - s_lo,
                                                                       lbox.height}, right_patch_);
  if (rbox.empty() || rbox.height != lbox.height) {
    out.why = "outside the rectified image";
    return;
  }
  const auto d = refiner_.refine(left_patch_, lbox.x, right_patch_, rbox.x, s_lo, s_hi);
  if (!d.found) {
    out.why = d.why;
    return;
  }
  out.disparity_px = d.disparity_px;
  const cv::Point2d lp(l.cx - 0.5, l.cy - 0.5);  // OpenCV's pixel centres
  const Range range = rig_.triangulate(lp, {lp.x - d.disparity_px, lp.y});
  out.ranged = range.ranged;
  out.why = range.ranged ? "" : range.why;
  out.p_m = range.p;
}

void StereoRanger::place(RangedTarget& t) const {
  const double z = t.p_m.z;
  t.sigma_z_m = depth_sigma_m(z, options_.disparity_sigma(t.disparity_px), rig_.baseline_m(), rig_.focal_px());
  const double ct = std::cos(tilt_rad_), st = std::sin(tilt_rad_);
  // The camera is pitched down by the tilt: forward = z·cos t − y·sin t (y down).
  t.forward_m = ct * z - st * t.p_m.y;
  t.left_m = -t.p_m.x + rig_.baseline_m() / 2.0;  // the left eye sits b/2 left of the rig's centre
  t.sigma_forward_m = t.sigma_z_m * std::abs(ct - st * t.p_m.y / z);  // y grows with z along the ray
}

}  // namespace robocop::stereo
