// The camera's lens: pinhole intrinsics and OpenCV's five-coefficient lens
// distortion (Brown–Conrady: radial k1, k2, k3, tangential p1, p2), shared by
// the simulator (which renders what such a lens gives) and vision (which
// undoes it), so that both use one model.
//
// Coordinates. Pixel coordinates here are continuous with pixel u spanning
// [u, u + 1) (its centre at u + 0.5), as in vision::CameraModel and the
// renderer. OpenCV puts pixel centres at whole numbers: its principal point is
// this one less 0.5 (to_opencv_cx() / from_opencv_cx()), and robot.yaml's
// cx_px / cy_px and calibration files use OpenCV's convention. Normalised
// coordinates are x = (u − cx) / fx, y = (v − cy) / fy of the ideal pinhole;
// distort() maps them to where the lens puts them:
//   r² = x² + y²,  radial = 1 + k1 r² + k2 r⁴ + k3 r⁶
//   x_d = x · radial + 2 p1 x y + p2 (r² + 2 x²)
//   y_d = y · radial + p1 (r² + 2 y²) + 2 p2 x y
// undistort() inverts it by Newton's method, exact to 1e-12 wherever the lens
// model is monotone (lens_issue() checks that over the whole image).
// All functions are pure and allocation-free.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "robot/description.h"

namespace robocop::robot {

struct Lens {
  int width_px = 320, height_px = 240;
  double fx = 0.0, fy = 0.0;  // focal lengths in columns and rows [px]
  double cx = 0.0, cy = 0.0;  // principal point, continuous coordinates [px]
  std::array<double, 5> k{};  // k1, k2, p1, p2, k3 (OpenCV's order)

  bool distorted() const { return k != std::array<double, 5>{}; }
  // Where the lens puts the ideal normalised point (x, y).
  std::array<double, 2> distort(double x, double y) const;
  // The ideal normalised point the lens puts at (xd, yd); nullopt where
  // Newton's method does not converge (beyond the fold of a non-monotone lens).
  std::optional<std::array<double, 2>> undistort(double xd, double yd) const;
  // Pixel <-> ideal normalised coordinates through the distortion.
  std::optional<std::array<double, 2>> ray_of_pixel(double u, double v) const;
  std::array<double, 2> pixel_of_ray(double x, double y) const;
};

// Focal length [px] of a pinhole `width_px` wide with horizontal field of view hfov_deg.
double focal_from_hfov(int width_px, double hfov_deg);
// The lens of a camera description: fx_px 0 takes the focal length from
// hfov_deg, fy_px 0 equals fx, cx_px / cy_px 0 the image centre.
Lens lens_of(const CameraParams& camera);

// `camera` with these intrinsics (fx_px, fy_px, cx_px, cy_px: robot.yaml's
// convention) and distortion k1, k2, p1, p2, k3.
CameraParams with_intrinsics(CameraParams camera, const std::array<double, 4>& fx_fy_cx_cy,
                             const std::array<double, 5>& k);
// `camera` with the intrinsics and distortion (fx_px … k3) of `lens`.
CameraParams with_lens_of(CameraParams camera, const CameraParams& lens);

// OpenCV's principal point coordinate (pixel centres at whole numbers) <-> ours.
inline double to_opencv_cx(double cx) { return cx - 0.5; }
inline double from_opencv_cx(double cx_opencv) { return cx_opencv + 0.5; }

// Why the distortion model cannot be inverted across the image (its radial
// part turns back before the image's corners, or a corner does not
// undistort), or nullopt when it can.
std::optional<std::string> lens_issue(const Lens& lens);

}  // namespace robocop::robot
