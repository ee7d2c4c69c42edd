#include "control/line_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace robocop::control {

namespace {

// All points at one distance (no slope information) when the normal
// equations' determinant is below this, relative to n².
constexpr double kFlatDeterminant = 1e-12;

struct LineLsq {
  double a = 0.0, b = 0.0;
  int n = 0;
};

// Least squares y = a + b·x over points[0..count) whose `keep` test holds.
template <typename Keep>
LineLsq least_squares(const std::vector<FloorPoint>& pts, std::size_t count, Keep keep) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const FloorPoint& q = pts[i];
    if (!keep(q)) continue;
    n += 1.0;
    sx += q.x_m;
    sy += q.y_m;
    sxx += q.x_m * q.x_m;
    sxy += q.x_m * q.y_m;
  }
  LineLsq r;
  r.n = static_cast<int>(n);
  if (r.n == 0) return r;
  const double det = n * sxx - sx * sx;
  if (std::abs(det) < kFlatDeterminant * n * n) {  // all at one distance: no slope information
    r.b = 0.0;
    r.a = sy / n;
  } else {
    r.b = (n * sxy - sx * sy) / det;
    r.a = (sy - r.b * sx) / n;
  }
  return r;
}

}  // namespace

namespace {

// The run of one mask row nearest `ref` laterally, of those at least
// min_run_px wide; err is infinite when there is none.
struct RowRun {
  double lateral_m = 0.0;  // + = left
  double err = std::numeric_limits<double>::infinity();
  int side = 0;            // +1 touches the left border, −1 the right
};

RowRun nearest_run(const std::uint8_t* row, int w, const FitLineParams& p, double depth, double ref) {
  RowRun best;
  int x = 0;
  while (x < w) {
    while (x < w && row[x] == 0) ++x;
    const int x0 = x;
    while (x < w && row[x] != 0) ++x;
    if (x - x0 < p.min_run_px) continue;
    const double lateral = std::tan(p.camera.bearing(0.5 * (x0 + x))) * depth;
    const double err = std::abs(lateral - ref);
    if (err < best.err) {
      best.err = err;
      best.lateral_m = lateral;
      best.side = x0 == 0 ? 1 : (x == w ? -1 : 0);
    }
  }
  return best;
}

// Tracks the line row by row from the bottom of `mask` up into `points`
// (cleared first); returns the exit side of the last accepted run.
int track_line(const cv::Mat& mask, const FitLineParams& p, const std::optional<FloorLineFit>& previous,
               std::vector<FloorPoint>& points) {
  points.clear();
  const double tilt = p.camera.tilt_deg * std::numbers::pi / 180.0;
  const double cos_t = std::cos(tilt), sin_t = std::sin(tilt);
  int misses = 0;
  bool started = false;
  int exit_side = 0;  // of the last accepted run: +1 touches the left border, −1 the right
  FloorPoint last{};
  for (int y = mask.rows - 1; y >= 0; y -= p.row_step) {
    const auto d = p.camera.distance_from_floor(y + 0.5);
    if (!d || *d > p.max_distance_m) break;
    const double depth = *d * cos_t + p.camera.height_m * sin_t;  // along the optical axis
    const double x_fwd = p.camera_forward_m + *d;
    double ref = 0.0, allow = std::numeric_limits<double>::infinity();
    if (started) {
      ref = last.y_m;
      allow = p.max_jump_m + p.max_slope * std::abs(x_fwd - last.x_m);
    } else if (previous) {
      ref = previous->a_m + previous->b * x_fwd;
    }
    const RowRun best = nearest_run(mask.ptr<std::uint8_t>(y), mask.cols, p, depth, ref);
    if (std::isfinite(best.err) && best.err <= allow) {
      last = {x_fwd, best.lateral_m};
      points.push_back(last);
      exit_side = best.side;
      started = true;
      misses = 0;
    } else if (started && ++misses >= p.max_missed_rows) {
      if (static_cast<int>(points.size()) > p.speck_rows || exit_side != 0) break;
      points.clear();  // a speck of noise: start again higher up
      exit_side = 0;
      started = false;
      misses = 0;
    }
  }
  return exit_side;
}

// Too short to fit, but the line leaves the view sideways: where it was.
FloorLineFit short_track_fit(const std::vector<FloorPoint>& points, FloorLineFit f) {
  double sy = 0.0;
  for (const FloorPoint& q : points) sy += q.y_m;
  f.a_m = f.offset_m = sy / f.tracked;
  f.points = f.tracked;
  f.near_m = points.front().x_m;
  f.far_m = points.back().x_m;
  f.short_track = true;
  return f;
}

// Least squares over the near portion (curves: points are in increasing
// forward distance), then again without the outliers.
std::optional<FloorLineFit> fit_near_portion(const std::vector<FloorPoint>& points, const FitLineParams& p,
                                             FloorLineFit f) {
  const double limit = points.front().x_m + p.fit_span_m;
  std::size_t count = 0;
  while (count < points.size() && points[count].x_m <= limit) ++count;
  const LineLsq first = least_squares(points, count, [](const FloorPoint&) { return true; });
  const LineLsq second = least_squares(points, count, [&](const FloorPoint& q) {
    return std::abs(q.y_m - (first.a + first.b * q.x_m)) <= p.outlier_m;
  });
  const LineLsq& fit = second.n >= p.min_points ? second : first;
  if (fit.n < p.min_points) return std::nullopt;
  f.a_m = fit.a;
  f.b = fit.b;
  f.points = fit.n;
  f.offset_m = fit.a + fit.b * p.lookahead_m;
  f.heading_rad = std::atan(fit.b);
  f.near_m = points.front().x_m;
  f.far_m = points[count - 1].x_m;
  return f;
}

}  // namespace

std::optional<FloorLineFit> fit_floor_line(const cv::Mat& mask, const FitLineParams& p,
                                           const std::optional<FloorLineFit>& previous,
                                           std::vector<FloorPoint>& points) {
  if (mask.empty() || mask.type() != CV_8UC1 || mask.cols != p.camera.width_px ||
      mask.rows != p.camera.height_px)
    throw std::invalid_argument("fit_floor_line: mask must be CV_8UC1 of the camera's size " +
                                std::to_string(p.camera.width_px) + "x" + std::to_string(p.camera.height_px));
  if (p.row_step < 1 || p.min_run_px < 1 || p.min_points < 2)
    throw std::invalid_argument("fit_floor_line: row_step, min_run_px ≥ 1 and min_points ≥ 2 required");
  FloorLineFit f;
  f.exit_side = track_line(mask, p, previous, points);
  f.tracked = static_cast<int>(points.size());
  if (f.tracked == 0) return std::nullopt;
  if (f.tracked < p.min_points) {
    if (f.exit_side == 0) return std::nullopt;
    return short_track_fit(points, f);
  }
  return fit_near_portion(points, p, f);
}

FitLineFollower::FitLineFollower(const FitLineParams& p)
    : p_(p), offset_pid_(p.offset_pid), heading_pid_(p.heading_pid) {
  points_.reserve(static_cast<std::size_t>(std::max(1, p.camera.height_px)));
}

Steer FitLineFollower::update(const LineInput& in) {
  if (!have_start_) {
    start_s_ = in.time_s;
    have_start_ = true;
  }
  if (in.line_mask) {
    const double dt = have_frame_ ? in.time_s - last_frame_s_ : 0.0;
    last_frame_s_ = in.time_s;
    have_frame_ = true;
    const auto fit = fit_floor_line(*in.line_mask, p_, fit_, points_);
    if (fit && fit->short_track) {
      // The near line leaves the view sideways (a sharp corner): turn hard toward it.
      ever_seen_ = true;
      last_seen_s_ = in.time_s;
      fit_.reset();
      offset_pid_.reset();
      heading_pid_.reset();
      Steer s;
      s.turn = fit->exit_side * p_.corner_turn;
      s.forward = p_.corner_forward;
      s.line_seen = true;
      s.error = fit->offset_m;
      last_steer_ = s;
      return s;
    }
    if (fit) {
      fit_ = fit;
      ever_seen_ = true;
      last_seen_s_ = in.time_s;
      // The look-ahead point's bearing (pure pursuit): offset and heading in one
      // angle, so a line crossing ahead never cancels its own correction.
      const double aim = std::atan2(fit->offset_m, p_.lookahead_m);
      double turn;
      if (dt > 0.0) {
        turn = offset_pid_.update(aim, dt) + heading_pid_.update(fit->heading_rad, dt);
      } else {
        turn = p_.offset_pid.kp * aim + p_.heading_pid.kp * fit->heading_rad;
      }
      Steer s;
      s.turn = std::clamp(turn, -1.0, 1.0);
      s.forward = std::max(p_.min_forward, 1.0 - std::abs(fit->heading_rad) / p_.slow_heading_rad -
                                               std::abs(fit->offset_m) / p_.slow_offset_m);
      s.line_seen = true;
      s.error = fit->offset_m;
      last_steer_ = s;
      return s;
    }
  }
  const double since = in.time_s - (ever_seen_ ? last_seen_s_ : start_s_);
  if (since <= p_.hold_s) return last_steer_;
  // Lost for longer than hold_s: back up, turning toward the last turn's side.
  Steer s;
  s.line_seen = false;
  s.forward = -p_.lost_reverse;
  s.turn = (last_steer_.turn >= 0.0 ? 1.0 : -1.0) * p_.search_turn;
  s.error = last_steer_.error;
  fit_.reset();
  offset_pid_.reset();
  heading_pid_.reset();
  return s;
}

void FitLineFollower::reset() {
  offset_pid_.reset();
  heading_pid_.reset();
  points_.clear();
  fit_.reset();
  last_steer_ = Steer{};
  have_frame_ = false;
  ever_seen_ = false;
  have_start_ = false;
  start_s_ = 0.0;
  last_frame_s_ = last_seen_s_ = 0.0;
}

}  // namespace robocop::control
