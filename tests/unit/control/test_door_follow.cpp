// The door follower (no line): door pairs found in blobs placed where the
// camera model says a 0.45 m door at a given distance appears, steering for
// it, the obstacle override, and the search that gives up.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control/door_follow.h"
#include "control/door_map.h"
#include "control/mission_factory.h"
#include "robot/description.h"

namespace robocop::control {
namespace {

vision::CameraModel camera() { return vision::camera_model_of(robot::RobotDescription{}); }

// A door-frame strip 0.08 m wide whose foot is at forward distance `dist_m`,
// its inner edge at lateral offset `inner_y_m` (+ = left), on the side `side`
// (+1: the strip extends to the left of its inner edge, -1: to the right).
vision::Blob strip(const vision::CameraModel& cam, double dist_m, double inner_y_m, int side) {
  const double f = cam.focal_px();
  const double inner_u = cam.cx() - inner_y_m * f / dist_m;
  const double outer_u = inner_u - side * 0.08 * f / dist_m;
  vision::Blob b;
  b.cls = vision::ColourClass::Door;
  b.x = static_cast<int>(std::lround(std::min(inner_u, outer_u)));
  b.w = static_cast<int>(std::lround(std::fabs(outer_u - inner_u)));
  const int foot = static_cast<int>(std::lround(*cam.row_of(dist_m, 0.0)));
  const int top = static_cast<int>(std::lround(*cam.row_of(dist_m, 0.30)));  // the strip runs the wall's height
  b.y = top;
  b.h = foot - top;
  b.area = b.w * b.h;
  return b;
}

std::vector<vision::Blob> door(const vision::CameraModel& cam, double dist_m, double centre_y_m) {
  return {strip(cam, dist_m, centre_y_m + 0.225, +1), strip(cam, dist_m, centre_y_m - 0.225, -1)};
}

// The robot's motion under a Steer, as the mission drives it.
void integrate(robot::Pose& pose, const Steer& s, const DoorFollowParams& p, double dt) {
  pose.x_m += s.forward * p.cruise_mps * std::cos(pose.theta_rad) * dt;
  pose.y_m += s.forward * p.cruise_mps * std::sin(pose.theta_rad) * dt;
  pose.theta_rad = wrap_angle(pose.theta_rad + s.turn * p.turn_rate_radps * dt);
}

// Closed loop with a door in a wall along y at x = centre.x, facing -x: each
// frame shows its strips where the camera model puts them (only roughly face
// on: the drawn strips assume a wall square to the view), the robot moves as
// commanded. Calls `each(pose)` after every step; stops once the axle crosses
// the wall's plane (returns the pose there) or after `seconds`.
struct DoorRun {
  bool crossed = false;
  bool gave_up = false;
  robot::Pose at{};
  int passages = 0;  // times it began the second leg
};
// With `stuck_in_passage`, the robot stops moving once on the second leg (as
// against a jamb: the wheels turn, odometry cannot tell).
template <typename Each>
DoorRun run_to_door(DoorFollower& f, const DoorFollowParams& p, Vec2 centre, std::span<const Vec2> hostages,
                    double seconds, Each each, bool stuck_in_passage = false) {
  const cv::Mat frame(240, 320, CV_8UC1, cv::Scalar(0));
  robot::Pose pose{};
  DoorRun out;
  for (int i = 0; i < static_cast<int>(30 * seconds); ++i) {
    const Vec2 cam_pos = Vec2{pose.x_m, pose.y_m} + unit(pose.theta_rad) * p.map.camera_forward_m;
    const Vec2 rel = rotate(centre - cam_pos, -pose.theta_rad);
    std::vector<vision::Blob> blobs;
    if (rel.x > 0.4 && std::fabs(pose.theta_rad) < 0.35) blobs = door(p.camera, rel.x, rel.y);
    LineInput in;
    in.time_s = i / 30.0;
    in.line_mask = &frame;
    in.blobs = blobs;
    in.pose = &pose;
    in.obstacles = hostages;
    f.observe(in);
    const DoorFollower::Mode before_mode = f.mode();
    const Steer s = f.update(in);
    if (!s.line_seen) {
      out.gave_up = true;
      break;
    }
    const bool passing = f.mode() == DoorFollower::Mode::Through;
    if (passing && before_mode != DoorFollower::Mode::Through) ++out.passages;
    const double before = pose.x_m;
    if (!(stuck_in_passage && passing)) integrate(pose, s, p, 1.0 / 30);
    each(pose);
    if (before < centre.x && pose.x_m >= centre.x) {
      out.crossed = true;
      out.at = pose;
      break;
    }
  }
  return out;
}

DoorFollowParams params() {
  DoorFollowParams p;
  p.camera = camera();
  return p;
}

TEST(DoorFollow, FindsADoorSquareAhead) {
  const DoorFollower f(params());
  DoorFollower::DoorSighting s;
  ASSERT_TRUE(f.find_door(door(camera(), 1.0, 0.0), s));
  EXPECT_NEAR(s.centre.x, 1.0, 0.05);
  EXPECT_NEAR(s.centre.y, 0.0, 0.02);
  EXPECT_TRUE(s.normal_valid);
  EXPECT_NEAR(s.normal.x, -1.0, 0.05);  // the wall faces the robot
}

TEST(DoorFollow, IgnoresStripsTooFarApartOrAtDifferentDepths) {
  const DoorFollower f(params());
  DoorFollower::DoorSighting s;
  const vision::CameraModel cam = camera();
  const std::vector<vision::Blob> wide{strip(cam, 1.0, 0.6, +1), strip(cam, 1.0, -0.6, -1)};  // a 1.2 m gap
  const std::vector<vision::Blob> skew{strip(cam, 0.7, 0.225, +1), strip(cam, 1.6, -0.225, -1)};
  EXPECT_FALSE(f.find_door(wide, s));
  EXPECT_FALSE(f.find_door(skew, s));
  EXPECT_FALSE(f.find_door(std::vector<vision::Blob>{}, s));
}

TEST(DoorFollow, AStripWhoseFootIsHiddenReadsItsDistanceFromItsTop) {
  const DoorFollower f(params());
  const vision::CameraModel cam = camera();
  auto blobs = door(cam, 1.2, 0.0);
  blobs[1].h -= 12;  // something lying in front hides the right strip's foot
  DoorFollower::DoorSighting s;
  ASSERT_TRUE(f.find_door(blobs, s));
  EXPECT_NEAR(s.centre.x, 1.2, 0.06);
}

TEST(DoorFollow, SteersTowardsADoorOnTheLeft) {
  DoorFollower f(params());
  const cv::Mat frame(240, 320, CV_8UC1, cv::Scalar(0));
  const auto blobs = door(camera(), 1.5, 0.4);
  const robot::Pose pose{};
  LineInput in;
  in.line_mask = &frame;
  in.blobs = blobs;
  in.pose = &pose;
  f.observe(in);
  f.observe(in);  // a door counts once seen twice
  const Steer s = f.update(in);
  EXPECT_TRUE(s.line_seen);
  EXPECT_EQ(f.mode(), DoorFollower::Mode::Approach);
  EXPECT_GT(s.turn, 0.1);
}

TEST(DoorFollow, AHostageInThePathOverridesTheDoor) {
  DoorFollower f(params());
  const vision::CameraModel cam = camera();
  const cv::Mat frame(240, 320, CV_8UC1, cv::Scalar(0));
  auto blobs = door(cam, 1.5, 0.0);
  vision::Blob hostage;
  hostage.cls = vision::ColourClass::Hostage;
  hostage.w = 30;
  hostage.x = static_cast<int>(cam.cx()) - 20;  // a little left of the path
  const int foot = static_cast<int>(std::lround(*cam.row_of(0.30, 0.0)));
  hostage.h = 60;
  hostage.y = foot - hostage.h;
  hostage.area = hostage.w * hostage.h;
  blobs.push_back(hostage);
  const robot::Pose pose{};
  LineInput in;
  in.line_mask = &frame;
  in.blobs = blobs;
  in.pose = &pose;
  f.observe(in);
  f.observe(in);
  const Steer s = f.update(in);
  EXPECT_EQ(s.forward, 0.0);  // closer than stop_distance_m: no forward motion
  EXPECT_LT(s.turn, 0.0);     // it is left of the path: turn right
}

TEST(DoorFollow, DrivesThroughAnObliqueDoorNearItsCentre) {
  // A door in a wall 1.4 m ahead, its centre 0.5 m to the left.
  const DoorFollowParams p = params();
  DoorFollower f(p);
  const Vec2 centre{1.4, 0.5};
  const DoorRun r = run_to_door(f, p, centre, {}, 30.0, [](const robot::Pose&) {});
  ASSERT_FALSE(r.gave_up);
  ASSERT_TRUE(r.crossed);
  // The 0.45 m opening leaves the 0.2 m robot 0.125 m either side.
  EXPECT_NEAR(r.at.y_m, centre.y, 0.06);
  EXPECT_NEAR(wrap_angle(r.at.theta_rad), 0.0, 0.3);
}

TEST(DoorFollow, TheEntranceBehindTheStartIsNotTheGoal) {
  DoorMap map;
  map.mark_passed({-0.15, 0.0});
  // The entrance, seen over the shoulder (camera frame), twice.
  map.add_sighting(robot::Pose{0, 0, 3.14159}, {0.07, 0.0}, {-1, 0}, true);
  map.add_sighting(robot::Pose{0, 0, 3.14159}, {0.07, 0.0}, {-1, 0}, true);
  EXPECT_FALSE(map.goal({0, 0}));
  // The exit, 1.8 m ahead, seen from two places: one door, snapped square.
  map.add_sighting(robot::Pose{0, 0, 0}, {1.72, 0.05}, {-0.97, 0.24}, true);
  map.add_sighting(robot::Pose{0.5, 0, 0}, {1.24, 0.02}, {-0.99, -0.1}, true);
  const auto g = map.goal({0.5, 0});
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->centre.x, 1.82, 0.03);
  EXPECT_EQ(g->normal.x, -1.0);
  EXPECT_EQ(g->normal.y, 0.0);
  EXPECT_EQ(map.size(), 2u);
}

TEST(DoorFollow, GoesRoundAHostageItRemembers) {
  // A hostage tracked 0.45 m ahead, just off the straight way to a door 1.6 m
  // ahead. The robot goes round it — its square footprint never within 5 cm
  // of the hostage's surface — and reaches the door.
  const DoorFollowParams p = params();
  DoorFollower f(p);
  const std::vector<Vec2> hostage{{0.45, 0.03}};
  double closest = 1e9;
  const DoorRun r = run_to_door(f, p, {1.6, 0.0}, hostage, 40.0, [&](const robot::Pose& pose) {
    // Distance from the hostage's centre to the 0.2 m square footprint.
    const Vec2 q = rotate(hostage[0] - Vec2{pose.x_m, pose.y_m}, -pose.theta_rad);
    const double dx = std::fabs(q.x) - 0.1, dy = std::fabs(q.y) - 0.1;
    closest = std::min(closest, std::hypot(std::max(dx, 0.0), std::max(dy, 0.0)));
  });
  EXPECT_TRUE(r.crossed);
  EXPECT_GT(closest, 0.05 + 0.05);  // radius + margin
}

TEST(DoorFollow, NoStationBesideARememberedHostage) {
  const DoorFollowParams p = params();
  DoorFollower f(p);
  const cv::Mat frame(240, 320, CV_8UC1, cv::Scalar(0));
  const robot::Pose pose{};
  const std::vector<Vec2> far{{0.0, 0.6}}, near{{0.0, 0.2}};  // beside it, out of view
  LineInput in;
  in.line_mask = &frame;
  in.pose = &pose;
  in.obstacles = far;
  f.observe(in);
  f.update(in);
  EXPECT_TRUE(f.station_allowed());
  in.obstacles = near;
  f.observe(in);
  f.update(in);
  EXPECT_FALSE(f.station_allowed());  // a turn in place would sweep a corner into it
}

TEST(DoorFollow, APassageThatNeverEndsIsRetriedThenGivenUp) {
  const DoorFollowParams p = params();
  DoorFollower f(p);
  const DoorRun r = run_to_door(f, p, {1.2, 0.0}, {}, 120.0, [](const robot::Pose&) {}, true);
  EXPECT_TRUE(r.gave_up);
  EXPECT_EQ(r.passages, 1 + p.through_retries);
}

TEST(DoorFollow, LooksFromThreePlacesThenGivesUp) {
  const DoorFollowParams p = params();
  DoorFollower f(p);
  const cv::Mat frame(240, 320, CV_8UC1, cv::Scalar(0));
  robot::Pose pose{};
  LineInput in;
  in.line_mask = &frame;
  in.pose = &pose;
  bool gave_up = false;
  double turned = 0.0;
  for (int i = 0; i < 30 * 60 && !gave_up; ++i) {
    in.time_s = i / 30.0;
    f.observe(in);
    const Steer s = f.update(in);
    gave_up = !s.line_seen;
    turned += std::fabs(s.turn) * p.turn_rate_radps / 30;
    integrate(pose, s, p, 1.0 / 30);
  }
  EXPECT_TRUE(gave_up);
  EXPECT_GT(turned, 3 * 2 * 3.14159 - 0.2);  // a full turn at each of three places
  // Each leg ends within its waypoint tolerance.
  EXPECT_NEAR(pose.x_m, p.explore_m + p.search_rounds * p.reposition_m, 3 * p.waypoint_tol_m);
}

}  // namespace
}  // namespace robocop::control
