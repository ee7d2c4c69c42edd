#include "sim/line_sensor_model.h"

#include <algorithm>
#include <cmath>

namespace robocop::sim {

Vec2 line_sensor_position(const robot::LineSensorParams& p, const Pose& pose, int index) {
  const Vec2 f = unit(pose.theta_rad), l{-f.y, f.x};
  return Vec2{pose.x_m, pose.y_m} + f * p.forward_m + l * ((2 - index) * p.spacing_m);
}

LineSensorReadings read_line_sensors(const World& world, const Pose& pose, Rng& rng) {
  const robot::LineSensorParams& p = world.arena().robot.line_sensors;
  const Materials& m = world.materials();
  const double span = m.line - m.floor;
  LineSensorReadings out{};
  for (int i = 0; i < kLineSensorCount; ++i) {
    const Vec2 c = line_sensor_position(p, pose, i);
    const double r = p.spot_radius_m;
    const double refl = (world.floor().reflectance(c.x, c.y) + world.floor().reflectance(c.x + r, c.y) +
                         world.floor().reflectance(c.x - r, c.y) + world.floor().reflectance(c.x, c.y + r) +
                         world.floor().reflectance(c.x, c.y - r)) / 5.0;
    const double frac = std::clamp((refl - m.floor) / span, 0.0, 1.0);
    const double reading = p.dark_reading + (p.white_reading - p.dark_reading) * frac + p.noise * rng.normal();
    out[static_cast<size_t>(i)] = static_cast<std::uint16_t>(std::clamp(std::lround(reading), 0L, 1023L));
  }
  return out;
}

}  // namespace robocop::sim
