// Line following with the five LED-LDR sensors under the front bumper, as
// line-sensor libraries do it: calibrate, take the weighted average, PID.
//
// Calibration. Each reading r_i [ADC counts] becomes v_i = (r_i − lo_i)/(hi_i − lo_i)
// clamped to [0, 1] (0 = floor, 1 = line). lo/hi are given (per sensor) or
// learned online as the minimum and maximum each sensor has read since reset.
// A sensor that has not yet seen both floor and line (its own range below
// `min_range_counts`) uses the range pooled over all five sensors, so the
// follower works from the first reading when some sensor sees the line and
// another the floor; with no usable range at all every v_i is 0 (line not seen).
//
// Position. Sensor i sits at p_i = (2 − i)·spacing_m (index 0 = leftmost,
// + = left). The line position is Σ w_i p_i / Σ w_i with w_i = v_i − noise_floor
// (values at or below the floor count 0). The line is seen when some v_i
// exceeds `seen_threshold`; otherwise the follower reports line_seen = false
// and steers toward the side where it last saw the line (straight on, slower,
// when it was last seen within `centre_band_m` of the middle: a gap or the end
// of the line ahead).
//
// Steer: turn = PID(position) [position in metres], forward slowed by
// |position|. Time comes from LineInput::time_s. No allocation in update().
//
// Raw "line seen" (sensors_see_line()): without calibration, some reading
// above kLineSeenCounts. The mission decides with it that the robot stands
// on the line (at the start, after a search, back from a tackle).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "common/line_sensors.h"
#include "control/line_following.h"
#include "control/pid.h"

namespace robocop::control {

using SensorValues = std::array<double, kLineSensorCount>;

// [ADC counts] a raw reading above this is over the line: between the dark
// floor's ~120 and the white line's ~900 (robot::LineSensorParams), clear of both.
inline constexpr std::uint16_t kLineSeenCounts = 500;

// Whether any sensor reads the line, uncalibrated. Pure.
inline bool sensors_see_line(const LineSensorReadings& r, std::uint16_t threshold_counts = kLineSeenCounts) {
  return std::any_of(r.begin(), r.end(), [&](std::uint16_t v) { return v > threshold_counts; });
}

class SensorCalibration {
public:
  // Learned online from the readings passed to observe().
  explicit SensorCalibration(double min_range_counts = 200.0);
  // Fixed per-sensor floor (lo) and line (hi) readings; throws std::invalid_argument
  // unless hi_i > lo_i for every sensor.
  SensorCalibration(const SensorValues& lo, const SensorValues& hi);

  void observe(const LineSensorReadings& r);  // no-op when fixed
  SensorValues calibrated(const LineSensorReadings& r) const;
  void reset();
  bool fixed() const { return fixed_; }
  const SensorValues& lo() const { return lo_; }
  const SensorValues& hi() const { return hi_; }

private:
  bool fixed_ = false;
  bool any_ = false;
  double min_range_ = 200.0;
  SensorValues lo_{}, hi_{};
};

// Weighted-average line position [m, + = left], nullopt when no value exceeds
// seen_threshold. Pure.
std::optional<double> sensor_line_position(const SensorValues& v, double spacing_m, double noise_floor,
                                           double seen_threshold);

struct SensorLineParams {
  double spacing_m = 0.015;
  std::optional<SensorValues> lo, hi;   // given calibration [counts]; else learned online
  double min_range_counts = 200.0;
  double noise_floor = 0.1;
  double seen_threshold = 0.35;
  PidGains pid{.kp = 28.0, .ki = 0.0, .kd = 1.2, .integral_limit = 0.05, .output_limit = 1.0,
               .derivative_tau_s = 0.02};
  double slow_down = 0.5;        // forward = 1 − slow_down · |position| / (2·spacing)
  double lost_turn = 0.9;        // turn toward the last side when lost
  double lost_forward = 0.1;
  double centre_band_m = 0.006;  // lost within this of the middle → straight on
  double lost_straight_forward = 0.6;
  double lost_error_spacings = 3.0;  // lost to one side: error reported this many spacings out (beyond the outer sensor)
};

class SensorLineFollower final : public LineFollower {
public:
  explicit SensorLineFollower(const SensorLineParams& p = {});

  Steer update(const LineInput& in) override;
  void reset() override;
  std::string name() const override { return "sensors"; }

  const SensorCalibration& calibration() const { return cal_; }
  std::optional<double> last_position() const { return position_; }

private:
  SensorLineParams p_;
  SensorCalibration cal_;
  Pid pid_;
  std::optional<double> position_;
  double last_seen_m_ = 0.0;
  bool ever_seen_ = false;
  double last_time_s_ = 0.0;
  bool have_time_ = false;
};

}  // namespace robocop::control
