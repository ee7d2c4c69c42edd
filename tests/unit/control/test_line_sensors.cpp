// SensorLineFollower: calibration (given and learned), the weighted-average
// position (sensor i at (2 − i)·15 mm, + = left), line lost and the side it
// was last seen, and the PID's steering sign.
#include <gtest/gtest.h>

#include "control/line_sensors_follow.h"

namespace {

using namespace robocop;
using namespace robocop::control;

constexpr double kS = 0.015;

TEST(SensorLine, CentredIsZero) {
  const auto p = sensor_line_position({0.0, 0.2, 1.0, 0.2, 0.0}, kS, 0.1, 0.35);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(*p, 0.0, 1e-12);
}

TEST(SensorLine, UnderSensorOneIsPlusOneSpacing) {
  // Sensor 1 is the second from the left: +15 mm.
  const auto p = sensor_line_position({0.0, 1.0, 0.0, 0.0, 0.0}, kS, 0.1, 0.35);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(*p, 0.015, 1e-12);
  const auto q = sensor_line_position({0.3, 1.0, 0.3, 0.0, 0.0}, kS, 0.1, 0.35);  // symmetric spill
  EXPECT_NEAR(*q, 0.015, 1e-12);
  EXPECT_NEAR(*sensor_line_position({0.0, 0.0, 0.0, 0.0, 1.0}, kS, 0.1, 0.35), -0.030, 1e-12);
}

TEST(SensorLine, BetweenSensorsInterpolates) {
  // Equal on 1 and 2: halfway, 7.5 mm. Weights (0.8 − 0.1) and (0.4 − 0.1):
  // (0.7·15 + 0.3·0) / 1.0 = 10.5 mm.
  EXPECT_NEAR(*sensor_line_position({0.0, 0.8, 0.8, 0.0, 0.0}, kS, 0.1, 0.35), 0.0075, 1e-12);
  EXPECT_NEAR(*sensor_line_position({0.0, 0.8, 0.4, 0.0, 0.0}, kS, 0.1, 0.35), 0.0105, 1e-12);
}

TEST(SensorLine, NothingAboveThresholdIsLost) {
  EXPECT_FALSE(sensor_line_position({0.3, 0.3, 0.3, 0.3, 0.3}, kS, 0.1, 0.35).has_value());
  EXPECT_FALSE(sensor_line_position({0, 0, 0, 0, 0}, kS, 0.1, 0.35).has_value());
}

TEST(SensorCalibration, GivenRangesMapEachSensor) {
  const SensorValues lo{100, 120, 140, 160, 180}, hi{900, 920, 940, 960, 980};
  SensorCalibration cal(lo, hi);
  const SensorValues v = cal.calibrated({100, 520, 940, 0, 1023});
  EXPECT_NEAR(v[0], 0.0, 1e-12);
  EXPECT_NEAR(v[1], 0.5, 1e-12);   // (520 − 120) / 800
  EXPECT_NEAR(v[2], 1.0, 1e-12);
  EXPECT_NEAR(v[3], 0.0, 1e-12);   // below lo: clamped
  EXPECT_NEAR(v[4], 1.0, 1e-12);   // above hi: clamped
  EXPECT_THROW(SensorCalibration(hi, lo), std::invalid_argument);
}

TEST(SensorCalibration, LearnedOnlineWithPooledRangeAtFirst) {
  SensorCalibration cal(200.0);
  EXPECT_EQ(cal.calibrated({900, 120, 120, 120, 120})[0], 0.0);  // nothing learned yet
  cal.observe({120, 120, 900, 120, 120});
  // Sensor 2 has seen only the line, the others only the floor: each uses the
  // pooled range 120..900.
  SensorValues v = cal.calibrated({120, 510, 900, 120, 120});
  EXPECT_NEAR(v[1], 0.5, 1e-12);
  EXPECT_NEAR(v[2], 1.0, 1e-12);
  // Sensor 1 then sees a brighter line (1000) and a darker floor (100): its own range.
  cal.observe({120, 1000, 200, 120, 120});
  cal.observe({120, 100, 200, 120, 120});
  v = cal.calibrated({120, 550, 900, 120, 120});
  EXPECT_NEAR(v[1], 0.5, 1e-12);   // (550 − 100) / 900
  EXPECT_NEAR(v[2], 1.0, 1e-12);   // own range 200..900
  EXPECT_EQ(cal.lo()[1], 100.0);
  EXPECT_EQ(cal.hi()[1], 1000.0);
}

TEST(SensorFollower, SteersTowardTheLineAndRemembersTheSide) {
  SensorLineParams p;
  p.lo = SensorValues{120, 120, 120, 120, 120};
  p.hi = SensorValues{900, 900, 900, 900, 900};
  SensorLineFollower f(p);
  LineInput in;
  in.sensors = {120, 120, 900, 120, 120};
  Steer s = f.update(in);
  EXPECT_TRUE(s.line_seen);
  EXPECT_NEAR(s.error, 0.0, 1e-12);
  EXPECT_NEAR(s.turn, 0.0, 1e-12);
  EXPECT_NEAR(s.forward, 1.0, 1e-12);
  in.time_s = 0.01;
  in.sensors = {900, 120, 120, 120, 120};  // line far left
  s = f.update(in);
  EXPECT_NEAR(s.error, 0.030, 1e-12);
  EXPECT_GT(s.turn, 0.5);
  EXPECT_LT(s.forward, 1.0);
  in.time_s = 0.02;
  in.sensors = {120, 120, 120, 120, 120};  // lost: last seen on the left
  s = f.update(in);
  EXPECT_FALSE(s.line_seen);
  EXPECT_GT(s.turn, 0.5);
  f.reset();
  in.sensors = {120, 120, 120, 120, 900};
  EXPECT_LT(f.update(in).turn, -0.5);
  in.sensors = {120, 120, 120, 120, 120};
  in.time_s = 0.03;
  EXPECT_LT(f.update(in).turn, -0.5);
}

TEST(SensorFollower, LostNearTheMiddleGoesStraightOn) {
  SensorLineFollower f;  // learned calibration
  LineInput in;
  in.sensors = {120, 130, 900, 125, 118};
  EXPECT_TRUE(f.update(in).line_seen);
  in.time_s = 0.01;
  in.sensors = {121, 119, 125, 122, 120};
  const Steer s = f.update(in);
  EXPECT_FALSE(s.line_seen);
  EXPECT_DOUBLE_EQ(s.turn, 0.0);
  EXPECT_GT(s.forward, 0.0);
}

}  // namespace
