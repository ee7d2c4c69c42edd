// The five LED-LDR sensors: high over the line, low over the floor, ordered left to right.
#include <gtest/gtest.h>

#include "sim/line_sensor_model.h"
#include "sim_fixtures.h"

namespace robocop::sim {
namespace {

TEST(LineSensors, CentredOnTheLineTheMiddleSensorReadsWhite) {
  const Arena a = testing::empty_room();  // sensor noise off
  const World world(a);
  const DenseLine& line = world.line();
  const size_t i = line.points.size() / 2;
  const Vec2 p = line.points[i], q = line.points[i + 1];
  const double heading = std::atan2(q.y - p.y, q.x - p.x);
  // Put the sensor bar's centre on the line point.
  const Vec2 axle = p - unit(heading) * a.robot.line_sensors.forward_m;
  Rng rng(1);
  const LineSensorReadings r = read_line_sensors(world, {axle.x, axle.y, heading}, rng);
  EXPECT_NEAR(r[2], a.robot.line_sensors.white_reading, 40);
  // 2.5 cm line, 1.5 cm spacing: the outer sensors (3 cm off) see floor.
  EXPECT_NEAR(r[0], a.robot.line_sensors.dark_reading, 5);
  EXPECT_NEAR(r[4], a.robot.line_sensors.dark_reading, 5);
  // Shift the robot 1.5 cm to its right: the line moves under sensor 1 (left of centre).
  const Vec2 right{std::sin(heading), -std::cos(heading)};
  const Vec2 shifted = axle + right * 0.015;
  const LineSensorReadings s = read_line_sensors(world, {shifted.x, shifted.y, heading}, rng);
  EXPECT_GT(s[1], 700);
  EXPECT_LT(s[3], 200);
}

TEST(LineSensors, NoiseHasTheConfiguredSigmaAndReadingsStayIn10Bits) {
  Arena a = testing::empty_room();
  a.robot.line_sensors.noise = 12.0;
  const World world(a);
  const Vec2 c = testing::room_centre(a) + Vec2{0.0, 0.5};  // off the line
  Rng rng(2);
  double sum = 0, sum2 = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const auto r = read_line_sensors(world, {c.x, c.y, 0.0}, rng);
    for (auto v : r) ASSERT_LE(v, 1023);
    sum += r[0];
    sum2 += r[0] * static_cast<double>(r[0]);
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, a.robot.line_sensors.dark_reading, 1.0);
  EXPECT_NEAR(sd, 12.0, 0.8);
}

}  // namespace
}  // namespace robocop::sim
