// A stronger camera line follower: the line mask mapped onto the floor plane,
// a line fitted there, PID on its lateral offset and heading.
//
// Inverse perspective (vision::CameraModel, a pitched pinhole without roll):
// image row y sees the floor at horizontal distance d(y) =
// distance_from_floor(y) ahead of the camera, and column x at lateral offset
// L = tan(bearing(x)) · (d cos tilt + h sin tilt) (+ = left); robot-frame
// forward X = camera_forward_m + d. Only rows whose floor point lies within
// max_distance_m of the camera are used, every `row_step`-th row from the
// bottom up.
//
// Tracking: in each row the runs of at least min_run_px white pixels are
// candidates; the bottom-most row takes the run nearest where the previous
// fit predicts the line (the centreline at first), each next row the run
// nearest the previous row's point, if within max_jump_m + max_slope · (the
// forward step) (max_slope 2.5: lines up to 68° off the robot's heading);
// max_missed_rows (3) missed rows in a row end the track (a second line, a door frame or
// noise is never joined) — or, when it holds at most speck_rows points,
// discard it and start again higher up (a speck of noise near the bottom).
// Fit: least squares L = a + b·X over the tracked points within fit_span_m of
// the nearest one (the near portion of a curve), then again without the points
// whose residual exceeds outlier_m. Offset = a + b·lookahead_m, heading = atan(b).
//
// A track shorter than min_points whose last run touches the image's side
// border is a sharp corner — the line leaves the view there (it is never
// discarded as a speck): the follower turns hard toward that side
// (corner_turn, at corner_forward), as the tutorial's bot does.
// Steer: turn = PID(aim) + PID(heading) (both + = left), aim =
// atan2(offset, lookahead_m) the bearing of the look-ahead point on the fitted
// line (pure pursuit: it carries the offset and, through the fit, the heading;
// the separate heading term is a small damping one, since a large heading gain
// can cancel the offset when the line crosses ahead), forward =
// max(min_forward, 1 − |heading| / slow_heading_rad − |offset| / slow_offset_m):
// sharp corners (the line leaving the view sideways) are taken nearly in place. Line lost (fewer than
// min_points): the last Steer is kept for hold_s, then line_seen = false and
// the robot backs up at lost_reverse (bringing the line back into the camera's
// view, whose near edge is ~0.27 m ahead of the axle), turning at search_turn
// toward the side it last turned to. Never seen since reset counts as lost
// from the first update on.
// Guarantees: after the first mask of a given size update() performs no heap
// allocation (the point buffer is reserved for one point per row); the fit is
// a pure function of the mask, the parameters and the previous prediction.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "control/line_following.h"
#include "control/pid.h"
#include "vision/camera_model.h"

namespace robocop::control {

struct FloorPoint {
  double x_m = 0.0;  // forward of the axle
  double y_m = 0.0;  // + = left
};

struct FitLineParams {
  vision::CameraModel camera;        // of the mask's image
  double camera_forward_m = 0.08;    // camera ahead of the axle
  double max_distance_m = 0.9;       // from the camera, along the floor
  int row_step = 1;
  int min_run_px = 3;
  double max_jump_m = 0.04;
  double max_slope = 2.5;
  double fit_span_m = 0.12;
  double outlier_m = 0.02;
  int min_points = 4;
  int max_missed_rows = 3;           // rows in a row without the line end the track
  int speck_rows = 3;
  double lookahead_m = 0.30;         // from the axle
  // On the aim angle [rad] and the heading [rad]; output in turn fractions.
  PidGains offset_pid{.kp = 2.0, .ki = 0.0, .kd = 0.1, .integral_limit = 0.1, .output_limit = 1.0,
                      .derivative_tau_s = 0.05};
  PidGains heading_pid{.kp = 0.3, .ki = 0.0, .kd = 0.05, .integral_limit = 0.1, .output_limit = 1.0,
                       .derivative_tau_s = 0.05};
  double slow_heading_rad = 0.8;
  double slow_offset_m = 0.25;
  double min_forward = 0.2;
  double hold_s = 0.4;
  double search_turn = 0.3;
  double corner_turn = 0.9;     // short track leaving the view sideways
  double corner_forward = 0.15;
  double lost_reverse = 0.4;
};

struct FloorLineFit {
  double a_m = 0.0;          // lateral offset at the axle (X = 0) [m]
  double b = 0.0;            // dL/dX
  double offset_m = 0.0;     // at lookahead_m, + = left
  double heading_rad = 0.0;  // + = line turns left
  double near_m = 0.0, far_m = 0.0;  // forward extent of the fitted points
  int points = 0;            // used in the final fit
  int tracked = 0;           // tracked rows
  int exit_side = 0;         // the track's last run touches the image's left (+1) or right (−1) border
  bool short_track = false;  // fewer than min_points, but leaving the view sideways: offset only
};

// Maps the tracked line of `mask` to floor points (into `points`, cleared
// first; capacity kept) and fits it. `predicted_y_at(X)` is the previous fit
// (a + b·X) or nullopt. Throws std::invalid_argument when the mask is not
// CV_8UC1 of the camera's size.
std::optional<FloorLineFit> fit_floor_line(const cv::Mat& mask, const FitLineParams& p,
                                           const std::optional<FloorLineFit>& previous,
                                           std::vector<FloorPoint>& points);

class FitLineFollower final : public LineFollower {
public:
  explicit FitLineFollower(const FitLineParams& p);

  Steer update(const LineInput& in) override;
  void reset() override;
  std::string name() const override { return "fit"; }

  const std::optional<FloorLineFit>& last_fit() const { return fit_; }
  const std::vector<FloorPoint>& last_points() const { return points_; }

private:
  FitLineParams p_;
  Pid offset_pid_, heading_pid_;
  std::vector<FloorPoint> points_;
  std::optional<FloorLineFit> fit_;
  Steer last_steer_;
  double last_frame_s_ = 0.0;
  double last_seen_s_ = 0.0;
  bool have_frame_ = false;
  bool ever_seen_ = false;
  double start_s_ = 0.0;     // first update since reset (never seen: lost after hold_s)
  bool have_start_ = false;
};

}  // namespace robocop::control
