#include "stereo/rectified_rig.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace robocop::stereo {

namespace {

cv::Mat dist_of(const std::array<double, 5>& d) { return (cv::Mat_<double>(1, 5) << d[0], d[1], d[2], d[3], d[4]); }

constexpr double kIdentityTol = 1e-9;  // entries of R and K that equal the identity's to rounding

bool near(const cv::Matx33d& a, const cv::Matx33d& b) {
  for (int i = 0; i < 9; ++i)
    if (std::abs(a.val[i] - b.val[i]) > kIdentityTol * std::max(1.0, std::abs(b.val[i]))) return false;
  return true;
}

cv::Matx33d left_block(const cv::Matx34d& p) { return p.get_minor<3, 3>(0, 0); }

cv::Point2d undistort_one(cv::Point2d p, const cv::Matx33d& k, const cv::Mat& d, const cv::Matx33d& r,
                          const cv::Matx34d& proj) {
  std::vector<cv::Point2d> in{p}, out;
  cv::undistortPoints(in, out, k, d, r, proj);
  return out.front();
}

}  // namespace

RectifiedRig::RectifiedRig(const StereoCalibration& c) : calibration_(c) {
  const cv::Size size(c.width_px, c.height_px);
  cv::Mat r1, r2, p1, p2, q;
  // alpha 0: the rectified images show only pixels both cameras have, so a
  // patch never samples outside a frame.
  constexpr double kAlpha = 0.0;
  cv::stereoRectify(cv::Mat(c.k_left), dist_of(c.d_left), cv::Mat(c.k_right), dist_of(c.d_right), size, cv::Mat(c.r),
                    cv::Mat(c.t), r1, r2, p1, p2, q, cv::CALIB_ZERO_DISPARITY, kAlpha, size);
  r1_ = cv::Matx33d(r1);
  r2_ = cv::Matx33d(r2);
  p1_ = cv::Matx34d(p1);
  p2_ = cv::Matx34d(p2);
  focal_px_ = p1_(0, 0);
  cx_ = p1_(0, 2);
  cy_ = p1_(1, 2);
  baseline_m_ = -p2_(0, 3) / p2_(0, 0);
  identity_ = c.d_left == std::array<double, 5>{} && c.d_right == std::array<double, 5>{} &&
              near(r1_, cv::Matx33d::eye()) && near(r2_, cv::Matx33d::eye()) && near(left_block(p1_), c.k_left) &&
              near(left_block(p2_), c.k_right);
  cv::initUndistortRectifyMap(cv::Mat(c.k_left), dist_of(c.d_left), r1, p1, size, CV_16SC2, map_left_[0],
                              map_left_[1]);
  cv::initUndistortRectifyMap(cv::Mat(c.k_right), dist_of(c.d_right), r2, p2, size, CV_16SC2, map_right_[0],
                              map_right_[1]);
}

cv::Point2d RectifiedRig::rectify_raw(Side s, cv::Point2d raw) const {
  const bool left = s == Side::Left;
  return undistort_one(raw, left ? calibration_.k_left : calibration_.k_right,
                       dist_of(left ? calibration_.d_left : calibration_.d_right), left ? r1_ : r2_,
                       left ? p1_ : p2_);
}

cv::Point2d RectifiedRig::rectify_ideal(Side s, cv::Point2d ideal) const {
  const bool left = s == Side::Left;
  return undistort_one(ideal, left ? calibration_.k_left : calibration_.k_right, cv::Mat(), left ? r1_ : r2_,
                       left ? p1_ : p2_);
}

cv::Point2d RectifiedRig::raw_of_rectified(Side s, cv::Point2d rectified) const {
  const bool left = s == Side::Left;
  // The rectified ray, turned back into the camera's frame and through its lens.
  const cv::Vec3d ray((rectified.x - cx_) / focal_px_, (rectified.y - cy_) / focal_px_, 1.0);
  const cv::Vec3d cam = (left ? r1_ : r2_).t() * ray;
  std::vector<cv::Point3d> obj{cv::Point3d(cam[0], cam[1], cam[2])};
  std::vector<cv::Point2d> img;
  cv::projectPoints(obj, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(left ? calibration_.k_left : calibration_.k_right),
                    dist_of(left ? calibration_.d_left : calibration_.d_right), img);
  return img.front();
}

cv::Point3d RectifiedRig::to_left_camera(cv::Point3d p) const {
  const cv::Vec3d v = r1_.t() * cv::Vec3d(p.x, p.y, p.z);
  return {v[0], v[1], v[2]};
}

Range RectifiedRig::triangulate(cv::Point2d l, cv::Point2d r) const {
  Range out = triangulate_parallel({l.x - cx_, l.y - cy_}, r.x - cx_, baseline_m_, focal_px_);
  if (out.ranged) out.p = to_left_camera(out.p);
  return out;
}

Range RectifiedRig::triangulate_opencv(cv::Point2d l, cv::Point2d r) const {
  cv::Mat h;
  cv::triangulatePoints(cv::Mat(p1_), cv::Mat(p2_), std::vector<cv::Point2d>{l}, std::vector<cv::Point2d>{r}, h);
  h.convertTo(h, CV_64F);
  const double w = h.at<double>(3);
  const cv::Point3d p(h.at<double>(0) / w, h.at<double>(1) / w, h.at<double>(2) / w);
  if (!std::isfinite(p.z) || !(p.z > 0.0)) return Range{false, "behind the cameras or at infinity", {}};
  return Range{true, "", to_left_camera(p)};
}

cv::Rect RectifiedRig::rectified_patch(Side s, const cv::Mat& raw, cv::Rect box, cv::Mat& out) const {
  const cv::Rect clipped = box & cv::Rect(0, 0, calibration_.width_px, calibration_.height_px);
  if (clipped.empty()) {
    out.release();
    return clipped;
  }
  if (identity_) {
    out = raw(clipped);
    return clipped;
  }
  const cv::Mat* maps = s == Side::Left ? map_left_ : map_right_;
  cv::remap(raw, out, maps[0](clipped), maps[1](clipped), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return clipped;
}

void RectifiedRig::rectify_image(Side s, const cv::Mat& raw, cv::Mat& out) const {
  const cv::Mat* maps = s == Side::Left ? map_left_ : map_right_;
  cv::remap(raw, out, maps[0], maps[1], cv::INTER_LINEAR, cv::BORDER_CONSTANT);
}

}  // namespace robocop::stereo
