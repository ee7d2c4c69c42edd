// A stereo pair rendered by the simulator's two eyes (± baseline / 2, as the
// simulation renders them) of cylinders stood at given forward and left
// distances from the rig's centre, in a 6 m × 4 m room.
#pragma once

#include <cmath>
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

// `verge_rad`: the right eye turned by this towards the left one's axis (to
// the left, about the vertical), its optical centre kept where it was;
// `tilt_deg` the cameras' pitch.
inline RenderedPair render_pair(const std::vector<Placed>& cylinders, std::uint64_t seed = 3, double verge_rad = 0.0,
                                double tilt_deg = 15.0) {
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
  p.robot.camera.tilt_deg = tilt_deg;
  const sim::World world(p.arena);
  const Vec2 eye = p.arena.rooms.front().origin_m + Vec2{0.3, 2.0};
  const sim::Pose pose{eye.x - p.robot.camera.forward_m, eye.y, 0.0};
  std::vector<sim::TargetInstance> targets;
  for (const Placed& c : cylinders) targets.push_back({eye + Vec2{c.forward_m, c.left_m}, c.kind, false, false});
  const double b = p.robot.camera.baseline_m;
  Rng rng(seed);
  sim::CameraRenderer(world, p.robot.camera, b / 2).render(pose, targets, rng, p.left);
  // The right eye's pose turned by the verge about the point that puts its eye where it was.
  const double th = pose.theta_rad + verge_rad;
  const Vec2 right_eye = eye + Vec2{0.0, -b / 2};
  const Vec2 f{std::cos(th), std::sin(th)}, l{-f.y, f.x};
  const Vec2 origin = right_eye - f * p.robot.camera.forward_m - l * (-b / 2);
  sim::CameraRenderer(world, p.robot.camera, -b / 2).render({origin.x, origin.y, th}, targets, rng, p.right);
  return p;
}

}  // namespace robocop::stereo::testing
