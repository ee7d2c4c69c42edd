#include "sim/arena_validate.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/errors.h"
#include "config/robot_schema.h"
#include "sim/arena_geometry.h"
#include "sim/arena_schema.h"

namespace robocop::sim {

namespace {

// Bounds that keep a file's numbers physical and its derived geometry small
// (docs/arena.md lists them with the other rules).
constexpr int kMaxRooms = 8;
constexpr double kMaxRoomSize_m = 10.0;
constexpr double kMaxCoordinate_m = 1000.0;
constexpr size_t kMaxLinePoints = 64;
constexpr size_t kMaxPatches = 16;
constexpr int kMaxTargetsOfAKind = 4;

using config::num9;

std::string num(double v) { return num9(v); }
std::string pt(Vec2 p) { return config::point9(p); }
std::string idx(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

using Issue = std::optional<ArenaIssue>;

Issue issue(std::string path, std::string message) {
  return ArenaIssue{std::move(path), std::move(message)};
}

// A range check on one number, worded as the schema's (config/schema.h).
Issue in_range(const std::string& path, double v, const config::Range& range, const char* unit,
               const char* note = "") {
  if (range.contains(v)) return std::nullopt;
  return issue(path, config::range_message(v, range, false, unit, "") + note);
}

#define ROBOCOP_CHECK(expr)            \
  do {                                 \
    if (Issue found_ = (expr)) return found_; \
  } while (false)

double side_length(const Room& room, WallSide side) {
  return (side == WallSide::South || side == WallSide::North) ? room.size_m.x : room.size_m.y;
}

WallSide opposite(WallSide s) {
  switch (s) {
    case WallSide::West: return WallSide::East;
    case WallSide::East: return WallSide::West;
    case WallSide::South: return WallSide::North;
    case WallSide::North: return WallSide::South;
  }
  return s;
}

// Coordinate of a side's wall line: x for west/east, y for south/north.
double wall_line(const Room& room, WallSide side) {
  switch (side) {
    case WallSide::West: return room.origin_m.x;
    case WallSide::East: return room.origin_m.x + room.size_m.x;
    case WallSide::South: return room.origin_m.y;
    case WallSide::North: return room.origin_m.y + room.size_m.y;
  }
  return 0.0;
}

Issue check_door(const Arena& a, const Room& room, const Door& d, const std::string& path) {
  ROBOCOP_CHECK(config::check_fields(path, d, door_fields()));
  const double need = a.robot.width_m + kDoorExtraWidth_m;
  if (d.width_m < need)
    return issue(path + ".width_m", "the door is " + num(d.width_m) +
                                        " m wide, expected at least robot.width_m + " +
                                        num(kDoorExtraWidth_m) + " = " + num(need) + " m");
  const double len = side_length(room, d.wall);
  const double half = d.width_m / 2 + a.door_frame_m;
  if (d.offset_m - half < 0.0 || d.offset_m + half > len)
    return issue(path + ".offset_m",
                 "the opening with its frames spans " + num(d.offset_m - half) + " .. " +
                     num(d.offset_m + half) + " m along the " + to_string(d.wall) +
                     " wall, expected it inside the wall (0 .. " + num(len) + " m)");
  return std::nullopt;
}

// Consecutive rooms share a door: room i's exit is room i+1's entrance.
Issue check_join(const Room& prev, const Room& next, size_t i) {
  const std::string path = "rooms[" + std::to_string(i) + "].entrance";
  const std::string prev_exit = "rooms[" + std::to_string(i - 1) + "].exit";
  if (next.entrance.wall != opposite(prev.exit.wall))
    return issue(path + ".wall", std::string("got ") + to_string(next.entrance.wall) + ", expected " +
                                     to_string(opposite(prev.exit.wall)) + " (facing " + prev_exit +
                                     " on the " + to_string(prev.exit.wall) + " wall)");
  const double a = wall_line(prev, prev.exit.wall);
  const double b = wall_line(next, next.entrance.wall);
  if (std::abs(a - b) > kWallMatchTol_m)
    return issue(path + ".wall", std::string("the ") + to_string(next.entrance.wall) + " wall is at " + num(b) +
                                     " m, expected it on the wall line of " + prev_exit + " at " + num(a) +
                                     " m (within " + num(kWallMatchTol_m) + " m)");
  if (std::abs(prev.exit.width_m - next.entrance.width_m) > kWallMatchTol_m)
    return issue(path + ".width_m", "got " + num(next.entrance.width_m) + ", expected the width of " +
                                        prev_exit + " (" + num(prev.exit.width_m) + " m)");
  const Vec2 ca = door_centre(prev, prev.exit);
  const Vec2 cb = door_centre(next, next.entrance);
  if (norm(ca - cb) > kDoorCentreTol_m)
    return issue(path + ".offset_m", "the door centre is at " + pt(cb) + ", expected the centre of " +
                                         prev_exit + " at " + pt(ca) + " (within " +
                                         num(kDoorCentreTol_m) + " m)");
  return std::nullopt;
}

bool inside(const Room& room, Vec2 p, double margin) {
  constexpr double kEps = 1e-9;
  return p.x >= room.origin_m.x + margin - kEps && p.x <= room.origin_m.x + room.size_m.x - margin + kEps &&
         p.y >= room.origin_m.y + margin - kEps && p.y <= room.origin_m.y + room.size_m.y - margin + kEps;
}

// Is p (within `reach` of `side`) inside one of the room's door openings on that side?
bool in_door_opening(const Room& room, WallSide side, Vec2 p) {
  const SideExtent e = side_extent(room, side);
  const bool horizontal = side == WallSide::South || side == WallSide::North;
  const double along = horizontal ? p.x - e.start.x : p.y - e.start.y;
  for (const Door* d : {&room.entrance, &room.exit})
    if (d->wall == side && along >= d->offset_m - d->width_m / 2 && along <= d->offset_m + d->width_m / 2)
      return true;
  return false;
}

Issue check_line(const Arena& a, const Room& room, const std::string& rp) {
  const std::string lp = rp + ".line";
  const auto& line = room.line_m;
  if (line.size() < 3 || line.size() > kMaxLinePoints)
    return issue(lp, "got " + std::to_string(line.size()) + " points, expected 3 to " +
                         std::to_string(kMaxLinePoints) + " (a line with at least one corner)");
  for (size_t k = 0; k < line.size(); ++k)
    if (!inside(room, line[k], 0.0))
      return issue(idx(lp, k), "the point " + pt(line[k]) + " is outside the room, expected it inside " +
                                   pt(room.origin_m) + " .. " + pt(room.origin_m + room.size_m));
  const Vec2 in = door_centre(room, room.entrance);
  const Vec2 out = door_centre(room, room.exit);
  if (norm(line.front() - in) > kDoorCentreTol_m)
    return issue(idx(lp, 0), "the line starts at " + pt(line.front()) +
                                 ", expected the entrance door's centre " + pt(in) + " (within " +
                                 num(kDoorCentreTol_m) + " m)");
  if (norm(line.back() - out) > kDoorCentreTol_m)
    return issue(idx(lp, line.size() - 1), "the line ends at " + pt(line.back()) +
                                               ", expected the exit door's centre " + pt(out) +
                                               " (within " + num(kDoorCentreTol_m) + " m)");
  const double turn = max_corner_turn_deg(line);
  if (turn < kMinCornerTurn_deg)
    return issue(lp, "the sharpest corner turns " + num(std::round(turn * 10) / 10) +
                         " deg, expected at least one corner of " + num(kMinCornerTurn_deg) + " deg or more");
  std::vector<Vec2> dense;
  try {
    dense = round_and_sample(line, a.line_corner_radius_m, kLineStep_m);
  } catch (const std::invalid_argument& e) {
    return issue(lp, std::string(e.what()) + ", expected corners that hold fillets of line_corner_radius_m = " +
                         num(a.line_corner_radius_m) + " m");
  }
  // The painted line may touch a wall only inside a door opening.
  const double half = a.line_width_m / 2;
  for (const Vec2& p : dense) {
    for (const WallSide side : {WallSide::West, WallSide::East, WallSide::South, WallSide::North}) {
      const double line_c = wall_line(room, side);
      const double d = (side == WallSide::West || side == WallSide::East) ? std::abs(p.x - line_c)
                                                                           : std::abs(p.y - line_c);
      if (d < half && !in_door_opening(room, side, p))
        return issue(lp, "the line runs into the " + std::string(to_string(side)) + " wall near " +
                             pt({std::round(p.x * 1000) / 1000, std::round(p.y * 1000) / 1000}) +
                             ", expected it to keep half its width (" + num(half) +
                             " m) from the walls except in the door openings");
    }
  }
  return std::nullopt;
}

Issue check_room_shape(const Arena& a, size_t i) {
  const Room& room = a.rooms[i];
  const std::string rp = idx("rooms", i);
  for (int k = 0; k < 2; ++k) {
    const double v = k == 0 ? room.origin_m.x : room.origin_m.y;
    ROBOCOP_CHECK(in_range(idx(rp + ".origin", static_cast<size_t>(k)), v, config::closed(-kMaxCoordinate_m, kMaxCoordinate_m), "m"));
  }
  ROBOCOP_CHECK(in_range(rp + ".size[0]", room.size_m.x, config::positive(kMaxRoomSize_m), "m"));
  ROBOCOP_CHECK(in_range(rp + ".size[1]", room.size_m.y, config::positive(kMaxRoomSize_m), "m"));
  for (size_t j = 0; j < i; ++j) {
    const Room& o = a.rooms[j];
    const double dx = std::min(room.origin_m.x + room.size_m.x, o.origin_m.x + o.size_m.x) -
                      std::max(room.origin_m.x, o.origin_m.x);
    const double dy = std::min(room.origin_m.y + room.size_m.y, o.origin_m.y + o.size_m.y) -
                      std::max(room.origin_m.y, o.origin_m.y);
    if (dx > kWallMatchTol_m && dy > kWallMatchTol_m)
      return issue(rp + ".origin", "room " + std::to_string(i) + " overlaps room " + std::to_string(j) +
                                       " by " + num(dx) + " x " + num(dy) +
                                       " m, expected rooms that at most share a wall");
  }
  ROBOCOP_CHECK(check_door(a, room, room.entrance, rp + ".entrance"));
  ROBOCOP_CHECK(check_door(a, room, room.exit, rp + ".exit"));
  if (room.entrance.wall == room.exit.wall &&
      std::abs(room.entrance.offset_m - room.exit.offset_m) <
          (room.entrance.width_m + room.exit.width_m) / 2 + 2 * a.door_frame_m)
    return issue(rp + ".exit.offset_m", "the exit overlaps the entrance on the " +
                                            std::string(to_string(room.exit.wall)) +
                                            " wall, expected separate openings with their frames");
  if (i > 0) ROBOCOP_CHECK(check_join(a.rooms[i - 1], room, i));
  ROBOCOP_CHECK(check_line(a, room, rp));
  return std::nullopt;
}

Issue check_targets(const Arena& a, size_t i, const DenseLine& line) {
  const Room& room = a.rooms[i];
  const std::string tp = idx("rooms", i) + ".targets";
  const double r = a.target_diameter_m / 2;
  int criminals = 0, hostages = 0;
  for (size_t k = 0; k < room.targets.size(); ++k) {
    const Target& t = room.targets[k];
    (t.kind == TargetKind::Criminal ? criminals : hostages) += 1;
    const std::string p = idx(tp, k) + ".at";
    const Vec2 c = t.position_m;
    if (!inside(room, c, r + kTargetWallClearance_m))
      return issue(p, "the cylinder at " + pt(c) + " (radius " + num(r) +
                          " m) is not inside the room with " + num(kTargetWallClearance_m) +
                          " m wall clearance, expected its centre in " +
                          pt(room.origin_m + Vec2{r + kTargetWallClearance_m, r + kTargetWallClearance_m}) + " .. " +
                          pt(room.origin_m + room.size_m - Vec2{r + kTargetWallClearance_m, r + kTargetWallClearance_m}));
    const double need = kTargetLineClearance_m + r;
    const double d = distance_to_line(line, c);
    if (d < need)
      return issue(p, "the cylinder at " + pt(c) + " is " + num(std::round(d * 1000) / 1000) +
                          " m from the line, expected at least " + num(kTargetLineClearance_m) +
                          " m + its radius = " + num(need) + " m");
    for (size_t j = 0; j < k; ++j)
      if (norm(room.targets[j].position_m - c) < a.target_diameter_m)
        return issue(p, "the cylinder at " + pt(c) + " overlaps targets[" + std::to_string(j) +
                            "] at " + pt(room.targets[j].position_m) + ", expected centres at least " +
                            num(a.target_diameter_m) + " m apart");
    if (criminals > kMaxTargetsOfAKind || hostages > kMaxTargetsOfAKind)
      return issue(idx(tp, k), "more than " + std::to_string(kMaxTargetsOfAKind) + " " +
                                   to_string(t.kind) + "s in the room, expected 1 to 4 of each kind");
  }
  if (criminals < 1)
    return issue(tp, "found 0 criminals, expected 1 to 4 criminals per room");
  if (hostages < 1)
    return issue(tp, "found 0 hostages, expected 1 to 4 hostages per room");
  return std::nullopt;
}

Issue check_patches(const Arena& a, size_t i) {
  const Room& room = a.rooms[i];
  const std::string pp = idx("rooms", i) + ".patches";
  if (room.patches.size() > kMaxPatches)
    return issue(pp, "got " + std::to_string(room.patches.size()) + " patches, expected at most " +
                         std::to_string(kMaxPatches));
  for (size_t k = 0; k < room.patches.size(); ++k) {
    const WallPatch& w = room.patches[k];
    const std::string p = idx(pp, k);
    ROBOCOP_CHECK(config::check_fields(p, w, patch_fields()));
    ROBOCOP_CHECK(in_range(p + ".height_m", w.height_m, config::positive(a.wall_height_m), "m", " (the wall height)"));
    const double len = side_length(room, w.wall);
    if (w.offset_m - w.width_m / 2 < 0.0 || w.offset_m + w.width_m / 2 > len)
      return issue(p + ".offset_m", "the patch spans " + num(w.offset_m - w.width_m / 2) + " .. " +
                                        num(w.offset_m + w.width_m / 2) + " m, expected it inside the " +
                                        to_string(w.wall) + " wall (0 .. " + num(len) + " m)");
    if (w.centre_z_m - w.height_m / 2 < 0.0 || w.centre_z_m + w.height_m / 2 > a.wall_height_m)
      return issue(p + ".centre_z_m", "the patch spans heights " + num(w.centre_z_m - w.height_m / 2) +
                                          " .. " + num(w.centre_z_m + w.height_m / 2) +
                                          " m, expected it on the wall (0 .. " + num(a.wall_height_m) + " m)");
    for (const Door* d : {&room.entrance, &room.exit})
      if (d->wall == w.wall &&
          std::abs(d->offset_m - w.offset_m) < d->width_m / 2 + a.door_frame_m + w.width_m / 2)
        return issue(p + ".offset_m", "the patch covers the " +
                                          std::string(d == &room.entrance ? "entrance" : "exit") +
                                          " door or its frame, expected it clear of door openings and frames");
  }
  return std::nullopt;
}

}  // namespace

std::optional<ArenaIssue> find_arena_issue(const Arena& a) {
  ROBOCOP_CHECK(config::check_fields("geometry", a, geometry_fields()));
  ROBOCOP_CHECK(config::check_fields("lighting", a.lighting, lighting_fields()));
  ROBOCOP_CHECK(config::check_camera(a.robot.camera, "camera"));
  ROBOCOP_CHECK(config::check_body(a.robot, "robot"));
  ROBOCOP_CHECK(config::check_fields("rules", a.rules, rules_fields()));
  if (a.rooms.empty() || a.rooms.size() > static_cast<size_t>(kMaxRooms))
    return issue("rooms", "got " + std::to_string(a.rooms.size()) + " rooms, expected 1 to " +
                              std::to_string(kMaxRooms));
  for (size_t i = 0; i < a.rooms.size(); ++i) ROBOCOP_CHECK(check_room_shape(a, i));
  // The rooms' lines joined through the doors must round as one line too.
  DenseLine line;
  try {
    line = build_dense_line(a);
  } catch (const std::invalid_argument& e) {
    return issue("rooms", std::string("the lines joined through the doors do not round: ") + e.what() +
                              ", expected each room's line to end exactly where the next one starts");
  }
  for (size_t i = 0; i < a.rooms.size(); ++i) ROBOCOP_CHECK(check_targets(a, i, line));
  for (size_t i = 0; i < a.rooms.size(); ++i) ROBOCOP_CHECK(check_patches(a, i));
  return std::nullopt;
}

void validate_arena(const Arena& arena, const std::string& source_name) {
  if (const auto found = find_arena_issue(arena))
    throw InputError(source_name + ": " + found->path + ": " + found->message);
}

}  // namespace robocop::sim
