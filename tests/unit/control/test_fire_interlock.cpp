// The fire interlock on hand-made frames: every condition refuses alone.
#include <gtest/gtest.h>

#include <vector>

#include "control/fire_interlock.h"

namespace robocop::control {
namespace {

struct InterlockTest : ::testing::Test {
  vision::CameraModel camera;  // 640 x 480
  InterlockParams params;
  vision::Target criminal;
  std::vector<vision::Blob> hostages;

  void SetUp() override {
    criminal.kind = vision::ColourClass::Criminal;
    criminal.x = 310;  // centred on the gun's axis (column 320)
    criminal.w = 20;
    criminal.y = 200;
    criminal.h = 50;
    criminal.confidence = 0.9;
    criminal.distance_m = 1.2;
  }
  InterlockInput input(int confirmations = 4, double age = 0.02) {
    InterlockInput in;
    in.frame_age_s = age;
    in.aim = &criminal;
    in.confirmations = confirmations;
    in.hostage_blobs = hostages;
    in.camera = &camera;
    return in;
  }
  static vision::Blob hostage_at(int x, int w, int area = 400) {
    vision::Blob b;
    b.cls = vision::ColourClass::Hostage;
    b.x = x;
    b.w = w;
    b.y = 190;
    b.h = 60;
    b.area = area;
    return b;
  }
};

TEST_F(InterlockTest, ClearShotIsAllowed) {
  const InterlockVerdict v = check_shot(params, input());
  EXPECT_TRUE(v.allowed) << v.reason;
}

TEST_F(InterlockTest, HostageInFrontBehindOrTouchingBlocks) {
  // In front: a bigger blob covering the criminal's columns.
  hostages = {hostage_at(300, 40)};
  EXPECT_FALSE(check_shot(params, input()).allowed);
  // Behind: a smaller blob peeking out beside it.
  hostages = {hostage_at(326, 10, 120)};
  EXPECT_FALSE(check_shot(params, input()).allowed);
  // Touching on the left: its right edge at the criminal's left edge.
  hostages = {hostage_at(290, 20)};
  const InterlockVerdict v = check_shot(params, input());
  EXPECT_FALSE(v.allowed);
  EXPECT_STREQ(v.reason, "hostage near the line of fire");
  // Well to the side: allowed.
  hostages = {hostage_at(400, 20)};
  EXPECT_TRUE(check_shot(params, input()).allowed);
}

TEST_F(InterlockTest, EvenATinyHostageSliverBlocks) {
  hostages = {hostage_at(331, 2, 6)};
  EXPECT_FALSE(check_shot(params, input()).allowed);
}

TEST_F(InterlockTest, UnconfirmedStaleOrMissingRefuse) {
  EXPECT_FALSE(check_shot(params, input(3)).allowed);
  EXPECT_FALSE(check_shot(params, input(4, 0.5)).allowed);
  InterlockInput none = input();
  none.aim = nullptr;
  EXPECT_FALSE(check_shot(params, none).allowed);
}

TEST_F(InterlockTest, NotACriminalOrNotConfidentRefuses) {
  criminal.kind = vision::ColourClass::Hostage;
  EXPECT_FALSE(check_shot(params, input()).allowed);
  criminal.kind = vision::ColourClass::Criminal;
  criminal.confidence = 0.1;
  EXPECT_FALSE(check_shot(params, input()).allowed);
}

TEST_F(InterlockTest, OutOfRangeRefuses) {
  criminal.distance_m = 2.2;
  EXPECT_STREQ(check_shot(params, input()).reason, "target out of sure range");
  criminal.distance_m = 0.2;
  EXPECT_FALSE(check_shot(params, input()).allowed);
  criminal.distance_m = 0.0;  // unknown
  EXPECT_FALSE(check_shot(params, input()).allowed);
}

TEST_F(InterlockTest, GunMustBeOnTheTargetAndTheTargetWhole) {
  criminal.x = 330;  // centre at 340: 20 px off, tolerance 5 px
  EXPECT_STREQ(check_shot(params, input()).reason, "gun not on the target");
  criminal.x = 0;
  criminal.w = 640;
  EXPECT_FALSE(check_shot(params, input()).allowed);
}

TEST_F(InterlockTest, TackleNeedsAClearPath) {
  EXPECT_TRUE(check_tackle(params, input()).allowed);
  // At 1.2 m the 0.2 m body spans ~92 px: a hostage 40 px aside is in its way.
  hostages = {hostage_at(360, 20)};
  EXPECT_FALSE(check_tackle(params, input()).allowed);
  EXPECT_TRUE(check_shot(params, input()).allowed);  // but not in the line of fire
}

}  // namespace
}  // namespace robocop::control
