// stereo::StereoRanger — where each target stands, in metres, from a left and
// right frame of a calibrated rig: both frames perceived (vision::Perception,
// one per camera with that camera's intrinsics and lens), the targets'
// boxes rectified (rectified_rig.h), matched one-to-one (matching.h), each
// match's disparity refined to a fraction of a pixel by block matching within
// its box (disparity.h), and triangulated by the tutorial's parallel form in
// the rectified frame.
//
//   stereo::StereoRanger ranger(calibration, robot, vision::default_colours());
//   for (const stereo::RangedTarget& t : ranger.process(left, right))
//     if (t.ranged) aim(t.target.bearing_rad, t.forward_m, t.sigma_forward_m);
//
// The left camera is the reference: every target the left frame shows comes
// back (in the left perception's order), ranged or with the reason it is not
// (seen by the left camera only, no disparity minimum, degenerate geometry).
// Targets seen by the right camera only are in right_targets(), unranged.
// Each ranged target has its point in the left camera's frame (x right,
// y down, z along the axis; the point triangulated is its silhouette's
// centroid, which for an upright cylinder lies on the ray to its axis in both
// views, so the point is on the axis), its depth's standard deviation from the
// disparity's (StereoOptions::disparity_sigma(), measured), and the same
// point as the robot plans with it: horizontal distance forward to the axis
// along the heading and to the left of the rig's centre (the midpoint between
// the eyes), the cameras pitched down by the robot's camera.tilt_deg.
// range() does the same for targets the caller perceived itself (the mission
// perceives the left frame anyway). Frames must be CV_8UC3 of the
// calibration's size: anything else throws std::invalid_argument (check at
// the edge). The spans stay valid until the next call.
#pragma once

#include <algorithm>
#include <span>
#include <vector>

#include <opencv2/core.hpp>

#include "robot/description.h"
#include "stereo/disparity.h"
#include "stereo/matching.h"
#include "stereo/rectified_rig.h"
#include "vision/perception.h"

namespace robocop::stereo {

struct StereoOptions {
  MatchOptions match;
  DisparityOptions disparity;
  // σ of a refined disparity d: max(disparity_sigma_px, disparity_sigma_frac · d). Measured by
  // `robocop stereo-eval --seed 1` (the tuning seed; docs/stereo.md reports on --seed 2) as 1.4826 ×
  // the MAD of the error per 0.5 m bin over 600 targets: 0.09–0.12 px beyond 1 m, 0.18 px at
  // 0.5–1 m (d ≈ 45 px: bigger boxes differ more between the eyes in shading and cut rows).
  double disparity_sigma_px = 0.11;    // [px]
  double disparity_sigma_frac = 0.004; // of the disparity
  double disparity_sigma(double d_px) const { return std::max(disparity_sigma_px, disparity_sigma_frac * d_px); }
};

struct RangedTarget {
  vision::Target target;       // as the left frame's perception found it
  int right = -1;              // index into right_targets(); -1: not matched
  bool ranged = false;
  const char* why = "";        // when not ranged (static string)
  double disparity_px = 0.0;   // rectified, refined
  cv::Point3d p_m;             // [m] left camera's frame
  double sigma_z_m = 0.0;      // [m] of p_m.z
  double forward_m = 0.0;      // [m] horizontal, along the heading, from the eyes to the cylinder's axis
  double left_m = 0.0;         // [m] horizontal, to the left of the rig's centre
  double sigma_forward_m = 0.0;
};

class StereoRanger {
public:
  StereoRanger(const StereoCalibration& calibration, const robot::RobotDescription& robot,
               const vision::ColourSet& colours, const vision::PerceptionOptions& perception = {},
               const StereoOptions& options = {});

  // Perceives both frames, then range().
  std::span<const RangedTarget> process(const cv::Mat& left_bgr, const cv::Mat& right_bgr);
  // Ranges targets perceived by the caller (boxes in each camera's
  // undistorted image: LensCorrection::Image, or no lens distortion).
  std::span<const RangedTarget> range(const cv::Mat& left_bgr, const cv::Mat& right_bgr,
                                      std::span<const vision::Target> left, std::span<const vision::Target> right);

  std::span<const vision::Target> right_targets() const { return {right_targets_.data(), right_targets_.size()}; }
  const RectifiedRig& rig() const { return rig_; }
  const vision::Perception& perception(Side s) const { return s == Side::Left ? left_ : right_; }
  const StereoOptions& options() const { return options_; }

private:
  // The targets' boxes and centroids rectified, into left_rect_ / right_rect_.
  void rectify(Side s, std::span<const vision::Target> targets, std::vector<RectifiedTarget>& out);
  // The refined disparity of one match, or the reason there is none.
  void refine(const cv::Mat& left_bgr, const cv::Mat& right_bgr, const Match& m, RangedTarget& out);
  void place(RangedTarget& out) const;

  RectifiedRig rig_;
  StereoOptions options_;
  double tilt_rad_;
  vision::Perception left_, right_;
  DisparityRefiner refiner_;
  std::vector<vision::Target> right_targets_;
  std::vector<RectifiedTarget> left_rect_, right_rect_;
  std::vector<cv::Point2d> points_, rectified_points_;
  std::vector<RangedTarget> out_;
  cv::Mat left_patch_, right_patch_;  // rectified BGR patches (views of the frames with an identity rig)
};

}  // namespace robocop::stereo
