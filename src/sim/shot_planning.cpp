#include "sim/shot_planning.h"

#include <cmath>

namespace robocop::sim {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kHostageMargin_m = 0.04;
constexpr double kTargetMargin_m = 0.02;
constexpr double kWallClearance_m = 0.16;   // to turn in place: half-diagonal 0.141 m
constexpr double kPreferredRange_m = 1.6;

double clearance_to_walls(const Room& room, Vec2 p) {
  return std::min({p.x - room.origin_m.x, room.origin_m.x + room.size_m.x - p.x,
                   p.y - room.origin_m.y, room.origin_m.y + room.size_m.y - p.y});
}
}  // namespace

std::optional<ShotPlan> plan_shot(const Arena& arena, const DenseLine& line,
                                  const std::vector<FlatTarget>& targets, int target_index,
                                  const std::vector<bool>& standing) {
  const FlatTarget& aim = targets[static_cast<size_t>(target_index)];
  const Room& room = arena.rooms[static_cast<size_t>(aim.room)];
  const ShooterParams& gun = arena.robot.shooter;
  const double r = arena.target_diameter_m / 2;
  const double spread = std::tan(3.0 * gun.dispersion_deg * kPi / 180.0);
  std::optional<ShotPlan> best_far;
  for (size_t i = 0; i < line.points.size(); i += 2) {
    if (line.room[i] != aim.room) continue;
    const Vec2 at = line.points[i];
    if (clearance_to_walls(room, at) < kWallClearance_m) continue;
    const Vec2 to = aim.target.position_m - at;
    const Vec2 u = to * (1.0 / norm(to));
    const Vec2 muzzle = at + u * gun.muzzle_forward_m;
    const double d = dot(aim.target.position_m - muzzle, u);
    if (d < 0.30 || d > gun.range_m - 0.4) continue;
    if (d * spread > 0.8 * r) continue;  // the whole cone must meet the criminal
    bool clear = true;
    for (size_t k = 0; k < targets.size() && clear; ++k) {
      if (static_cast<int>(k) == target_index || !standing[k]) continue;
      const Vec2 rel = targets[k].target.position_m - muzzle;
      const double along = dot(rel, u);
      if (along <= -r || along >= d) continue;
      const double perp = std::abs(cross(u, rel));
      const double margin = targets[k].target.kind == TargetKind::Hostage ? kHostageMargin_m : kTargetMargin_m;
      if (perp < r + std::max(along, 0.0) * spread + margin) clear = false;
    }
    if (!clear) continue;
    ShotPlan plan{i, line.s_m[i], at, std::atan2(u.y, u.x), d};
    if (d <= kPreferredRange_m) return plan;
    if (!best_far) best_far = plan;
  }
  return best_far;
}

}  // namespace robocop::sim
