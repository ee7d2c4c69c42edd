#include "sim/arena_generator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/rng.h"
#include "sim/arena_geometry.h"
#include "sim/shot_planning.h"

namespace robocop::sim {

namespace {

constexpr double kDoorLeg_m = 0.30;        // straight line leg through each door
constexpr double kLineWallMargin_m = 0.22; // waypoints keep this far from walls
constexpr double kTargetWallMargin_m = 0.10;
constexpr int kMaxAttempts = 400;

double side_length(const Room& room, WallSide side) {
  return (side == WallSide::South || side == WallSide::North) ? room.size_m.x : room.size_m.y;
}

// A door offset that leaves the opening, its frames and a margin on the wall.
double random_door_offset(Rng& rng, const Room& room, WallSide side, double door_w, double frame) {
  const double len = side_length(room, side);
  const double lo = door_w / 2 + frame + 0.25;
  return rng.uniform(lo, len - lo);
}

bool inside_with_margin(const Room& room, Vec2 p, double margin) {
  return p.x >= room.origin_m.x + margin && p.x <= room.origin_m.x + room.size_m.x - margin &&
         p.y >= room.origin_m.y + margin && p.y <= room.origin_m.y + room.size_m.y - margin;
}

// The rounded line of one room, or empty if its corners do not fit.
std::vector<Vec2> try_round(const std::vector<Vec2>& control, double radius) {
  try {
    return round_and_sample(control, radius, kLineStep_m);
  } catch (const std::invalid_argument&) {
    return {};
  }
}

// The line must keep clear of itself: points far apart along it stay apart in space.
bool keeps_clear_of_itself(const std::vector<Vec2>& dense) {
  constexpr double kApartAlong_m = 0.7, kMinGap_m = 0.40;
  const auto along_steps = static_cast<size_t>(kApartAlong_m / kLineStep_m);
  for (size_t i = 0; i < dense.size(); i += 4)
    for (size_t j = i + along_steps; j < dense.size(); j += 4)
      if (norm(dense[i] - dense[j]) < kMinGap_m) return false;
  return true;
}

bool dense_inside(const Room& room, const std::vector<Vec2>& dense, double leg) {
  // Points beyond the door legs keep a margin from the walls.
  double s = 0.0;
  double total = 0.0;
  for (size_t i = 1; i < dense.size(); ++i) total += norm(dense[i] - dense[i - 1]);
  for (size_t i = 0; i < dense.size(); ++i) {
    if (i > 0) s += norm(dense[i] - dense[i - 1]);
    if (s < leg * 0.9 || s > total - leg * 0.9) continue;
    if (!inside_with_margin(room, dense[i], 0.17)) return false;
  }
  return true;
}

std::vector<Vec2> make_room_line(Rng& rng, const Room& room, double corner_radius) {
  const Vec2 entry = door_centre(room, room.entrance);
  const Vec2 exit = door_centre(room, room.exit);
  const Vec2 entry_in = entry + inward_normal(room.entrance.wall) * kDoorLeg_m;
  const Vec2 exit_in = exit + inward_normal(room.exit.wall) * kDoorLeg_m;
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    std::vector<Vec2> control{entry, entry_in};
    const int waypoints = rng.uniform_int(1, 2);
    for (int w = 0; w < waypoints; ++w) {
      control.push_back({rng.uniform(room.origin_m.x + kLineWallMargin_m,
                                     room.origin_m.x + room.size_m.x - kLineWallMargin_m),
                         rng.uniform(room.origin_m.y + kLineWallMargin_m,
                                     room.origin_m.y + room.size_m.y - kLineWallMargin_m)});
    }
    control.push_back(exit_in);
    control.push_back(exit);
    if (max_corner_turn_deg(control) < 62.0) continue;
    const std::vector<Vec2> dense = try_round(control, corner_radius);
    if (dense.empty()) continue;
    if (!dense_inside(room, dense, kDoorLeg_m)) continue;
    if (!keeps_clear_of_itself(dense)) continue;
    return control;
  }
  throw std::runtime_error("generator: no valid line found for a room");
}

Vec2 random_point_in(Rng& rng, const Room& room, double margin) {
  return {rng.uniform(room.origin_m.x + margin, room.origin_m.x + room.size_m.x - margin),
          rng.uniform(room.origin_m.y + margin, room.origin_m.y + room.size_m.y - margin)};
}

bool target_fits(const Arena& arena, const Room& room, const DenseLine& line, Vec2 p) {
  const double r = arena.target_diameter_m / 2;
  if (!inside_with_margin(room, p, r + kTargetWallMargin_m)) return false;
  if (distance_to_line(line, p) < 0.20 + r + 0.03) return false;
  for (const Target& t : room.targets)
    if (norm(t.position_m - p) < arena.target_diameter_m + 0.02) return false;
  return true;
}

// Places one target; some are set just behind another as seen from the line,
// partly hidden by it.
bool place_target(Rng& rng, Arena& arena, int room_index, const DenseLine& line, TargetKind kind) {
  Room& room = arena.rooms[static_cast<size_t>(room_index)];
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    Vec2 p;
    if (!room.targets.empty() && rng.chance(0.35)) {
      const Target& front = room.targets[static_cast<size_t>(rng.uniform_int(0, static_cast<int>(room.targets.size()) - 1))];
      // A line point of this room to look from.
      std::vector<size_t> candidates;
      for (size_t i = 0; i < line.points.size(); i += 10)
        if (line.room[i] == room_index) candidates.push_back(i);
      if (candidates.empty()) continue;
      const Vec2 eye = line.points[candidates[static_cast<size_t>(rng.uniform_int(0, static_cast<int>(candidates.size()) - 1))]];
      const Vec2 away = front.position_m - eye;
      if (norm(away) < 0.2) continue;
      const Vec2 dir = away * (1.0 / norm(away));
      const Vec2 side{-dir.y, dir.x};
      p = front.position_m + dir * rng.uniform(0.18, 0.35) +
          side * (rng.uniform(0.04, 0.08) * (rng.chance(0.5) ? 1 : -1));
    } else {
      // Within reach of the line: not more than ~1 m from it.
      p = random_point_in(rng, room, arena.target_diameter_m / 2 + kTargetWallMargin_m);
      if (distance_to_line(line, p) > 1.0) continue;
    }
    if (!target_fits(arena, room, line, p)) continue;
    room.targets.push_back({kind, p});
    return true;
  }
  return false;
}

WallPatch random_patch(Rng& rng, const Arena& arena, const Room& room, PatchKind kind) {
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    WallPatch patch;
    patch.kind = kind;
    const WallSide sides[] = {WallSide::West, WallSide::East, WallSide::South, WallSide::North};
    patch.wall = sides[rng.uniform_int(0, 3)];
    if (kind == PatchKind::RedLight) {
      patch.width_m = patch.height_m = 0.04;
      patch.centre_z_m = rng.uniform(0.12, 0.24);
    } else {
      patch.width_m = rng.uniform(0.08, 0.16);
      patch.height_m = rng.uniform(0.06, 0.14);
      patch.centre_z_m = rng.uniform(patch.height_m / 2 + 0.02, arena.wall_height_m - patch.height_m / 2 - 0.02);
    }
    const double len = side_length(room, patch.wall);
    patch.offset_m = rng.uniform(patch.width_m / 2 + 0.05, len - patch.width_m / 2 - 0.05);
    bool clear = true;
    for (const Door* d : {&room.entrance, &room.exit}) {
      if (d->wall != patch.wall) continue;
      const double keep = d->width_m / 2 + arena.door_frame_m + patch.width_m / 2 + 0.05;
      if (std::abs(d->offset_m - patch.offset_m) < keep) clear = false;
    }
    if (clear) return patch;
  }
  throw std::runtime_error("generator: no place for a wall patch");
}

}  // namespace

Arena generate_arena(std::uint64_t seed, const GeneratorOptions& options) {
  if (options.rooms < 1 || options.rooms > 8)
    throw std::invalid_argument("rooms must be 1..8, got " + std::to_string(options.rooms));
  Rng rng(seed);
  Arena arena;
  arena.name = "generated-" + std::to_string(seed);
  arena.seed = seed;
  arena.lighting.ambient = options.ambient;
  const double door_w = arena.robot.width_m + 0.25;

  // Rooms: a chain that goes east, sometimes north; it never comes back, so
  // rooms cannot overlap.
  Vec2 origin{0.0, 0.0};
  Door entrance{WallSide::West, 0.0, door_w};
  for (int r = 0; r < options.rooms; ++r) {
    Room room;
    room.origin_m = origin;
    room.size_m = {options.room_width_m, options.room_depth_m};
    entrance.offset_m = entrance.offset_m > 0.0 ? entrance.offset_m
                                                 : random_door_offset(rng, room, entrance.wall, door_w, arena.door_frame_m);
    room.entrance = entrance;
    const bool last = r + 1 == options.rooms;
    const bool north = !last && options.allow_turns && entrance.wall != WallSide::North && rng.chance(0.3);
    room.exit.wall = north ? WallSide::North : WallSide::East;
    room.exit.width_m = door_w;
    room.exit.offset_m = random_door_offset(rng, room, room.exit.wall, door_w, arena.door_frame_m);
    arena.rooms.push_back(room);
    // The next room shares this exit as its entrance.
    if (north) {
      origin = {origin.x, origin.y + room.size_m.y};
      entrance = {WallSide::South, room.exit.offset_m, door_w};
    } else {
      origin = {origin.x + room.size_m.x, origin.y};
      entrance = {WallSide::West, room.exit.offset_m, door_w};
    }
  }

  for (Room& room : arena.rooms) room.line_m = make_room_line(rng, room, arena.line_corner_radius_m);
  const DenseLine line = build_dense_line(arena);

  // Targets: criminals must each be shootable from the line (shot_planning.h);
  // a room whose layout fails that is drawn again.
  for (int r = 0; r < options.rooms; ++r) {
    bool ok = false;
    for (int attempt = 0; attempt < 60 && !ok; ++attempt) {
      Room& room = arena.rooms[static_cast<size_t>(r)];
      room.targets.clear();
      const int criminals = rng.uniform_int(1, 4);
      const int hostages = rng.uniform_int(1, 4);
      ok = true;
      // Interleave kinds so hostages can stand in front of criminals and behind them.
      std::vector<TargetKind> kinds;
      for (int i = 0; i < criminals; ++i) kinds.push_back(TargetKind::Criminal);
      for (int i = 0; i < hostages; ++i) kinds.push_back(TargetKind::Hostage);
      for (size_t i = kinds.size(); i > 1; --i)
        std::swap(kinds[i - 1], kinds[static_cast<size_t>(rng.uniform_int(0, static_cast<int>(i) - 1))]);
      for (TargetKind kind : kinds) ok = ok && place_target(rng, arena, r, line, kind);
      if (!ok) continue;
      const std::vector<FlatTarget> flat = flat_targets(arena);
      for (size_t i = 0; i < flat.size() && ok; ++i) {
        if (flat[i].room != r || flat[i].target.kind != TargetKind::Criminal) continue;
        ok = plan_shot(arena, line, flat, static_cast<int>(i), std::vector<bool>(flat.size(), true)).has_value();
      }
    }
    if (!ok) throw std::runtime_error("generator: no solvable target layout for room " + std::to_string(r));
  }

  if (options.distractors) {
    for (Room& room : arena.rooms) {
      if (rng.chance(0.7)) room.patches.push_back(random_patch(rng, arena, room, PatchKind::RedPatch));
      if (rng.chance(0.7)) room.patches.push_back(random_patch(rng, arena, room, PatchKind::GreenPatch));
    }
    Room& lit = arena.rooms[static_cast<size_t>(rng.uniform_int(0, options.rooms - 1))];
    lit.patches.push_back(random_patch(rng, arena, lit, PatchKind::RedLight));
  }
  apply_variety(arena, options.variety, seed);
  return arena;
}

}  // namespace robocop::sim
