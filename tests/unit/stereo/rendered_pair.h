// A stereo pair rendered by the simulator's two eyes (± baseline / 2, as the
// simulation renders them) of cylinders stood at given forward and left
// distances from the rig's centre, in a 6 m × 4 m room.
#pragma once

#include <vector>

#include "sim/arena_generator.h"
#include "sim/camera_renderer.h"

namespace robocop::stereo::testing {

struct Placed {
  double forward_m, left_m;
  sim::TargetKind kind = sim::TargetKind::Criminal;
};

struct RenderedPair {
  sim::Arena arena;
  robot::RobotDescription robot;
  cv::Mat left, right;
};

inline RenderedPair render_pair(const std::vector<Placed>& cylinders, std::uint64_t seed = 3) {
  sim::GeneratorOptions go;
  go.rooms = 1;
  go.room_width_m = 6.0;
  go.room_depth_m = 4.0;
  RenderedPair p{sim::generate_arena(seed, go), {}, {}, {}};
  p.arena.rooms.front().targets.clear();
  p.robot = sim::robot_as_run(p.arena);
  p.robot.camera.width_px = 640;
  p.robot.camera.height_px = 480;
  p.robot.camera.stereo = true;
  p.robot.camera.baseline_m = 0.06;
  const sim::World world(p.arena);
  const Vec2 eye = p.arena.rooms.front().origin_m + Vec2{0.3, 2.0};
  const sim::Pose pose{eye.x - p.robot.camera.forward_m, eye.y, 0.0};
  std::vector<sim::TargetInstance> targets;
  for (const Placed& c : cylinders) targets.push_back({eye + Vec2{c.forward_m, c.left_m}, c.kind, false, false});
  const double b = p.robot.camera.baseline_m;
  Rng rng(seed);
  sim::CameraRenderer(world, p.robot.camera, b / 2).render(pose, targets, rng, p.left);
  sim::CameraRenderer(world, p.robot.camera, -b / 2).render(pose, targets, rng, p.right);
  return p;
}

}  // namespace robocop::stereo::testing
