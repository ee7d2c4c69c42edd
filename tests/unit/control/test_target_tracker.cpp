// The target tracker: detections become floor points in the odometry frame
// and join tracks by position and kind.
#include <gtest/gtest.h>

#include <vector>

#include "control/target_tracker.h"

namespace robocop::control {
namespace {

vision::Target detection(vision::ColourClass kind, double bearing_rad, double distance_m) {
  vision::Target t;
  t.kind = kind;
  t.bearing_rad = bearing_rad;
  t.distance_m = distance_m;
  return t;
}

// A criminal and a hostage 0.12 m apart (closer than the 0.15 m association
// radius), seen together frame after frame: two tracks, each of one kind, so
// the criminal stays a confirmed criminal.
TEST(TargetTracker, CriminalBesideAHostageKeepsItsOwnTrack) {
  TargetTracker tracker;
  const robot::Pose pose{0.0, 0.0, 0.0};
  for (int frame = 0; frame < 10; ++frame) {
    const std::vector<vision::Target> seen{detection(vision::ColourClass::Criminal, 0.00, 1.00),
                                           detection(vision::ColourClass::Hostage, 0.12, 1.00)};
    tracker.observe(pose, seen, frame / 30.0);
  }
  ASSERT_EQ(tracker.tracks().size(), 2u);
  int criminals = 0;
  for (const Track& t : tracker.tracks()) {
    EXPECT_EQ(t.views, 10);
    if (tracker.confirmed_criminal(t)) {
      ++criminals;
      EXPECT_EQ(t.hostage_votes, 0);
      EXPECT_NEAR(t.position_m.x, 1.08, 1e-9);  // camera 0.08 m ahead of the axle
      EXPECT_NEAR(t.position_m.y, 0.0, 1e-9);
    } else {
      EXPECT_TRUE(t.is_hostage());
      EXPECT_EQ(t.criminal_votes, 0);
    }
  }
  EXPECT_EQ(criminals, 1);
}

// A detection of the other kind that falls almost on a track (closer than two
// cylinders can stand) is a misclassification: it votes against that track,
// and enough of them take away the criminal's confirmation.
TEST(TargetTracker, MisclassificationOnTheSameSpotVotesAgainst) {
  TargetTracker tracker;
  const robot::Pose pose{0.0, 0.0, 0.0};
  for (int frame = 0; frame < 7; ++frame) {
    const std::vector<vision::Target> seen{detection(vision::ColourClass::Criminal, 0.0, 1.0)};
    tracker.observe(pose, seen, frame / 30.0);
  }
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_TRUE(tracker.confirmed_criminal(tracker.tracks()[0]));
  const std::vector<vision::Target> wrong{detection(vision::ColourClass::Hostage, 0.0, 1.02)};
  tracker.observe(pose, wrong, 1.0);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].hostage_votes, 1);
  EXPECT_FALSE(tracker.confirmed_criminal(tracker.tracks()[0]));  // 7 criminal votes < 8 × 1 hostage vote
}

}  // namespace
}  // namespace robocop::control
