#include "sim/arena_geometry.h"

#include <algorithm>
#include <numbers>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace robocop::sim {

namespace {
constexpr double kPi = std::numbers::pi;

double side_length(const Room& room, WallSide side) {
  return (side == WallSide::South || side == WallSide::North) ? room.size_m.x : room.size_m.y;
}
}  // namespace

SideExtent side_extent(const Room& room, WallSide side) {
  const Vec2 o = room.origin_m;
  const Vec2 s = room.size_m;
  switch (side) {
    case WallSide::West: return {o, {o.x, o.y + s.y}};
    case WallSide::East: return {{o.x + s.x, o.y}, {o.x + s.x, o.y + s.y}};
    case WallSide::South: return {o, {o.x + s.x, o.y}};
    case WallSide::North: return {{o.x, o.y + s.y}, {o.x + s.x, o.y + s.y}};
  }
  return {o, o};
}

Vec2 point_on_side(const Room& room, WallSide side, double offset_m) {
  const SideExtent e = side_extent(room, side);
  const Vec2 dir = e.end - e.start;
  return e.start + dir * (offset_m / norm(dir));
}

Vec2 inward_normal(WallSide side) {
  switch (side) {
    case WallSide::West: return {1, 0};
    case WallSide::East: return {-1, 0};
    case WallSide::South: return {0, 1};
    case WallSide::North: return {0, -1};
  }
  return {0, 0};
}

Vec2 door_centre(const Room& room, const Door& door) {
  return point_on_side(room, door.wall, door.offset_m);
}

std::vector<WallSegment> build_walls(const Arena& arena) {
  std::vector<WallSegment> walls;
  const double frame = arena.door_frame_m;
  for (int r = 0; r < static_cast<int>(arena.rooms.size()); ++r) {
    const Room& room = arena.rooms[static_cast<size_t>(r)];
    for (WallSide side : {WallSide::West, WallSide::East, WallSide::South, WallSide::North}) {
      const double len = side_length(room, side);
      // Pieces along the side as [from, to, material], openings left out.
      struct Piece { double from, to; WallMaterial material; };
      std::vector<std::pair<double, double>> openings;
      for (const Door* d : {&room.entrance, &room.exit}) {
        if (d->wall == side) openings.emplace_back(d->offset_m - d->width_m / 2, d->offset_m + d->width_m / 2);
      }
      std::sort(openings.begin(), openings.end());
      std::vector<Piece> pieces;
      double cursor = 0.0;
      for (const auto& [lo, hi] : openings) {
        const double frame_lo = std::max(cursor, lo - frame);
        if (frame_lo > cursor) pieces.push_back({cursor, frame_lo, WallMaterial::Wall});
        if (lo > frame_lo) pieces.push_back({frame_lo, lo, WallMaterial::DoorFrame});
        cursor = std::max(cursor, hi);
        const double frame_hi = std::min(len, hi + frame);
        if (frame_hi > cursor) pieces.push_back({cursor, frame_hi, WallMaterial::DoorFrame});
        cursor = std::max(cursor, frame_hi);
      }
      if (len > cursor) pieces.push_back({cursor, len, WallMaterial::Wall});
      for (const Piece& p : pieces) {
        if (p.to - p.from <= 1e-9) continue;
        walls.push_back({point_on_side(room, side, p.from), point_on_side(room, side, p.to),
                         p.material, r, side, p.from});
      }
    }
  }
  return walls;
}

std::vector<Vec2> round_and_sample(const std::vector<Vec2>& polyline, double radius_m,
                                   double step_m) {
  if (polyline.size() < 2) throw std::invalid_argument("a line needs at least 2 points");
  const size_t n = polyline.size();
  // Tangent length at each vertex (0 at the ends and where the legs are collinear).
  std::vector<double> tangent(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    const Vec2 d1 = polyline[i] - polyline[i - 1];
    const Vec2 d2 = polyline[i + 1] - polyline[i];
    if (norm(d1) <= 0.0 || norm(d2) <= 0.0)
      throw std::invalid_argument("line point " + std::to_string(i) + " repeats its neighbour");
    const double turn = std::abs(std::atan2(cross(d1, d2), dot(d1, d2)));
    if (turn > kPi - 1e-6)
      throw std::invalid_argument("line reverses on itself at point " + std::to_string(i));
    tangent[i] = radius_m * std::tan(turn / 2);
  }
  for (size_t i = 0; i + 1 < n; ++i) {
    const double leg = norm(polyline[i + 1] - polyline[i]);
    if (tangent[i] + tangent[i + 1] > leg + 1e-9)
      throw std::invalid_argument("line leg " + std::to_string(i) + "-" + std::to_string(i + 1) +
                                  " (" + std::to_string(leg) +
                                  " m) is too short for its rounded corners");
  }
  std::vector<Vec2> out;
  auto emit_straight = [&](Vec2 a, Vec2 b) {
    const double len = norm(b - a);
    const int steps = std::max(1, static_cast<int>(std::ceil(len / step_m)));
    for (int k = out.empty() ? 0 : 1; k <= steps; ++k) out.push_back(a + (b - a) * (k / static_cast<double>(steps)));
  };
  Vec2 cursor = polyline[0];
  for (size_t i = 1; i < n; ++i) {
    const Vec2 d_in = (polyline[i] - polyline[i - 1]) * (1.0 / norm(polyline[i] - polyline[i - 1]));
    if (i + 1 == n || tangent[i] <= 0.0) {
      emit_straight(cursor, polyline[i]);
      cursor = polyline[i];
      continue;
    }
    const Vec2 d_out = (polyline[i + 1] - polyline[i]) * (1.0 / norm(polyline[i + 1] - polyline[i]));
    const Vec2 entry = polyline[i] - d_in * tangent[i];
    const Vec2 exit = polyline[i] + d_out * tangent[i];
    emit_straight(cursor, entry);
    const double side = cross(d_in, d_out) > 0 ? 1.0 : -1.0;  // +1: turning left
    const Vec2 centre = entry + Vec2{-d_in.y, d_in.x} * (side * radius_m);
    const double a0 = std::atan2(entry.y - centre.y, entry.x - centre.x);
    const double sweep = side * std::abs(std::atan2(cross(d_in, d_out), dot(d_in, d_out)));
    const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(sweep) * radius_m / step_m)));
    for (int k = 1; k <= steps; ++k) {
      const double a = a0 + sweep * (k / static_cast<double>(steps));
      out.push_back(centre + Vec2{std::cos(a), std::sin(a)} * radius_m);
    }
    cursor = exit;
  }
  return out;
}

DenseLine build_dense_line(const Arena& arena) {
  std::vector<Vec2> control;
  for (const Room& room : arena.rooms) {
    for (const Vec2& p : room.line_m) {
      if (!control.empty() && norm(control.back() - p) < 1e-9) continue;
      control.push_back(p);
    }
  }
  DenseLine line;
  if (control.size() < 2) return line;
  line.points = round_and_sample(control, arena.line_corner_radius_m, kLineStep_m);
  line.s_m.resize(line.points.size());
  line.room.resize(line.points.size());
  double s = 0.0;
  int last_room = 0;
  for (size_t i = 0; i < line.points.size(); ++i) {
    if (i > 0) s += norm(line.points[i] - line.points[i - 1]);
    line.s_m[i] = s;
    const auto r = room_containing(arena, line.points[i]);
    if (r && *r >= last_room) last_room = *r;
    line.room[i] = last_room;
  }
  return line;
}

double max_corner_turn_deg(const std::vector<Vec2>& polyline) {
  double best = 0.0;
  for (size_t i = 1; i + 1 < polyline.size(); ++i) {
    const Vec2 d1 = polyline[i] - polyline[i - 1];
    const Vec2 d2 = polyline[i + 1] - polyline[i];
    best = std::max(best, std::abs(std::atan2(cross(d1, d2), dot(d1, d2))) * 180.0 / kPi);
  }
  return best;
}

double distance_to_line(const DenseLine& line, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < line.points.size(); ++i)
    best = std::min(best, distance_to_segment(p, line.points[i], line.points[i + 1]));
  return best;
}

Pose start_pose(const Arena& arena, const DenseLine& line) {
  (void)arena;
  if (line.points.size() < 2) return {};
  constexpr double kStartInside_m = 0.12;
  size_t i = 0;
  while (i + 2 < line.points.size() && line.s_m[i] < kStartInside_m) ++i;
  const Vec2 d = line.points[i + 1] - line.points[i];
  return {line.points[i].x, line.points[i].y, std::atan2(d.y, d.x)};
}

std::optional<int> room_containing(const Arena& arena, Vec2 p) {
  for (int r = 0; r < static_cast<int>(arena.rooms.size()); ++r) {
    const Room& room = arena.rooms[static_cast<size_t>(r)];
    if (p.x >= room.origin_m.x - 1e-9 && p.x <= room.origin_m.x + room.size_m.x + 1e-9 &&
        p.y >= room.origin_m.y - 1e-9 && p.y <= room.origin_m.y + room.size_m.y + 1e-9)
      return r;
  }
  return std::nullopt;
}

}  // namespace robocop::sim
