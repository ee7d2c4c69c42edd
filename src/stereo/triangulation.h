// Stereo triangulation as the tutorial derives it, and OpenCV's general case.
//
// Coordinates. A camera frame has x right, y down, z along the optical axis
// (the tutorial's Z), in metres; image points are in pixels measured from the
// principal point (x right, y down), focal length f in pixels (square
// pixels). The left camera's frame is the reference: the tutorial's X, Y, Z.
//
// Closed forms (the tutorial's stereo chapter):
//  * Parallel cameras, the right one b to the right:
//      Z = b·f / (xL − xR),  X = xL·Z / f,  Y = yL·Z / f.
//  * Verged by φ about Y (the right camera turned towards the left one's
//    axis, both on the XZ plane), fixation point Zo = b / tan φ:
//      Z = b·f / (xL − xR + f·b / Zo), X and Y as above.
//    This is the paraxial form: it takes the right camera's image of a point
//    as shifted by f·tan φ, true on the axis; off it, xR moves by a further
//    f·tan φ·tan²(angle off the right camera's axis) and more for larger φ
//    (verged_error_bound_px() states it). triangulate_rotated() is exact.
//  * Rotation about X, or about the optical axis (or any rotation R of the
//    right camera with the baseline along the left one's x): rectify first —
//    the right camera's ray is turned back by R into the left camera's
//    orientation and reprojected (derotate_right()), and the parallel form
//    applies. This is the tutorial's p' = Rᵀ(p − T) for the rays.
//  * General (any K, distortion, R, T): GeneralRig, through OpenCV's
//    stereoRectify and triangulatePoints (rectified.h holds the rig).
// R, T are OpenCV's stereoCalibrate convention: a point p in the left
// camera's frame is R·p + T in the right one's, so a right camera b to the
// right of the left one has T = (−b, 0, 0).
//
// Degenerate geometry is never a number: zero or negative disparity (a point
// at infinity or behind), a point behind either camera, non-finite input all
// return Range::ranged == false with the reason (a static string).
#pragma once

#include <opencv2/core.hpp>

namespace robocop::stereo {

struct Range {
  bool ranged = false;
  const char* why = "not triangulated";  // when !ranged: why (static string)
  cv::Point3d p;                          // [m] in the left camera's frame, when ranged
};

// Image point [px] from the principal point.
struct ImagePoint {
  double x = 0.0, y = 0.0;
};

Range triangulate_parallel(ImagePoint left, double x_right_px, double baseline_m, double focal_px);
// The tutorial's verged rig (paraxial form); phi_rad > 0 converges, Zo = b / tan φ.
Range triangulate_verged(ImagePoint left, double x_right_px, double baseline_m, double focal_px, double phi_rad);
// The most the paraxial form misplaces xR [px] for a point seen `off_axis_rad`
// from the right camera's axis (horizontally), to second order in φ.
double verged_error_bound_px(double focal_px, double phi_rad, double off_axis_rad);

// The right camera's image point turned back into the left camera's
// orientation: its ray v = Rᵀ·(x, y, f) reprojected as f·v.x / v.z, f·v.y / v.z.
// `behind` when the ray points away from the left camera's view (v.z ≤ 0).
struct Derotated {
  ImagePoint p;
  bool behind = false;
};
Derotated derotate_right(ImagePoint right, const cv::Matx33d& r, double focal_px);
// A rig whose right camera is rotated by R and sits b along the left camera's
// x axis (T = −R·(b, 0, 0)): derotate, then the parallel form. The point must
// also lie in front of the right camera.
Range triangulate_rotated(ImagePoint left, ImagePoint right, const cv::Matx33d& r, double baseline_m,
                          double focal_px);

// The rotation of the right camera's frame for a verge φ about Y (the tutorial's
// Case 2a: its axis turned towards the left camera), a turn about X, and a roll
// about its optical axis, applied in that order; R maps left-frame directions
// into the right frame (OpenCV's convention).
cv::Matx33d rig_rotation(double verge_rad, double pitch_rad, double roll_rad);

// Depth's standard deviation from a disparity's: σZ = Z² · σd / (b·f) [m].
double depth_sigma_m(double z_m, double disparity_sigma_px, double baseline_m, double focal_px);

}  // namespace robocop::stereo
