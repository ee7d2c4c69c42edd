// The tutorial's 4-group algorithm on drawn 320×240 binary images. With the
// default band (lower half, rows 120..239, strips of 6 rows) the portions are
// rows 237, 231, …, 123: group 0 (bottom) rows 237..213, group 1 207..183,
// group 2 177..153, group 3 147..123; the image centre is x = 160 and the
// half-width 160 px.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "control/line_tutorial.h"

namespace {

using namespace robocop::control;

cv::Mat blank() { return cv::Mat(240, 320, CV_8UC1, cv::Scalar(0)); }

// A vertical band of `width` px centred on x, from row y0 to the bottom.
cv::Mat band(double x, int y0 = 0, int width = 20) {
  cv::Mat m = blank();
  const int x0 = static_cast<int>(x - width / 2.0);
  cv::rectangle(m, cv::Rect(x0, y0, width, 240 - y0), cv::Scalar(255), cv::FILLED);
  return m;
}

TEST(TutorialLine, RowsAreTheDocumentedPortions) {
  const auto r = analyse_tutorial_line(blank(), {});
  EXPECT_EQ(r.rows[0], 237);
  EXPECT_EQ(r.rows[4], 213);
  EXPECT_EQ(r.rows[5], 207);
  EXPECT_EQ(r.rows[19], 123);
  for (int i = 1; i < kTutorialPortions; ++i) EXPECT_LT(r.rows[static_cast<std::size_t>(i)], r.rows[static_cast<std::size_t>(i - 1)]);
}

TEST(TutorialLine, StraightCentredGoesForward) {
  const auto r = analyse_tutorial_line(band(160), {});
  for (int g = 0; g < kTutorialGroups; ++g) {
    ASSERT_TRUE(r.centres[static_cast<std::size_t>(g)].has_value()) << g;
    EXPECT_DOUBLE_EQ(*r.centres[static_cast<std::size_t>(g)], 160.0);  // pixels 150..169: centre 160
    EXPECT_EQ(r.portions[static_cast<std::size_t>(g)], 5);
  }
  EXPECT_EQ(r.decision, TutorialDecision::Forward);
  EXPECT_EQ(r.rule, TutorialRule::Centred);
  EXPECT_DOUBLE_EQ(r.error, 0.0);
}

TEST(TutorialLine, OffsetLeftTurnsLeftAndRightTurnsRight) {
  const auto l = analyse_tutorial_line(band(60), {});
  EXPECT_EQ(l.decision, TutorialDecision::Left);
  EXPECT_EQ(l.rule, TutorialRule::BottomDeviation);
  EXPECT_NEAR(l.error, (160.0 - 60.0) / 160.0, 1e-9);
  const auto r = analyse_tutorial_line(band(260), {});
  EXPECT_EQ(r.decision, TutorialDecision::Right);
  EXPECT_EQ(r.rule, TutorialRule::BottomDeviation);
  EXPECT_NEAR(r.error, -100.0 / 160.0, 1e-9);
  // Within threshold 1 (0.25 · 160 = 40 px) and straight: forward.
  EXPECT_EQ(analyse_tutorial_line(band(190), {}).decision, TutorialDecision::Forward);
}

TEST(TutorialLine, CurveWhereTheSecondGroupDeviatesTurns) {
  // Straight up the middle to row 215, then bending left at 3 px per row: the
  // bottom group stays centred (e0 < threshold 1), the second group's centre
  // lies ~60 px left of it (e1 ≈ 0.37 > threshold 2 = 0.15).
  cv::Mat m = blank();
  cv::line(m, {160, 239}, {160, 215}, cv::Scalar(255), 20);
  cv::line(m, {160, 215}, {160 - 3 * 100, 115}, cv::Scalar(255), 20);
  const auto r = analyse_tutorial_line(m, {});
  ASSERT_TRUE(r.centres[0] && r.centres[1]);
  EXPECT_LT(std::abs(r.error), 0.25);
  EXPECT_GT(r.second_error, 0.15);
  EXPECT_EQ(r.rule, TutorialRule::SecondDeviation);
  EXPECT_EQ(r.decision, TutorialDecision::Left);
  // Mirrored: right.
  cv::Mat f;
  cv::flip(m, f, 1);
  const auto rr = analyse_tutorial_line(f, {});
  EXPECT_EQ(rr.rule, TutorialRule::SecondDeviation);
  EXPECT_EQ(rr.decision, TutorialDecision::Right);
}

TEST(TutorialLine, UpperGroupsEmptyTurnsTowardTheBottomsSide) {
  // Road only in the bottom group (rows ≥ 210), 30 px left of centre: e0 =
  // 0.19 is within threshold 1 but outside the dead band (0.1).
  const auto l = analyse_tutorial_line(band(130, 210), {});
  EXPECT_FALSE(l.centres[1].has_value());
  EXPECT_EQ(l.rule, TutorialRule::UpperLost);
  EXPECT_EQ(l.decision, TutorialDecision::Left);
  const auto r = analyse_tutorial_line(band(190, 210), {});
  EXPECT_EQ(r.rule, TutorialRule::UpperLost);
  EXPECT_EQ(r.decision, TutorialDecision::Right);
  // Road in groups 0 and 1 only (rows ≥ 185), right of centre: the upper groups are lost.
  const auto two = analyse_tutorial_line(band(195, 185), {});
  ASSERT_TRUE(two.centres[1].has_value());
  EXPECT_FALSE(two.centres[2].has_value());
  EXPECT_EQ(two.rule, TutorialRule::UpperLost);
  EXPECT_EQ(two.decision, TutorialDecision::Right);
  // Dead ahead (the line ends ahead): forward.
  const auto ahead = analyse_tutorial_line(band(160, 210), {});
  EXPECT_EQ(ahead.rule, TutorialRule::UpperLost);
  EXPECT_EQ(ahead.decision, TutorialDecision::Forward);
}

TEST(TutorialLine, NoLineReverses) {
  const auto r = analyse_tutorial_line(blank(), {});
  EXPECT_EQ(r.decision, TutorialDecision::Reverse);
  EXPECT_EQ(r.rule, TutorialRule::NoRoad);
  for (const auto& c : r.centres) EXPECT_FALSE(c.has_value());
  // Road only above the band (rows < 110): still nothing at the bottom.
  cv::Mat top = blank();
  cv::rectangle(top, cv::Rect(150, 0, 20, 110), cv::Scalar(255), cv::FILLED);
  EXPECT_EQ(analyse_tutorial_line(top, {}).decision, TutorialDecision::Reverse);
}

TEST(TutorialLine, ShortRunsAreNoise) {
  // Specks of 1..3 px everywhere (below min_run_px = 4) are not road.
  cv::Mat m = blank();
  for (int y = 0; y < 240; y += 3)
    for (int x = (y * 7) % 11; x + 3 < 320; x += 11) cv::line(m, {x, y}, {x + (x % 3), y}, cv::Scalar(255));
  EXPECT_EQ(analyse_tutorial_line(m, {}).decision, TutorialDecision::Reverse);
  // With a centred line added, the specks do not move its centres.
  cv::rectangle(m, cv::Rect(150, 0, 20, 240), cv::Scalar(255), cv::FILLED);
  const auto r = analyse_tutorial_line(m, {});
  EXPECT_EQ(r.decision, TutorialDecision::Forward);
  ASSERT_TRUE(r.centres[0].has_value());
  EXPECT_NEAR(*r.centres[0], 160.0, 1.5);
}

TEST(TutorialLine, BadMaskThrows) {
  EXPECT_THROW(analyse_tutorial_line(cv::Mat(), {}), std::invalid_argument);
  EXPECT_THROW(analyse_tutorial_line(cv::Mat(240, 320, CV_8UC3, cv::Scalar(0)), {}), std::invalid_argument);
  EXPECT_THROW(analyse_tutorial_line(cv::Mat(30, 320, CV_8UC1, cv::Scalar(0)), {}), std::invalid_argument);
}

TEST(TutorialFollower, MapsDecisionsToDiscreteSteers) {
  TutorialLineFollower f;
  LineInput in;
  const cv::Mat centred = band(160), left = band(60), none = blank();
  in.line_mask = &centred;
  Steer s = f.update(in);
  EXPECT_TRUE(s.line_seen);
  EXPECT_DOUBLE_EQ(s.forward, 1.0);
  EXPECT_DOUBLE_EQ(s.turn, 0.0);
  in.line_mask = &left;
  s = f.update(in);
  EXPECT_GT(s.turn, 0.0);
  EXPECT_LT(s.forward, 1.0);
  // No new frame: the last steer is repeated.
  in.line_mask = nullptr;
  EXPECT_DOUBLE_EQ(f.update(in).turn, s.turn);
  in.line_mask = &none;
  s = f.update(in);
  EXPECT_FALSE(s.line_seen);
  EXPECT_LT(s.forward, 0.0);
  EXPECT_DOUBLE_EQ(s.turn, 0.0);
}

}  // namespace
