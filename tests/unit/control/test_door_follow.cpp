// The door follower (no line): door pairs found in blobs placed where the
// camera model says a 0.45 m door at a given distance appears, steering for
// it, the obstacle override, and the search that gives up.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control/door_follow.h"
#include "control/mission_factory.h"
#include "sim/arena_generator.h"

namespace robocop::control {
namespace {

vision::CameraModel camera() { return camera_model_of(sim::default_arena()); }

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
  b.h = 40;
  b.y = foot - b.h;
  b.area = b.w * b.h;
  return b;
}

std::vector<vision::Blob> door(const vision::CameraModel& cam, double dist_m, double centre_y_m) {
  return {strip(cam, dist_m, centre_y_m + 0.225, +1), strip(cam, dist_m, centre_y_m - 0.225, -1)};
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

TEST(DoorFollow, SteersTowardsADoorOnTheLeft) {
  DoorFollower f(params());
  const cv::Mat frame(240, 320, CV_8UC1, cv::Scalar(0));
  const auto blobs = door(camera(), 1.5, 0.4);
  LineInput in;
  in.line_mask = &frame;
  in.blobs = blobs;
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
  const int foot = static_cast<int>(std::lround(*cam.row_of(0.40, 0.0)));
  hostage.h = 60;
  hostage.y = foot - hostage.h;
  hostage.area = hostage.w * hostage.h;
  blobs.push_back(hostage);
  LineInput in;
  in.line_mask = &frame;
  in.blobs = blobs;
  const Steer s = f.update(in);
  EXPECT_EQ(s.forward, 0.0);  // closer than stop_distance_m: no forward motion
  EXPECT_LT(s.turn, 0.0);     // it is left of the path: turn right
}

TEST(DoorFollow, GivesUpAfterSweepingBothWaysWithoutADoor) {
  DoorFollower f(params());
  const cv::Mat frame(240, 320, CV_8UC1, cv::Scalar(0));
  LineInput in;
  in.line_mask = &frame;
  bool gave_up = false;
  bool turned_left = false, turned_right = false;
  for (int i = 0; i < 2000 && !gave_up; ++i) {
    in.time_s = i / 30.0;
    const Steer s = f.update(in);
    turned_left |= s.turn > 0;
    turned_right |= s.turn < 0;
    gave_up = !s.line_seen;
  }
  EXPECT_TRUE(gave_up);
  EXPECT_TRUE(turned_left);
  EXPECT_TRUE(turned_right);
}

}  // namespace
}  // namespace robocop::control
