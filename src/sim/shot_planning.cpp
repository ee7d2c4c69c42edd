#include "sim/shot_planning.h"

#include <algorithm>
#include <numbers>
#include <cmath>

namespace robocop::sim {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kHostageMargin_m = 0.04;
constexpr double kTargetMargin_m = 0.02;
constexpr double kWallClearance_m = 0.16;   // to turn in place: half-diagonal 0.141 m
constexpr double kPreferredRange_m = 1.6;
constexpr double kStopTolerance_m = 0.015;

double clearance_to_walls(const Room& room, Vec2 p) {
  return std::min({p.x - room.origin_m.x, room.origin_m.x + room.size_m.x - p.x,
                   p.y - room.origin_m.y, room.origin_m.y + room.size_m.y - p.y});
}
}  // namespace

bool line_of_fire_clear(const Arena& arena, const std::vector<FlatTarget>& targets, int target_index,
                        const std::vector<bool>& standing, Vec2 axle_m, double* distance_m) {
  const FlatTarget& aim = targets[static_cast<size_t>(target_index)];
  const robot::ShooterParams& gun = arena.robot.shooter;
  const double r = arena.target_diameter_m / 2;
  const double spread = std::tan(3.0 * gun.dispersion_deg * kPi / 180.0);
  const Vec2 to = aim.target.position_m - axle_m;
  const Vec2 u = to * (1.0 / norm(to));
  const Vec2 muzzle = axle_m + u * gun.muzzle_forward_m;
  const double d = dot(aim.target.position_m - muzzle, u);
  if (distance_m) *distance_m = d;
  if (d < 0.30 || d > gun.range_m - 0.4) return false;
  if (d * spread > 0.8 * r) return false;  // the whole cone must meet the criminal
  for (size_t k = 0; k < targets.size(); ++k) {
    if (static_cast<int>(k) == target_index || !standing[k]) continue;
    const Vec2 rel = targets[k].target.position_m - muzzle;
    const double along = dot(rel, u);
    if (along <= -r || along >= d) continue;
    const double perp = std::abs(cross(u, rel));
    const double margin = targets[k].target.kind == TargetKind::Hostage ? kHostageMargin_m : kTargetMargin_m;
    if (perp < r + std::max(along, 0.0) * spread + margin) return false;
  }
  return true;
}

std::optional<ShotPlan> plan_shot(const Arena& arena, const DenseLine& line,
                                  const std::vector<FlatTarget>& targets, int target_index,
                                  const std::vector<bool>& standing, double min_s_m) {
  const FlatTarget& aim = targets[static_cast<size_t>(target_index)];
  const Room& room = arena.rooms[static_cast<size_t>(aim.room)];
  std::optional<ShotPlan> best_far;
  for (size_t i = 0; i < line.points.size(); i += 2) {
    if (line.room[i] != aim.room || line.s_m[i] < min_s_m) continue;
    const Vec2 at = line.points[i];
    if (clearance_to_walls(room, at) < kWallClearance_m) continue;
    double d = 0;
    if (!line_of_fire_clear(arena, targets, target_index, standing, at, &d)) continue;
    // Robust: the robot stops within a centimetre or so of the point, so the
    // shot must also be clear from around it.
    const Vec2 tangent = line.points[std::min(i + 1, line.points.size() - 1)] - line.points[i > 0 ? i - 1 : 0];
    const Vec2 t_hat = tangent * (1.0 / std::max(norm(tangent), 1e-9)), n_hat{-t_hat.y, t_hat.x};
    bool robust = true;
    for (const Vec2 off : {t_hat, t_hat * -1.0, n_hat, n_hat * -1.0})
      robust = robust && line_of_fire_clear(arena, targets, target_index, standing, at + off * kStopTolerance_m);
    if (!robust) continue;
    const Vec2 to = aim.target.position_m - at;
    ShotPlan plan{i, line.s_m[i], at, std::atan2(to.y, to.x), d};
    if (d <= kPreferredRange_m) return plan;
    if (!best_far) best_far = plan;
  }
  return best_far;
}

}  // namespace robocop::sim
