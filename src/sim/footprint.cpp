#include "sim/footprint.h"

#include <algorithm>
#include <cmath>

namespace robocop::sim {

namespace {
// Point in the footprint's own frame (x along heading, y to the left).
Vec2 to_local(const Footprint& fp, Vec2 p) {
  const Vec2 d = p - fp.centre;
  const double c = std::cos(fp.theta_rad), s = std::sin(fp.theta_rad);
  return {c * d.x + s * d.y, -s * d.x + c * d.y};
}
}  // namespace

Footprint footprint_at(const robot::RobotDescription& robot, const Pose& pose) {
  return {{pose.x_m, pose.y_m}, pose.theta_rad, robot.length_m / 2, robot.width_m / 2};
}

bool touches_segment(const Footprint& fp, Vec2 a_world, Vec2 b_world) {
  // Liang–Barsky clip of the segment against the axis-aligned box in local frame.
  const Vec2 a = to_local(fp, a_world), b = to_local(fp, b_world);
  const Vec2 d = b - a;
  double t0 = 0.0, t1 = 1.0;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x + fp.half_length_m, fp.half_length_m - a.x, a.y + fp.half_width_m,
                       fp.half_width_m - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0.0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
      if (t0 > t1) return false;
    }
  }
  return true;
}

bool touches_circle(const Footprint& fp, Vec2 c_world, double r) {
  const Vec2 c = to_local(fp, c_world);
  const double dx = std::max(std::fabs(c.x) - fp.half_length_m, 0.0);
  const double dy = std::max(std::fabs(c.y) - fp.half_width_m, 0.0);
  return dx * dx + dy * dy <= r * r;
}

int first_wall_touched(const Footprint& fp, const std::vector<WallSegment>& walls) {
  const double reach = std::hypot(fp.half_length_m, fp.half_width_m);
  for (size_t i = 0; i < walls.size(); ++i) {
    if (distance_to_segment(fp.centre, walls[i].a, walls[i].b) > reach) continue;
    if (touches_segment(fp, walls[i].a, walls[i].b)) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace robocop::sim
