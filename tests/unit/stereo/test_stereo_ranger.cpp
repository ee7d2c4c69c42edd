// StereoRanger on pairs the simulator renders, and the matcher on boxes whose
// answer is known: each cylinder ranged where it stands, one-to-one; a target
// with no true partner unmatched, not matched to a neighbour; degenerate pairs
// (the same frame twice, the frames swapped) unranged, never a number.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <stdexcept>

#include "rendered_pair.h"
#include "stereo/matching.h"
#include "stereo/stereo_ranger.h"
#include "vision/colour_model.h"

namespace robocop::stereo {
namespace {

StereoRanger ranger_for(const testing::RenderedPair& p) {
  return StereoRanger(rig_of_camera(p.robot.camera), p.robot, vision::default_colours());
}

TEST(StereoRanger, RangesEachRenderedCylinderWhereItStands) {
  const std::vector<testing::Placed> placed = {{0.8, 0.25}, {1.6, -0.3, sim::TargetKind::Hostage}, {2.9, 0.6}};
  const testing::RenderedPair p = testing::render_pair(placed);
  StereoRanger ranger = ranger_for(p);
  const auto got = ranger.process(p.left, p.right);
  ASSERT_EQ(got.size(), placed.size());
  for (const RangedTarget& t : got) {
    ASSERT_TRUE(t.ranged) << t.why;
    // Its truth: the cylinder at the nearest bearing.
    const auto off = [&](const testing::Placed& c) { return std::abs(std::atan2(c.left_m, c.forward_m) - t.target.bearing_rad); };
    const testing::Placed& truth = *std::min_element(placed.begin(), placed.end(), [&](const auto& a, const auto& b) {
      return off(a) < off(b);
    });
    // Measured on this scene: 0.2 % at 0.8 and 1.6 m, 2.6 % (2.7 sigma) at 2.9 m, where the lit far
    // wall shows through the box's margins; asserted within 4 sigma (and 3 % of the distance).
    std::printf("%.2f m: ranged %.4f m (sigma %.4f), left %.4f m (true %.2f)\n", truth.forward_m, t.forward_m,
                t.sigma_forward_m, t.left_m, truth.left_m);
    EXPECT_LE(std::abs(t.forward_m - truth.forward_m), 4.0 * t.sigma_forward_m) << truth.forward_m;
    EXPECT_NEAR(t.forward_m / truth.forward_m, 1.0, 0.03) << truth.forward_m;
    EXPECT_NEAR(t.left_m, truth.left_m, 0.03 * truth.forward_m);
    EXPECT_GT(t.sigma_forward_m, 0.0);
    EXPECT_LT(t.sigma_forward_m, 0.02 * truth.forward_m);
  }
}

TEST(StereoRanger, DegeneratePairsAreUnranged) {
  const testing::RenderedPair p = testing::render_pair({{1.0, 0.2}, {2.0, -0.3}});
  StereoRanger ranger = ranger_for(p);
  for (const auto& [left, right] : {std::pair{&p.left, &p.left}, {&p.right, &p.left}}) {
    const auto got = ranger.process(*left, *right);
    EXPECT_EQ(got.size(), 2u);
    for (const RangedTarget& t : got) {
      EXPECT_FALSE(t.ranged) << t.p_m;  // zero disparity; swapped: negative
      EXPECT_STRNE(t.why, "");
    }
  }
  cv::Mat small(240, 320, CV_8UC3, cv::Scalar(0, 0, 0));
  EXPECT_THROW(ranger.process(p.left, small), std::invalid_argument);
}

TEST(StereoRanger, ACylinderCutByTheRightImagesBorderIsRangedRightOrNotAtAll) {
  // At 1.5 m the left eye sees it whole near its left border; the right eye sees it 22 px farther left, cut.
  const testing::RenderedPair p = testing::render_pair({{1.5, 0.78}});
  StereoRanger ranger = ranger_for(p);
  const auto got = ranger.process(p.left, p.right);
  ASSERT_EQ(got.size(), 1u);
  std::printf("cut: ranged %d (%s) %.4f m\n", got[0].ranged, got[0].why, got[0].forward_m);
  if (got[0].ranged) {
    EXPECT_NEAR(got[0].forward_m / 1.5, 1.0, 0.03);
  }
  ASSERT_FALSE(ranger.right_targets().empty());
  EXPECT_LE(ranger.right_targets()[0].x, 0);  // really cut
}

// Measured: 1.0005 m and 2.475 m (1.3 sigma) through the calibration; the tutorial's form on the
// centroids 1.012 m and 2.514 m.
TEST(StereoRanger, AVergedRigRenderedBySimulatorIsRangedByItsCalibration) {
  // The right eye turned 2° towards the left one's axis, level cameras: the tutorial's Case 2a.
  constexpr double kVerge = 2.0 * 3.14159265358979 / 180.0;
  const std::vector<testing::Placed> placed = {{1.0, 0.1}, {2.5, -0.2, sim::TargetKind::Hostage}};
  const testing::RenderedPair p = testing::render_pair(placed, 4, kVerge, 0.0);
  StereoCalibration c = rig_of_camera(p.robot.camera);
  c.r = rig_rotation(kVerge, 0.0, 0.0);
  c.t = -(c.r * cv::Vec3d(p.robot.camera.baseline_m, 0, 0));
  StereoRanger ranger(c, p.robot, vision::default_colours());
  const auto got = ranger.process(p.left, p.right);
  ASSERT_EQ(got.size(), 2u);
  const double f = c.k_left(0, 0), cx = c.k_left(0, 2);
  for (const RangedTarget& t : got) {
    ASSERT_TRUE(t.ranged) << t.why;
    const double want = t.target.kind == vision::ColourClass::Hostage ? 2.5 : 1.0;
    std::printf("verged %.1f m: rectified and ranged %.4f m (sigma %.4f)", want, t.forward_m, t.sigma_forward_m);
    EXPECT_LE(std::abs(t.forward_m - want), 4.0 * t.sigma_forward_m);
    // The tutorial's verged form on the centroids (whole pixels): within its paraxial error and a pixel's.
    const vision::Target& r = ranger.right_targets()[static_cast<std::size_t>(t.right)];
    const Range tut = triangulate_verged({t.target.cx - 0.5 - cx, 0.0}, r.cx - 0.5 - cx, 0.06, f, kVerge);
    ASSERT_TRUE(tut.ranged);
    std::printf(", the tutorial's form on the centroids %.4f m\n", tut.p.z);
    EXPECT_NEAR(tut.p.z / want, 1.0, 0.03);
  }
  // The same frames taken as a parallel rig are ranged wrong by far more: the verge matters.
  StereoRanger parallel(rig_of_camera(p.robot.camera), p.robot, vision::default_colours());
  for (const RangedTarget& t : parallel.process(p.left, p.right))
    if (t.ranged && t.target.kind == vision::ColourClass::Hostage) {
      EXPECT_GT(std::abs(t.forward_m - 2.5), 0.3);
    }
}

RectifiedTarget box(double cx, double cy, double w, double h, double mono_m = 0.0,
                    vision::ColourClass kind = vision::ColourClass::Criminal) {
  RectifiedTarget t;
  t.kind = kind;
  t.x0 = cx - w / 2;
  t.x1 = cx + w / 2;
  t.y0 = cy - h / 2;
  t.y1 = cy + h / 2;
  t.cx = cx;
  t.cy = cy;
  t.mono_distance_m = mono_m;
  return t;
}

constexpr double kBf = 0.06 * 554.256;  // b·f [m·px]: 1 m is 33.3 px of disparity

TEST(Matching, OneToOneAndTheUnseenIsNotMatchedToANeighbour) {
  // A at 1 m (d = 33.3 px) in both; B at 1 m beside it in the left image only.
  const std::vector<RectifiedTarget> right = {box(300, 240, 55, 139)};
  for (const double b_x : {270.0, 420.0}) {  // B left of A (negative disparity to A'), and right of it
    const std::vector<RectifiedTarget> left = {box(333.3, 240, 55, 139, 1.0), box(b_x, 241, 55, 139, 1.0)};
    const auto m = match_targets(left, right, kBf, {});
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m[0].left, 0);
    EXPECT_NEAR(m[0].disparity_px, 33.3, 1e-9);
  }
  // With no known-height distance, B right of A could pass as A at 0.27 m; A's better match still wins.
  const std::vector<RectifiedTarget> left = {box(333.3, 240, 55, 139), box(420, 241, 55, 139)};
  const auto m = match_targets(left, right, kBf, {});
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].left, 0);
}

TEST(Matching, ClassRowsSizeAndRangeMustAgree) {
  const RectifiedTarget l = box(333.3, 240, 55, 139, 1.0);
  const auto matched = [&](const RectifiedTarget& r) { return !match_targets({&l, 1}, {&r, 1}, kBf, {}).empty(); };
  EXPECT_TRUE(matched(box(300, 240, 55, 139)));
  EXPECT_FALSE(matched(box(300, 240, 55, 139, 0.0, vision::ColourClass::Hostage)));  // another class
  EXPECT_FALSE(matched(box(300, 255, 55, 139)));   // 15 px off its row: tolerance 3 + 6 % of 139 = 11.3 px
  EXPECT_FALSE(matched(box(300, 240, 40, 100)));   // 28 % shorter: ratio 1.39 > 1.3
  EXPECT_FALSE(matched(box(340, 240, 55, 139)));   // negative disparity
  EXPECT_FALSE(matched(box(333.3, 240, 55, 139))); // zero
  EXPECT_FALSE(matched(box(318, 240, 55, 139)));   // 15.3 px: 2.2 m, the known height says 1 m
}

}  // namespace
}  // namespace robocop::stereo
