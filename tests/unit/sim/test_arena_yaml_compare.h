// Field-by-field comparison of two Arenas for tests, walking the schema tables: returns the key path and
// both values of the first field that differs ("" when they are equal).
// Doubles are compared exactly (bit for bit up to -0 == 0): the YAML writer
// prints shortest round-trip forms, so a round trip must reproduce every value.
#pragma once

#include <sstream>
#include <string>

#include "config/robot_schema.h"
#include "sim/arena.h"
#include "sim/arena_schema.h"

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
    section(p, a, b, door_fields());
  }
  // Every field of a schema table (config/schema.h), values as the writer prints them.
  template <class S>
  void section(const std::string& path, const S& a, const S& b, std::span<const config::Field<S>> fields) {
    for (const config::Field<S>& f : fields)
      if (first_.empty() && !config::field_equal(a, b, f))
        first_ = path + "." + f.key + ": " + config::field_value(a, f) + " vs " + config::field_value(b, f);
  }
  const std::string& first() const { return first_; }

private:
  std::string first_;
};

inline std::string first_difference(const Arena& a, const Arena& b) {
  ArenaDiff d;
  d.field("name", a.name, b.name);
  d.field("seed", a.seed, b.seed);
  d.field("robot_file", a.robot_file, b.robot_file);
  d.section("geometry", a, b, geometry_fields());
  d.section("lighting", a.lighting, b.lighting, lighting_fields());
  d.section("camera", a.robot.camera, b.robot.camera, config::camera_fields());
  d.section("robot", a.robot, b.robot, config::robot_body_fields());
  d.section("robot.line_sensors", a.robot.line_sensors, b.robot.line_sensors, config::line_sensor_fields());
  d.section("robot.shooter", a.robot.shooter, b.robot.shooter, config::shooter_fields());
  d.section("rules", a.rules, b.rules, rules_fields());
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
      d.section(t, u, v, patch_fields());
    }
  }
  return d.first();
}

}  // namespace robocop::sim::testing
