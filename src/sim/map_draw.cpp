#include "sim/map_draw.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

namespace robocop::sim {

namespace {

const cv::Scalar kTitle{235, 235, 235};
const cv::Scalar kMuted{150, 150, 150};
const cv::Scalar kRoomLabel{110, 110, 110};
const cv::Scalar kStart{0, 220, 255};          // yellow
const cv::Scalar kShotHit{0, 140, 255};        // orange
const cv::Scalar kShotMiss{140, 140, 140};
const cv::Scalar kCollision{0, 100, 255};
const cv::Scalar kHarmed{255, 0, 255};         // magenta
const cv::Scalar kMark{255, 255, 255};
const cv::Scalar kRedPatch{70, 70, 170};
const cv::Scalar kGreenPatch{80, 150, 80};
const cv::Scalar kRedLight{0, 0, 255};
const cv::Scalar kRedLightRing{0, 230, 255};

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

cv::Point px(const MapLayout& l, Vec2 p) {
  const cv::Point2d q = l.to_px(p);
  return {static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y))};
}
int len_px(const MapLayout& l, double m) { return std::max(1, static_cast<int>(std::lround(m * l.px_per_m))); }

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, const cv::Scalar& colour,
          int thickness = 1) {
  cv::putText(img, s, at, kFont, scale, colour, thickness, cv::LINE_AA);
}
int text_width(const std::string& s, double scale, int thickness = 1) {
  int base = 0;
  return cv::getTextSize(s, kFont, scale, thickness, &base).width;
}

std::string fixed(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

void dashed_line(cv::Mat& img, const MapLayout& l, Vec2 a, Vec2 b, const cv::Scalar& colour, int thickness) {
  constexpr double kDash_m = 0.05;
  const double len = norm(b - a);
  if (len <= 0.0) return;
  const Vec2 dir = (b - a) * (1.0 / len);
  for (double s = 0.0; s < len; s += 2 * kDash_m)
    cv::line(img, px(l, a + dir * s), px(l, a + dir * std::min(len, s + kDash_m)), colour, thickness, cv::LINE_AA);
}

void cross_mark(cv::Mat& img, cv::Point c, int half, const cv::Scalar& colour, int thickness) {
  cv::line(img, c + cv::Point(-half, -half), c + cv::Point(half, half), colour, thickness, cv::LINE_AA);
  cv::line(img, c + cv::Point(-half, half), c + cv::Point(half, -half), colour, thickness, cv::LINE_AA);
}

// Blue (t = 0) to yellow (t = 1) through green: easy to read on the dark floor.
cv::Scalar time_colour(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return {255.0 * (1.0 - t), 80.0 + 150.0 * t, 255.0 * t};
}

void draw_patch(cv::Mat& img, const MapLayout& l, const Room& room, const WallPatch& p) {
  const SideExtent e = side_extent(room, p.wall);
  const Vec2 along = (e.end - e.start) * (1.0 / norm(e.end - e.start));
  const Vec2 in = inward_normal(p.wall);
  const Vec2 centre = point_on_side(room, p.wall, p.offset_m);
  constexpr double kDepth_m = 0.035;  // drawn this far into the room, beside the wall
  const Vec2 inner = centre + in * (0.0125 + kDepth_m / 2);
  if (p.kind == PatchKind::RedLight) {
    const int r = std::max(3, len_px(l, 0.03));
    cv::circle(img, px(l, inner), r + 2, kRedLightRing, 2, cv::LINE_AA);
    cv::circle(img, px(l, inner), r, kRedLight, cv::FILLED, cv::LINE_AA);
    return;
  }
  const Vec2 h = along * (p.width_m / 2);
  const Vec2 d = in * (kDepth_m / 2);
  const cv::Point corners[4] = {px(l, inner - h - d), px(l, inner + h - d), px(l, inner + h + d), px(l, inner - h + d)};
  cv::fillConvexPoly(img, corners, 4, p.kind == PatchKind::RedPatch ? kRedPatch : kGreenPatch, cv::LINE_AA);
  // Diagonal hatching tells a painted patch from a target at a glance.
  cv::line(img, corners[0], corners[2], kMapOutside, 1, cv::LINE_AA);
}

void draw_legend(cv::Mat& img, const Arena& arena, bool with_overlay) {
  const int rooms = static_cast<int>(arena.rooms.size());
  int criminals = 0, hostages = 0;
  for (const Room& r : arena.rooms)
    for (const Target& t : r.targets) (t.kind == TargetKind::Criminal ? criminals : hostages) += 1;
  const std::string title = arena.name + "  |  " + std::to_string(rooms) + (rooms == 1 ? " room" : " rooms") +
                            ", " + std::to_string(criminals) + " criminals, " + std::to_string(hostages) +
                            " hostages  |  ambient " + fixed(arena.lighting.ambient, 2) + "  |  seed " +
                            std::to_string(arena.seed);
  text(img, title, {10, 24}, 0.6, kTitle, 1);
  int x = 12;
  const int y = 50;
  auto item = [&](const std::string& label) {
    text(img, label, {x, y + 5}, 0.45, kMuted);
    x += text_width(label, 0.45) + 18;
  };
  cv::circle(img, {x + 6, y}, 6, kMapCriminal, cv::FILLED, cv::LINE_AA);
  x += 16;
  item("criminal");
  cv::circle(img, {x + 6, y}, 6, kMapHostage, cv::FILLED, cv::LINE_AA);
  x += 16;
  item("hostage");
  cv::line(img, {x, y}, {x + 18, y}, kMapLine, 3);
  x += 24;
  item("line");
  cv::line(img, {x, y}, {x + 18, y}, kMapWall, 5);
  x += 24;
  item("wall");
  cv::line(img, {x, y}, {x + 18, y}, kMapDoorFrame, 5);
  x += 24;
  item("door frame");
  cv::rectangle(img, {x, y - 4}, {x + 14, y + 4}, kRedPatch, cv::FILLED);
  cv::rectangle(img, {x + 16, y - 4}, {x + 30, y + 4}, kGreenPatch, cv::FILLED);
  x += 36;
  item("wall patches");
  cv::circle(img, {x + 6, y}, 6, kRedLightRing, 2, cv::LINE_AA);
  cv::circle(img, {x + 6, y}, 4, kRedLight, cv::FILLED, cv::LINE_AA);
  x += 16;
  item("red light");
  cv::arrowedLine(img, {x, y}, {x + 20, y}, kStart, 2, cv::LINE_AA, 0, 0.4);
  x += 26;
  item("start");
  if (with_overlay) {
    for (int i = 0; i < 20; ++i) cv::line(img, {x + i, y}, {x + i + 1, y}, time_colour(i / 19.0), 3);
    x += 26;
    item("path (time)");
    cv::line(img, {x, y}, {x + 18, y}, kShotHit, 2);
    x += 24;
    item("hit");
    for (int i = 0; i < 18; i += 6) cv::line(img, {x + i, y}, {x + i + 3, y}, kShotMiss, 2);
    x += 24;
    item("miss");
    cross_mark(img, {x + 5, y}, 5, kCollision, 2);
    x += 16;
    item("collision");
  }
}

void draw_footer(cv::Mat& img, const MapLayout& l, const std::string& caption) {
  const int y = l.size.height - l.footer_px / 2;
  const int x0 = 14;
  const int one_m = len_px(l, 1.0);
  cv::rectangle(img, {x0, y - 3}, {x0 + one_m, y + 3}, kMapLine, cv::FILLED);
  for (int k = 0; k <= 10; ++k) {
    const int x = x0 + static_cast<int>(std::lround(k * one_m / 10.0));
    cv::line(img, {x, y - (k % 5 == 0 ? 9 : 6)}, {x, y + 3}, kMapLine, 1);
  }
  text(img, "1 m", {x0 + one_m + 8, y + 5}, 0.5, kTitle);
  if (!caption.empty()) text(img, caption, {x0 + one_m + 60, y + 5}, 0.55, kTitle, 1);
}

}  // namespace

MapLayout map_layout(const Arena& arena, double px_per_m) {
  if (!(px_per_m >= 20.0 && px_per_m <= 1000.0))
    throw std::invalid_argument("map scale must be 20..1000 px per m, got " + std::to_string(px_per_m));
  if (arena.rooms.empty()) throw std::invalid_argument("the arena has no rooms to draw");
  double min_x = arena.rooms[0].origin_m.x, max_x = min_x;
  double min_y = arena.rooms[0].origin_m.y, max_y = min_y;
  for (const Room& r : arena.rooms) {
    min_x = std::min(min_x, r.origin_m.x);
    min_y = std::min(min_y, r.origin_m.y);
    max_x = std::max(max_x, r.origin_m.x + r.size_m.x);
    max_y = std::max(max_y, r.origin_m.y + r.size_m.y);
  }
  MapLayout l;
  l.px_per_m = px_per_m;
  l.min_x_m = min_x - kMapMargin_m;
  l.max_y_m = max_y + kMapMargin_m;
  l.header_px = kMapHeader_px;
  l.footer_px = kMapFooter_px;
  const int w = static_cast<int>(std::ceil((max_x - min_x + 2 * kMapMargin_m) * px_per_m));
  const int h = static_cast<int>(std::ceil((max_y - min_y + 2 * kMapMargin_m) * px_per_m));
  l.size = {std::max(w, kMapMinWidth_px), h + l.header_px + l.footer_px};
  if (l.size.width > kMapMaxSide_px || l.size.height > kMapMaxSide_px)
    throw std::invalid_argument("the map would be " + std::to_string(l.size.width) + " x " +
                                std::to_string(l.size.height) + " px, expected at most " +
                                std::to_string(kMapMaxSide_px) + " px per side: use a smaller scale");
  return l;
}

namespace {

// Floors, room names, the line, then walls over both (door openings stay open), and the patches.
void draw_rooms(cv::Mat& img, const MapLayout& l, const Arena& arena, const DenseLine& line) {
  for (const Room& r : arena.rooms)
    cv::rectangle(img, px(l, {r.origin_m.x, r.origin_m.y + r.size_m.y}), px(l, {r.origin_m.x + r.size_m.x, r.origin_m.y}),
                  kMapFloor, cv::FILLED);
  for (size_t i = 0; i < arena.rooms.size(); ++i) {
    const Room& r = arena.rooms[i];
    text(img, "room " + std::to_string(i), px(l, {r.origin_m.x, r.origin_m.y + r.size_m.y}) + cv::Point(8, 20), 0.45,
         kRoomLabel);
  }
  if (line.points.size() >= 2) {
    std::vector<cv::Point> pts;
    pts.reserve(line.points.size());
    for (const Vec2& p : line.points) pts.push_back(px(l, p));
    cv::polylines(img, pts, false, kMapLine, len_px(l, arena.line_width_m), cv::LINE_AA);
  }
  const int wall_px = std::max(2, len_px(l, 0.025));
  for (const WallSegment& w : build_walls(arena))
    cv::line(img, px(l, w.a), px(l, w.b), w.material == WallMaterial::Wall ? kMapWall : kMapDoorFrame, wall_px,
             cv::LINE_8);
  for (const Room& r : arena.rooms)
    for (const WallPatch& p : r.patches) draw_patch(img, l, r, p);
}

// Targets with their flat index, and the start pose: an arrow along the line and the robot's outline.
void draw_targets_and_start(cv::Mat& img, const MapLayout& l, const Arena& arena, const std::vector<FlatTarget>& flat,
                            const DenseLine& line) {
  const int radius = len_px(l, arena.target_diameter_m / 2);
  for (size_t i = 0; i < flat.size(); ++i) {
    const cv::Point c = px(l, flat[i].target.position_m);
    const bool criminal = flat[i].target.kind == TargetKind::Criminal;
    cv::circle(img, c, radius, criminal ? kMapCriminal : kMapHostage, cv::FILLED, cv::LINE_AA);
    text(img, std::to_string(i), c + cv::Point(radius + 2, -radius + 2), 0.45, kTitle);
  }
  if (line.points.size() < 2) return;
  const Pose s = start_pose(arena, line);
  const Vec2 at{s.x_m, s.y_m};
  const Vec2 f = unit(s.theta_rad), side{-f.y, f.x};
  const double hl = arena.robot.length_m / 2, hw = arena.robot.width_m / 2;
  const cv::Point body[4] = {px(l, at + f * hl + side * hw), px(l, at + f * hl - side * hw),
                             px(l, at - f * hl - side * hw), px(l, at - f * hl + side * hw)};
  cv::polylines(img, std::vector<cv::Point>(body, body + 4), true, kStart, 1, cv::LINE_AA);
  cv::arrowedLine(img, px(l, at), px(l, at + f * 0.25), kStart, 2, cv::LINE_AA, 0, 0.3);
}

// A run's trajectory coloured by time, its shots, what fell, and the collisions.
void draw_overlay(cv::Mat& img, const MapLayout& l, const Arena& arena, const std::vector<FlatTarget>& flat,
                  const MapOverlay& overlay) {
  const auto& tr = overlay.trajectory;
  for (size_t i = 1; i < tr.size(); ++i)
    cv::line(img, px(l, {tr[i - 1].x_m, tr[i - 1].y_m}), px(l, {tr[i].x_m, tr[i].y_m}),
             time_colour(static_cast<double>(i) / static_cast<double>(tr.size() - 1)), 2, cv::LINE_AA);
  for (const ShotRecord& shot : overlay.shots) {
    if (shot.hit_target >= 0) {
      cv::line(img, px(l, shot.from_m), px(l, shot.to_m), kShotHit, 2, cv::LINE_AA);
    } else {
      dashed_line(img, l, shot.from_m, shot.to_m, kShotMiss, 1);
      cv::circle(img, px(l, shot.to_m), 3, kShotMiss, cv::FILLED, cv::LINE_AA);
    }
  }
  const int radius = len_px(l, arena.target_diameter_m / 2);
  for (size_t i = 0; i < overlay.target_states.size(); ++i) {
    const TargetState st = overlay.target_states[i];
    if (st == TargetState::Standing) continue;
    const cv::Point c = px(l, flat[i].target.position_m);
    if (flat[i].target.kind == TargetKind::Hostage) cv::circle(img, c, radius + 6, kHarmed, 3, cv::LINE_AA);
    if (st == TargetState::Shot) {
      cross_mark(img, c, std::max(3, radius * 7 / 10), kMark, 2);
    } else {
      cv::circle(img, c, std::max(2, radius * 6 / 10), kMark, 2, cv::LINE_AA);
      cv::line(img, c + cv::Point(-radius, 0), c + cv::Point(radius, 0), kMark, 2, cv::LINE_AA);
    }
  }
  for (const Vec2& p : overlay.collisions_m) cross_mark(img, px(l, p), 7, kCollision, 2);
}

}  // namespace

cv::Mat draw_map(const Arena& arena, const MapOverlay* overlay, double px_per_m) {
  const MapLayout l = map_layout(arena, px_per_m);
  const std::vector<FlatTarget> flat = flat_targets(arena);
  if (overlay && !overlay->target_states.empty() && overlay->target_states.size() != flat.size())
    throw std::invalid_argument("map overlay has " + std::to_string(overlay->target_states.size()) +
                                " target states for " + std::to_string(flat.size()) + " targets");
  cv::Mat img(l.size, CV_8UC3, kMapOutside);
  const DenseLine line = build_dense_line(arena);
  draw_rooms(img, l, arena, line);
  draw_targets_and_start(img, l, arena, flat, line);
  if (overlay) draw_overlay(img, l, arena, flat, *overlay);
  draw_legend(img, arena, overlay != nullptr);
  draw_footer(img, l, overlay ? overlay->caption : std::string());
  return img;
}

}  // namespace robocop::sim
