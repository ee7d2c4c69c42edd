// A calibrated rig made parallel: OpenCV's stereoRectify turns both cameras
// (R1, R2) so that their image rows are epipolar lines and gives them one
// focal length and principal point (P1, P2, CALIB_ZERO_DISPARITY: a point at
// infinity has disparity 0). In that rectified frame the tutorial's parallel
// form holds exactly: Z = b·f / (xL − xR).
//
// Points come in three kinds: raw (the camera's own pixels, through its lens),
// ideal (undistorted, the camera's own K: what vision::Perception's targets
// are measured in with LensCorrection::Image, perception.h) and rectified.
// All are OpenCV's convention (pixel centres at whole numbers).
// triangulate() ranges a rectified pair with the parallel closed form and
// returns the point in the left camera's own (unrectified) frame;
// triangulate_opencv() is the general path (triangulatePoints on P1, P2), kept
// to check the closed form against. rectified_patch() remaps only a box of
// the rectified image (maps built once here), so that matching pays for the
// pixels it compares, not for whole frames. Construction allocates the maps;
// nothing after it does except the patches' buffers on first use.
#pragma once

#include <opencv2/core.hpp>

#include "stereo/stereo_calibration.h"
#include "stereo/triangulation.h"

namespace robocop::stereo {

enum class Side { Left, Right };

class RectifiedRig {
public:
  explicit RectifiedRig(const StereoCalibration& calibration);

  const StereoCalibration& calibration() const { return calibration_; }
  double focal_px() const { return focal_px_; }   // rectified, both cameras
  double baseline_m() const { return baseline_m_; }
  cv::Point2d principal_point() const { return {cx_, cy_}; }
  const cv::Matx34d& projection(Side s) const { return s == Side::Left ? p1_ : p2_; }
  const cv::Matx33d& rectification(Side s) const { return s == Side::Left ? r1_ : r2_; }
  // The frames are rectified already: no lens distortion, R1 = R2 = I and
  // each camera's K the rectified one (a parallel rig of two equal cameras,
  // such as the simulator's). Points and patches are then taken as they are.
  bool identity() const { return identity_; }

  cv::Point2d rectify_raw(Side s, cv::Point2d raw) const;
  cv::Point2d rectify_ideal(Side s, cv::Point2d ideal) const;
  // Rectified point -> the camera's raw pixel (through its lens).
  cv::Point2d raw_of_rectified(Side s, cv::Point2d rectified) const;

  // Parallel closed form on rectified points; the point in the left camera's frame.
  Range triangulate(cv::Point2d left_rectified, cv::Point2d right_rectified) const;
  // OpenCV's triangulatePoints on the same rectified points, same frame.
  Range triangulate_opencv(cv::Point2d left_rectified, cv::Point2d right_rectified) const;
  // A point of the rectified left frame in the left camera's own frame (R1ᵀ).
  cv::Point3d to_left_camera(cv::Point3d rectified) const;

  // The rectified image over `box` (rectified pixels, clipped to the image)
  // from the raw frame, bilinear; `out` is box-sized (reallocated only when
  // its size changes; with identity() a view of the frame, no copy). Returns
  // the clipped box.
  cv::Rect rectified_patch(Side s, const cv::Mat& raw, cv::Rect box, cv::Mat& out) const;

  // The whole rectified image (for pictures; ranging uses rectified_patch()).
  void rectify_image(Side s, const cv::Mat& raw, cv::Mat& out) const;

private:
  StereoCalibration calibration_;
  cv::Matx33d r1_, r2_;
  cv::Matx34d p1_, p2_;
  double focal_px_ = 0.0, cx_ = 0.0, cy_ = 0.0, baseline_m_ = 0.0;
  bool identity_ = false;
  cv::Mat map_left_[2], map_right_[2];  // rectified pixel -> raw pixel (fixed-point maps)
};

}  // namespace robocop::stereo
