#include "sim/shooter.h"

#include <cmath>
#include <numbers>

namespace robocop::sim {

double draw_aim_error_rad(const robot::ShooterParams& gun, Rng& rng) {
  constexpr double kDegToRad = std::numbers::pi / 180.0;
  double z = rng.normal();
  while (std::fabs(z) > 3.0) z = rng.normal();
  return z * gun.dispersion_deg * kDegToRad;
}

ShotRecord fly_projectile(const World& world, const std::vector<TargetInstance>& targets,
                          const Pose& pose, double aim_error_rad, double time_s) {
  const robot::ShooterParams& gun = world.arena().robot.shooter;
  const Vec2 f = unit(pose.theta_rad);
  const Vec2 from = Vec2{pose.x_m, pose.y_m} + f * gun.muzzle_forward_m;
  const Vec2 d = unit(pose.theta_rad + aim_error_rad);
  double best_t = gun.range_m;
  int hit_target = -1;
  bool hit_wall = false;
  for (const WallSegment& w : world.walls()) {
    const Vec2 e = w.b - w.a;
    const double den = cross(d, e);
    if (std::fabs(den) < 1e-12) continue;
    const Vec2 a = w.a - from;
    const double t = cross(a, e) / den, s = cross(a, d) / den;
    if (t > 0 && s >= 0 && s <= 1 && t < best_t) {
      best_t = t;
      hit_wall = true;
    }
  }
  const double r = world.arena().target_diameter_m / 2;
  for (size_t i = 0; i < targets.size(); ++i) {
    if (targets[i].fallen) continue;
    const Vec2 c = targets[i].position_m - from;
    const double along = dot(c, d);
    const double perp2 = dot(c, c) - along * along;
    if (perp2 > r * r) continue;
    const double t = along - std::sqrt(r * r - perp2);
    if (t > 0 && t < best_t) {
      best_t = t;
      hit_target = static_cast<int>(i);
      hit_wall = false;
    }
  }
  ShotRecord rec;
  rec.time_s = time_s;
  rec.from_m = from;
  rec.to_m = from + d * best_t;
  rec.hit_target = hit_target;
  rec.hit_wall = hit_target < 0 && hit_wall;
  return rec;
}

}  // namespace robocop::sim
