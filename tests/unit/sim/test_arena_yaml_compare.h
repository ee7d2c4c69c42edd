// Field-by-field comparison of two Arenas for tests: returns the key path and
// both values of the first field that differs ("" when they are equal).
// Doubles are compared exactly (bit for bit up to -0 == 0): the YAML writer
// prints shortest round-trip forms, so a round trip must reproduce every value.
#pragma once

#include <sstream>
#include <string>

#include "sim/arena.h"

namespace robocop::sim::testing {

class ArenaDiff {
public:
  template <typename T>
  void field(const std::string& path, const T& a, const T& b) {
    if (!first_.empty() || a == b) return;
    std::ostringstream o;
    o.precision(17);
    o << path << ": " << a << " vs " << b;
    first_ = o.str();
  }
  void point(const std::string& path, Vec2 a, Vec2 b) {
    field(path + ".x", a.x, b.x);
    field(path + ".y", a.y, b.y);
  }
  void door(const std::string& p, const Door& a, const Door& b) {
    field(p + ".wall", static_cast<int>(a.wall), static_cast<int>(b.wall));
    field(p + ".offset_m", a.offset_m, b.offset_m);
    field(p + ".width_m", a.width_m, b.width_m);
  }
  const std::string& first() const { return first_; }

private:
  std::string first_;
};

inline std::string first_difference(const Arena& a, const Arena& b) {
  ArenaDiff d;
  d.field("name", a.name, b.name);
  d.field("seed", a.seed, b.seed);
  d.field("wall_height_m", a.wall_height_m, b.wall_height_m);
  d.field("line_width_m", a.line_width_m, b.line_width_m);
  d.field("line_corner_radius_m", a.line_corner_radius_m, b.line_corner_radius_m);
  d.field("target_diameter_m", a.target_diameter_m, b.target_diameter_m);
  d.field("target_height_m", a.target_height_m, b.target_height_m);
  d.field("door_frame_m", a.door_frame_m, b.door_frame_m);
  const Lighting &la = a.lighting, &lb = b.lighting;
  d.field("lighting.ambient", la.ambient, lb.ambient);
  d.field("lighting.headlight_intensity", la.headlight_intensity, lb.headlight_intensity);
  d.field("lighting.headlight_half_angle_deg", la.headlight_half_angle_deg, lb.headlight_half_angle_deg);
  d.field("lighting.read_noise_dn", la.read_noise_dn, lb.read_noise_dn);
  d.field("lighting.shot_noise_gain", la.shot_noise_gain, lb.shot_noise_gain);
  for (size_t i = 0; i < 3; ++i)
    d.field("lighting.colour_cast[" + std::to_string(i) + "]", la.colour_cast[i], lb.colour_cast[i]);
  d.field("lighting.vignetting", la.vignetting, lb.vignetting);
  const robot::CameraParams &ca = a.robot.camera, &cb = b.robot.camera;
  d.field("camera.width_px", ca.width_px, cb.width_px);
  d.field("camera.height_px", ca.height_px, cb.height_px);
  d.field("camera.hfov_deg", ca.hfov_deg, cb.hfov_deg);
  d.field("camera.height_m", ca.height_m, cb.height_m);
  d.field("camera.tilt_deg", ca.tilt_deg, cb.tilt_deg);
  d.field("camera.forward_m", ca.forward_m, cb.forward_m);
  d.field("camera.rate_hz", ca.rate_hz, cb.rate_hz);
  d.field("camera.stereo", ca.stereo, cb.stereo);
  d.field("camera.baseline_m", ca.baseline_m, cb.baseline_m);
  const robot::RobotDescription &ra = a.robot, &rb = b.robot;
  d.field("robot.wheel_radius_m", ra.wheel_radius_m, rb.wheel_radius_m);
  d.field("robot.wheel_separation_m", ra.wheel_separation_m, rb.wheel_separation_m);
  d.field("robot.max_wheel_speed_radps", ra.max_wheel_speed_radps, rb.max_wheel_speed_radps);
  d.field("robot.motor_time_constant_s", ra.motor_time_constant_s, rb.motor_time_constant_s);
  d.field("robot.slip_noise", ra.slip_noise, rb.slip_noise);
  d.field("robot.length_m", ra.length_m, rb.length_m);
  d.field("robot.width_m", ra.width_m, rb.width_m);
  d.field("robot.tackle_speed_mps", ra.tackle_speed_mps, rb.tackle_speed_mps);
  const robot::LineSensorParams &sa = ra.line_sensors, &sb = rb.line_sensors;
  d.field("robot.line_sensors.count", sa.count, sb.count);
  d.field("robot.line_sensors.spacing_m", sa.spacing_m, sb.spacing_m);
  d.field("robot.line_sensors.forward_m", sa.forward_m, sb.forward_m);
  d.field("robot.line_sensors.spot_radius_m", sa.spot_radius_m, sb.spot_radius_m);
  d.field("robot.line_sensors.noise", sa.noise, sb.noise);
  d.field("robot.line_sensors.white_reading", sa.white_reading, sb.white_reading);
  d.field("robot.line_sensors.dark_reading", sa.dark_reading, sb.dark_reading);
  const robot::ShooterParams &ga = ra.shooter, &gb = rb.shooter;
  d.field("robot.shooter.magazine", ga.magazine, gb.magazine);
  d.field("robot.shooter.range_m", ga.range_m, gb.range_m);
  d.field("robot.shooter.dispersion_deg", ga.dispersion_deg, gb.dispersion_deg);
  d.field("robot.shooter.cooldown_s", ga.cooldown_s, gb.cooldown_s);
  d.field("robot.shooter.muzzle_forward_m", ga.muzzle_forward_m, gb.muzzle_forward_m);
  d.field("robot.shooter.muzzle_height_m", ga.muzzle_height_m, gb.muzzle_height_m);
  const Rules &ua = a.rules, &ub = b.rules;
  d.field("rules.criminal_down", ua.criminal_down, ub.criminal_down);
  d.field("rules.hostage_safe", ua.hostage_safe, ub.hostage_safe);
  d.field("rules.hostage_harmed", ua.hostage_harmed, ub.hostage_harmed);
  d.field("rules.wall_collision", ua.wall_collision, ub.wall_collision);
  d.field("rules.per_second_left", ua.per_second_left, ub.per_second_left);
  d.field("rules.time_limit_s", ua.time_limit_s, ub.time_limit_s);
  d.field("rooms.size()", a.rooms.size(), b.rooms.size());
  for (size_t i = 0; i < a.rooms.size() && i < b.rooms.size(); ++i) {
    const Room &x = a.rooms[i], &y = b.rooms[i];
    const std::string p = "rooms[" + std::to_string(i) + "]";
    d.point(p + ".origin", x.origin_m, y.origin_m);
    d.point(p + ".size", x.size_m, y.size_m);
    d.door(p + ".entrance", x.entrance, y.entrance);
    d.door(p + ".exit", x.exit, y.exit);
    d.field(p + ".line.size()", x.line_m.size(), y.line_m.size());
    for (size_t k = 0; k < x.line_m.size() && k < y.line_m.size(); ++k)
      d.point(p + ".line[" + std::to_string(k) + "]", x.line_m[k], y.line_m[k]);
    d.field(p + ".targets.size()", x.targets.size(), y.targets.size());
    for (size_t k = 0; k < x.targets.size() && k < y.targets.size(); ++k) {
      const std::string t = p + ".targets[" + std::to_string(k) + "]";
      d.field(t + ".kind", static_cast<int>(x.targets[k].kind), static_cast<int>(y.targets[k].kind));
      d.point(t + ".at", x.targets[k].position_m, y.targets[k].position_m);
    }
    d.field(p + ".patches.size()", x.patches.size(), y.patches.size());
    for (size_t k = 0; k < x.patches.size() && k < y.patches.size(); ++k) {
      const std::string t = p + ".patches[" + std::to_string(k) + "]";
      const WallPatch &u = x.patches[k], &v = y.patches[k];
      d.field(t + ".kind", static_cast<int>(u.kind), static_cast<int>(v.kind));
      d.field(t + ".wall", static_cast<int>(u.wall), static_cast<int>(v.wall));
      d.field(t + ".offset_m", u.offset_m, v.offset_m);
      d.field(t + ".centre_z_m", u.centre_z_m, v.centre_z_m);
      d.field(t + ".width_m", u.width_m, v.width_m);
      d.field(t + ".height_m", u.height_m, v.height_m);
    }
  }
  return d.first();
}

}  // namespace robocop::sim::testing
