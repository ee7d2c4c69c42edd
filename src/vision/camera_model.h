// Where an upright cylinder standing on the floor appears to the robot's camera.
//
// Model: the simulator's pinhole (sim/camera_renderer.h) — by default square
// pixels, principal point at the image centre, f = (width/2) / tan(hfov/2);
// with intrinsics given (fx_px, fy_px, cx_px, cy_px as robot/lens.h resolves
// them) focal lengths fx in columns and fy in rows and that principal point.
// Optical centre `height_m` above the floor, pitched down by `tilt_deg`. Image
// rows are continuous coordinates (row boundary y; pixel row v spans [v, v+1)).
// The model is of the ideal (undistorted) image: `distortion` is the lens's
// (robot/lens.h), which vision::Perception undoes before it measures
// (perception.h); no function below applies it.
//
// For a cylinder of height H and radius r whose nearest surface point is at
// horizontal distance `near_m` from the camera, the silhouette's top is the near
// point of the top rim and its bottom the near point of the base, so
//   top_row(near)    = cy + f·tan(−atan((H − h_c)/near) + tilt)
//   bottom_row(near) = cy + f·tan( atan(h_c/near)       + tilt)
// (rows grow downwards). distance_from_floor() inverts bottom_row(),
// distance_from_height() inverts bottom_row − top_row (monotone in near).
// All functions are pure, allocation-free and return nullopt where the
// geometry has no answer (a floor row at or above the horizon, …).
#pragma once

#include <array>
#include <optional>

#include "common/colour_space.h"
#include "robot/description.h"
#include "robot/lens.h"

namespace robocop::vision {

struct CameraModel {
  int width_px = 640;
  int height_px = 480;
  double hfov_deg = 60.0;
  double height_m = 0.15;   // optical centre above the floor
  double tilt_deg = 15.0;   // pitched down from horizontal
  double target_height_m = 0.25;
  double target_diameter_m = 0.10;
  // Intrinsics, continuous coordinates (robot/lens.h); 0: derived as before
  // (fx from hfov_deg, fy = fx, the image centre).
  double fx_px = 0.0, fy_px = 0.0, cx_px = 0.0, cy_px = 0.0;
  std::array<double, 5> distortion{};  // k1, k2, p1, p2, k3 (OpenCV's order)
  // How the camera encodes light (common/colour_space.h): vision undoes it
  // before judging colours and brightness. Linear here; camera_model_of()
  // takes the robot's (sRGB by default, as every webcam).
  Response response{false, 1.0};

  // Focal length in columns (fx) and in rows (fy) [px].
  double focal_px() const;
  double focal_rows_px() const { return fy_px > 0.0 ? fy_px : focal_px(); }
  double cx() const { return cx_px > 0.0 ? cx_px : width_px / 2.0; }
  double cy() const { return cy_px > 0.0 ? cy_px : height_px / 2.0; }
  // The lens these intrinsics and this distortion make.
  robot::Lens lens() const;

  // Row (continuous) where a point at horizontal distance `dist_m` and height
  // `z_m` above the floor appears; nullopt if behind or outside ±90°.
  std::optional<double> row_of(double dist_m, double z_m) const;
  // Horizontal distance to the floor point seen at row `y`; nullopt above the horizon.
  std::optional<double> distance_from_floor(double y) const;
  // Near-surface distance of an upright target whose silhouette's top is at row
  // `y` (inverts the top row above); nullopt if that row is at or below the
  // height of the target's rim seen from infinitely far.
  std::optional<double> distance_from_top(double y) const;
  // Near-surface distance of an upright target whose silhouette spans `height_rows`.
  std::optional<double> distance_from_height(double height_rows) const;
  // Pixel width of the target whose near surface is at `near_m` (its diameter
  // seen at the distance of its axis).
  double width_rows_at(double near_m) const;
  // Bounding-box width of that target centred on column `x` and `height_rows`
  // tall. Off the axis (u = (x − cx)/f) the cylinder at one forward distance
  // is farther away, but seen where the image stretches: its silhouette grows
  // by √(1 + tan² bearing), tan bearing = u · cos(tilt). With the camera
  // tilted, verticals lean by about u · sin(tilt), widening the box by
  // height · |u| · sin(tilt).
  double box_width_at(double near_m, double x, double height_rows) const;
  double height_rows_at(double near_m) const;
  // Bearing of image column x [rad], + = left of the optical axis.
  double bearing(double x) const;
  // Verticals lean: pitched down by tilt, the camera sees every vertical world
  // line pass through one vanishing point (cx, cy + f / tan(tilt)) below the
  // image. upright_x() is the (continuous) column where the vertical through
  // image point (x, y) crosses row `ref_row`; column_on_row() inverts it. In
  // upright columns a standing cylinder's sides are straight up and down.
  // lean_scale() is the factor by which offsets from cx at row y scale to
  // ref_row (1 with no tilt).
  double lean_scale(double y, double ref_row) const;
  // The vanishing point's row (infinite with no tilt), and lean_scale() from
  // it without the trigonometry, for loops over many rows.
  double vanishing_row() const;
  static double lean_scale_from(double vanishing_row, double y, double ref_row);
  double upright_x(double x, double y, double ref_row) const;
  double column_on_row(double upright_x, double y, double ref_row) const;
};

// The model of a robot's camera from its description: image size, field of
// view or intrinsics, lens distortion, mount height and tilt, and the
// cylinder size the course's rules give. (With a calibration file:
// camera_model_from() in camera_calibration.h.)
CameraModel camera_model_of(const robot::RobotDescription& robot);

}  // namespace robocop::vision
