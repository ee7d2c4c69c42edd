#include "control/line_sensors_follow.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace robocop::control {

namespace {
// Index of the middle sensor: sensor i sits (kCentreSensor − i) spacings left of it.
constexpr int kCentreSensor = kLineSensorCount / 2;
}  // namespace

SensorCalibration::SensorCalibration(double min_range_counts) : min_range_(min_range_counts) {}

SensorCalibration::SensorCalibration(const SensorValues& lo, const SensorValues& hi)
    : fixed_(true), any_(true), lo_(lo), hi_(hi) {
  for (int i = 0; i < kLineSensorCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!(std::isfinite(lo[k]) && std::isfinite(hi[k]) && hi[k] > lo[k]))
      throw std::invalid_argument("SensorCalibration: sensor " + std::to_string(i) +
                                  " needs a line reading above its floor reading");
  }
}

void SensorCalibration::observe(const LineSensorReadings& r) {
  if (fixed_) return;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double v = r[i];
    if (!any_) {
      lo_[i] = hi_[i] = v;
    } else {
      lo_[i] = std::min(lo_[i], v);
      hi_[i] = std::max(hi_[i], v);
    }
  }
  any_ = true;
}

SensorValues SensorCalibration::calibrated(const LineSensorReadings& r) const {
  SensorValues v{};
  if (!any_) return v;
  const double pool_lo = *std::min_element(lo_.begin(), lo_.end());
  const double pool_hi = *std::max_element(hi_.begin(), hi_.end());
  for (std::size_t i = 0; i < r.size(); ++i) {
    double lo = lo_[i], hi = hi_[i];
    if (!fixed_ && hi - lo < min_range_) {
      lo = pool_lo;
      hi = pool_hi;
      if (hi - lo < min_range_) continue;  // nothing learned yet: 0
    }
    v[i] = std::clamp((r[i] - lo) / (hi - lo), 0.0, 1.0);
  }
  return v;
}

void SensorCalibration::reset() {
  if (fixed_) return;
  any_ = false;
  lo_ = {};
  hi_ = {};
}

std::optional<double> sensor_line_position(const SensorValues& v, double spacing_m, double noise_floor,
                                           double seen_threshold) {
  bool seen = false;
  double sw = 0.0, swp = 0.0;
  for (int i = 0; i < kLineSensorCount; ++i) {
    const double vi = v[static_cast<std::size_t>(i)];
    if (vi > seen_threshold) seen = true;
    const double w = vi - noise_floor;
    if (w <= 0.0) continue;
    sw += w;
    swp += w * (kCentreSensor - i) * spacing_m;
  }
  if (!seen || sw <= 0.0) return std::nullopt;
  return swp / sw;
}

SensorLineFollower::SensorLineFollower(const SensorLineParams& p)
    : p_(p),
      cal_(p.lo && p.hi ? SensorCalibration(*p.lo, *p.hi) : SensorCalibration(p.min_range_counts)),
      pid_(p.pid) {
  if (p.lo.has_value() != p.hi.has_value())
    throw std::invalid_argument("SensorLineFollower: give both lo and hi calibration, or neither");
}

Steer SensorLineFollower::update(const LineInput& in) {
  const double dt = have_time_ ? in.time_s - last_time_s_ : 0.0;
  last_time_s_ = in.time_s;
  have_time_ = true;
  cal_.observe(in.sensors);
  position_ = sensor_line_position(cal_.calibrated(in.sensors), p_.spacing_m, p_.noise_floor,
                                   p_.seen_threshold);
  Steer s;
  if (position_) {
    ever_seen_ = true;
    last_seen_m_ = *position_;
    s.line_seen = true;
    s.error = *position_;
    s.turn = dt > 0.0 ? pid_.update(*position_, dt) : std::clamp(p_.pid.kp * *position_, -1.0, 1.0);
    s.forward = std::max(0.0, 1.0 - p_.slow_down * std::abs(*position_) / (kCentreSensor * p_.spacing_m));
    return s;
  }
  s.line_seen = false;
  if (!ever_seen_) return s;  // nothing to go by: stand still
  if (std::abs(last_seen_m_) <= p_.centre_band_m) {
    s.forward = p_.lost_straight_forward;
    s.error = last_seen_m_;
  } else {
    const double side = last_seen_m_ > 0.0 ? 1.0 : -1.0;
    s.forward = p_.lost_forward;
    s.turn = side * p_.lost_turn;
    s.error = side * p_.lost_error_spacings * p_.spacing_m;
  }
  return s;
}

void SensorLineFollower::reset() {
  cal_.reset();
  pid_.reset();
  position_.reset();
  last_seen_m_ = 0.0;
  ever_seen_ = false;
  have_time_ = false;
  last_time_s_ = 0.0;
}

}  // namespace robocop::control
