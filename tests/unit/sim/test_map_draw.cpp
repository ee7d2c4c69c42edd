// draw_map: image size from the arena's bounds, and plain colours exactly
// where the layout puts targets, walls, door frames, the line and the floor;
// overlay marks where the run record says.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "sim/arena_geometry.h"
#include "sim/arena_yaml.h"
#include "sim/map_draw.h"

namespace robocop::sim {
namespace {

// Two rooms side by side, (0, 0) .. (4, 1.5) m, no wall patches.
Arena two_rooms() {
  return load_arena_file((std::filesystem::path(ROBOCOP_TEST_DATA) / "arenas" / "good" / "two_rooms_minimal.yaml").string());
}

cv::Vec3b colour(const cv::Scalar& s) {
  return {static_cast<uchar>(s[0]), static_cast<uchar>(s[1]), static_cast<uchar>(s[2])};
}

cv::Vec3b at(const cv::Mat& img, const MapLayout& l, Vec2 p) {
  const cv::Point2d q = l.to_px(p);
  return img.at<cv::Vec3b>(static_cast<int>(std::lround(q.y)), static_cast<int>(std::lround(q.x)));
}

TEST(MapDraw, SizeFollowsTheBoundingBox) {
  const Arena a = two_rooms();
  // 4 m + 2 x 0.30 m margin = 4.6 m -> 1150 px; 1.5 + 0.6 = 2.1 m -> 525 px, plus 64 + 44 px of bands.
  const MapLayout l = map_layout(a, 250);
  EXPECT_EQ(l.size, cv::Size(1150, 633));
  const cv::Mat img = draw_map(a);
  EXPECT_EQ(img.size(), l.size);
  EXPECT_EQ(img.type(), CV_8UC3);
  // At 100 px/m the drawing is 460 px wide: the image keeps the legend's minimum width.
  EXPECT_EQ(map_layout(a, 100).size, cv::Size(720, 210 + 108));
  // World -> pixel: the south-west corner of room 0 is 0.30 m in from the left and bottom of the drawing.
  const cv::Point2d sw = l.to_px({0, 0});
  EXPECT_DOUBLE_EQ(sw.x, 75.0);
  EXPECT_DOUBLE_EQ(sw.y, 64.0 + 1.8 * 250);
}

TEST(MapDraw, PlainColoursAtKnownPlaces) {
  const Arena a = two_rooms();
  const MapLayout l = map_layout(a, 250);
  const cv::Mat img = draw_map(a);
  for (const Room& r : a.rooms)
    for (const Target& t : r.targets)
      EXPECT_EQ(at(img, l, t.position_m), colour(t.kind == TargetKind::Criminal ? kMapCriminal : kMapHostage))
          << t.position_m.x << ", " << t.position_m.y;
  EXPECT_EQ(at(img, l, {1.0, 0.0}), colour(kMapWall));   // room 0, south wall
  EXPECT_EQ(at(img, l, {3.0, 1.5}), colour(kMapWall));   // room 1, north wall
  EXPECT_EQ(at(img, l, {2.0, 0.3}), colour(kMapWall));   // the shared wall
  // Room 0's entrance: west wall, centre 0.789, 0.45 wide, 0.08 m frames -> frame 1.014 .. 1.094.
  EXPECT_EQ(at(img, l, {0.0, 1.054}), colour(kMapDoorFrame));
  EXPECT_EQ(at(img, l, {0.0, 0.524}), colour(kMapDoorFrame));
  EXPECT_EQ(at(img, l, {0.0, 0.789}), colour(kMapLine));  // the opening: the line runs through it
  EXPECT_EQ(at(img, l, {2.3, 0.847}), colour(kMapLine));  // a control point of room 1's line
  // The start arrow (yellow) lies along the line just inside room 0.
  const Pose s = start_pose(a, build_dense_line(a));
  EXPECT_EQ(at(img, l, {s.x_m + 0.1 * std::cos(s.theta_rad), s.y_m + 0.1 * std::sin(s.theta_rad)}),
            cv::Vec3b(0, 220, 255));
  EXPECT_EQ(at(img, l, {1.0, 0.15}), colour(kMapFloor));
  EXPECT_EQ(at(img, l, {-0.2, -0.2}), colour(kMapOutside));
}

TEST(MapDraw, OverlayMarksOutcomesTrajectoryAndRejectsMismatchedStates) {
  const Arena a = two_rooms();
  const MapLayout l = map_layout(a, 250);
  const std::vector<FlatTarget> flat = flat_targets(a);
  ASSERT_EQ(flat.size(), 9u);
  // Flat 3 is room 0's criminal, flat 0 a hostage (see the file).
  ASSERT_EQ(flat[3].target.kind, TargetKind::Criminal);
  ASSERT_EQ(flat[0].target.kind, TargetKind::Hostage);
  MapOverlay o;
  o.target_states.assign(flat.size(), TargetState::Standing);
  o.target_states[3] = TargetState::Shot;
  o.target_states[0] = TargetState::Tackled;
  o.trajectory = {{0.3, 0.789, 0}, {0.8, 0.9, 0}, {1.3, 1.0, 0}};
  o.shots.push_back({1.0, {1.3, 0.7}, flat[3].target.position_m, 3, false});
  o.collisions_m.push_back({1.0, 1.5});
  o.caption = "score 150";
  const cv::Mat img = draw_map(a, &o);
  EXPECT_EQ(img.size(), l.size);
  const cv::Vec3b white{255, 255, 255};
  EXPECT_EQ(at(img, l, flat[3].target.position_m), white);  // X over the shot criminal
  EXPECT_EQ(at(img, l, flat[0].target.position_m), white);  // bar across the tackled hostage
  const int ring = static_cast<int>(std::lround(0.05 * 250)) + 6;  // harmed hostage: magenta ring
  const cv::Point2d c = l.to_px(flat[0].target.position_m);
  EXPECT_EQ(img.at<cv::Vec3b>(static_cast<int>(std::lround(c.y)) - ring, static_cast<int>(std::lround(c.x))),
            cv::Vec3b(255, 0, 255));
  // A standing target is untouched.
  EXPECT_EQ(at(img, l, flat[1].target.position_m), colour(kMapHostage));
  // The trajectory ends yellow (time colour 1) at its last point.
  EXPECT_EQ(at(img, l, {1.3, 1.0}), cv::Vec3b(0, 230, 255));
  // Without states the overlay is fine; with the wrong number it is an error.
  o.target_states.resize(2);
  EXPECT_THROW(draw_map(a, &o), std::invalid_argument);
  o.target_states.clear();
  EXPECT_NO_THROW(draw_map(a, &o));
}

TEST(MapDraw, ScaleAndEmptyArenaAreChecked) {
  EXPECT_THROW(map_layout(two_rooms(), 5), std::invalid_argument);
  EXPECT_THROW(map_layout(two_rooms(), 5000), std::invalid_argument);
  EXPECT_THROW(map_layout(Arena{}, 250), std::invalid_argument);
  // 70 m wide: 17650 px at 250 px/m is refused; at 100 px/m it is 7060 px.
  Arena wide = two_rooms();
  wide.rooms[1].origin_m.x = 60;
  wide.rooms[1].size_m.x = 10;
  EXPECT_THROW(map_layout(wide, 250), std::invalid_argument);
  EXPECT_EQ(map_layout(wide, 100).size.width, 7060);
}

}  // namespace
}  // namespace robocop::sim
