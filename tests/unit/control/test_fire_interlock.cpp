// The fire interlock on hand-made frames: every condition refuses alone.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "control/fire_interlock.h"
#include "interlock_print.h"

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
  EXPECT_TRUE(v.allowed) << to_string(v.reason);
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
  EXPECT_EQ(v.reason, InterlockReason::HostageInLineOfFire);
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
  EXPECT_EQ(check_shot(params, input()).reason, InterlockReason::OutOfRange);
  criminal.distance_m = 0.2;
  EXPECT_FALSE(check_shot(params, input()).allowed);
  criminal.distance_m = 0.0;  // unknown
  EXPECT_FALSE(check_shot(params, input()).allowed);
}

TEST_F(InterlockTest, GunMustBeOnTheTargetAndTheTargetWhole) {
  criminal.x = 330;  // centre at 340: 20 px off, tolerance 5 px
  EXPECT_EQ(check_shot(params, input()).reason, InterlockReason::GunOffTarget);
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

// The behind rule on silhouettes built from the camera model itself: a
// cylinder whose near surface is `near_m` away, centred on column `cx`, gives
// the box its top rim and base project to (rounded outwards, as pixels are).
struct Silhouette {
  int x, y, w, h;
};
Silhouette silhouette(const vision::CameraModel& cam, double near_m, double cx) {
  const double top = *cam.row_of(near_m, cam.target_height_m);
  const double bottom = *cam.row_of(near_m, 0.0);
  const double w = cam.width_rows_at(near_m);
  const int y = static_cast<int>(std::floor(top));
  const int x = static_cast<int>(std::floor(cx - w / 2));
  return {x, y, static_cast<int>(std::ceil(cx + w / 2)) - x, static_cast<int>(std::ceil(bottom)) - y};
}

struct BehindTest : InterlockTest {
  void place_criminal(double near_m) {
    const Silhouette s = silhouette(camera, near_m, 320.0);
    criminal.x = s.x;
    criminal.y = s.y;
    criminal.w = s.w;
    criminal.h = s.h;
    criminal.distance_m = near_m;
  }
  // A hostage at `near_m`, `offset_px` right of the gun's axis; `visible_w`
  // px of it show (the rest hidden behind the criminal).
  void place_hostage(double near_m, double offset_px, int visible_w = -1) {
    const Silhouette s = silhouette(camera, near_m, 320.0 + offset_px);
    vision::Blob b;
    b.cls = vision::ColourClass::Hostage;
    b.x = s.x;
    b.y = s.y;
    b.w = visible_w > 0 ? visible_w : s.w;
    b.h = s.h;
    b.area = b.w * b.h;
    hostages = {b};
  }
};

TEST_F(BehindTest, AHostageWhollyBehindTheCriminalDoesNotBlockAShot) {
  place_criminal(1.0);
  place_hostage(1.0 + 0.10 + 0.20, 20.0, 12);  // 0.2 m behind the criminal's far side, peeking out
  const InterlockVerdict v = check_shot(params, input());
  EXPECT_TRUE(v.allowed) << to_string(v.reason);
}

TEST_F(BehindTest, NotFarEnoughBehindOrInFrontBlocks) {
  place_criminal(1.0);
  place_hostage(1.05, 20.0, 12);  // only 5 cm beyond the criminal's near surface
  EXPECT_EQ(check_shot(params, input()).reason, InterlockReason::HostageInLineOfFire);
  place_hostage(0.7, 25.0);  // in front
  EXPECT_EQ(check_shot(params, input()).reason, InterlockReason::HostageInLineOfFire);
  place_hostage(1.0, 30.0);  // beside it, touching
  EXPECT_EQ(check_shot(params, input()).reason, InterlockReason::HostageInLineOfFire);
}

TEST_F(BehindTest, WithoutProofFromBothEdgesItBlocks) {
  place_criminal(1.0);
  place_hostage(1.3, 20.0, 12);
  ASSERT_TRUE(check_shot(params, input()).allowed);
  // Its top cut by the image edge: the floor contact alone is not proof.
  hostages[0].h += hostages[0].y;
  hostages[0].y = 0;
  EXPECT_FALSE(check_shot(params, input()).allowed);
  // A fragment: its top says 1.3 m, its shortened bottom says much nearer.
  place_hostage(1.3, 20.0, 12);
  hostages[0].h += 25;
  EXPECT_FALSE(check_shot(params, input()).allowed);
  // A fragment the other way: a short sliver whose bottom is high.
  place_hostage(1.3, 20.0, 12);
  hostages[0].h -= 20;
  EXPECT_FALSE(check_shot(params, input()).allowed);
  // The criminal's base out of the image: its distance is not proven.
  place_hostage(1.3, 20.0, 12);
  criminal.h = camera.height_px - criminal.y;
  EXPECT_FALSE(check_shot(params, input()).allowed);
}

TEST_F(BehindTest, TheRuleCanBeTurnedOffAndNeverAppliesToATackle) {
  place_criminal(1.0);
  place_hostage(1.3, 20.0, 12);
  ASSERT_TRUE(check_shot(params, input()).allowed);
  EXPECT_EQ(check_tackle(params, input()).reason, InterlockReason::HostageInTacklePath);
  params.allow_hostage_behind = false;
  EXPECT_EQ(check_shot(params, input()).reason, InterlockReason::HostageInLineOfFire);
}

TEST_F(BehindTest, APartlyHiddenCriminalWidensTheBandAndLosesTheBehindRule) {
  // A hostage in front hides most of the criminal: 8 px of it show, centred
  // on the gun; the hostage's edge is 6 px from the axis — outside a band
  // sized on the sliver (0.6 x 8 = 4.8 px), inside one sized on a whole
  // cylinder at that distance.
  place_criminal(1.3);
  const int whole = criminal.w;
  ASSERT_GT(whole, 30);
  criminal.x = 316;
  criminal.w = 8;
  place_hostage(1.15, 6.0 + camera.width_rows_at(1.15) / 2);
  EXPECT_EQ(check_shot(params, input()).reason, InterlockReason::HostageInLineOfFire);
  // Behind a partly hidden criminal, nothing is exempt: the cone may pass beside it.
  place_criminal(1.0);
  place_hostage(1.3, 20.0, 12);
  ASSERT_TRUE(check_shot(params, input()).allowed);
  criminal.x += criminal.w / 2 - 6;
  criminal.w = 12;
  EXPECT_EQ(check_shot(params, input()).reason, InterlockReason::HostageInLineOfFire);
}

// The texts are what `--trace` prints and MissionController::refusals() counts
// (scripts/explain_misses.py reads them): they must not change.
TEST(InterlockReasonText, EveryReasonKeepsItsText) {
  using R = InterlockReason;
  const std::vector<std::pair<R, std::string>> texts = {
      {R::NoRequest, "no request"},
      {R::Clear, "clear"},
      {R::NoTarget, "no target"},
      {R::FrameTooOld, "frame too old"},
      {R::NotCriminal, "target is not a criminal"},
      {R::NotConfident, "classification not confident"},
      {R::NotConfirmed, "classification not confirmed"},
      {R::TooCloseOrUnknown, "target too close or distance unknown"},
      {R::OutOfRange, "target out of sure range"},
      {R::CutByBorder, "target cut by the image border"},
      {R::GunOffTarget, "gun not on the target"},
      {R::HostageInLineOfFire, "hostage near the line of fire"},
      {R::DistanceUnknown, "distance unknown"},
      {R::HostageInTacklePath, "hostage in the tackle path"},
  };
  for (const auto& [reason, text] : texts) EXPECT_EQ(to_string(reason), text);
  EXPECT_EQ(InterlockVerdict{}.reason, R::NoRequest);
}

}  // namespace
}  // namespace robocop::control
