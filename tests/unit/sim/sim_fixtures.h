// Small, fully known worlds for the simulator's unit tests.
#pragma once

#include "sim/arena_generator.h"
#include "sim/world.h"

namespace robocop::sim::testing {

// One generated 2.0 m x 1.5 m room (origin at its south-west corner), with its
// targets and patches removed and the noise switched off, so a test can place
// exactly what it needs. Doors and line come from the generator.
inline Arena empty_room() {
  GeneratorOptions o;
  o.rooms = 1;
  o.distractors = false;
  Arena a = generate_arena(11, o);
  a.rooms[0].targets.clear();
  a.rooms[0].patches.clear();
  a.lighting.read_noise_dn = 0.0;
  a.lighting.shot_noise_gain = 0.0;
  a.robot.line_sensors.noise = 0.0;
  return a;
}

inline Vec2 room_centre(const Arena& a) { return a.rooms[0].origin_m + a.rooms[0].size_m * 0.5; }

}  // namespace robocop::sim::testing

#include <functional>

#include "robot/controller.h"

namespace robocop::sim::testing {

// A controller whose answer is a function of the observation.
class ScriptedController final : public robot::Controller {
public:
  explicit ScriptedController(std::function<robot::Command(const robot::Observation&)> f)
      : f_(std::move(f)) {}
  robot::Command step(const robot::Observation& obs) override { return f_(obs); }
  std::string name() const override { return "scripted"; }

private:
  std::function<robot::Command(const robot::Observation&)> f_;
};

inline robot::Command wheels(double l, double r, bool fire = false) {
  robot::Command c;
  c.left = l;
  c.right = r;
  c.fire = fire;
  return c;
}

}  // namespace robocop::sim::testing
