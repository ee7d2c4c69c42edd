// Frames along the line: the same frames for the same seed, the camera on the
// line, and per-target ground truth that matches the label image.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/arena_generator.h"
#include "sim/frame_sampler.h"

namespace robocop::sim {
namespace {

FrameSampler make_sampler(std::uint64_t seed) {
  GeneratorOptions go;
  go.rooms = 2;
  return FrameSampler(generate_arena(5, go), {320, 240, 30.0, seed});
}

TEST(FrameSampler, SameSeedSameFrames) {
  FrameSampler a = make_sampler(3), b = make_sampler(3), other = make_sampler(4);
  SampledFrame fa, fb, fo;
  for (int i = 0; i < 3; ++i) {
    a.next(fa);
    b.next(fb);
    other.next(fo);
    EXPECT_EQ(cv::norm(fa.bgr, fb.bgr, cv::NORM_INF), 0.0) << "frame " << i;
    EXPECT_EQ(cv::norm(fa.labels, fb.labels, cv::NORM_INF), 0.0) << "frame " << i;
    EXPECT_NE(fa.pose.x_m, fo.pose.x_m) << "another seed, other poses";
  }
}

TEST(FrameSampler, CameraOnTheLineFacingAlongItWithinTheYaw) {
  FrameSampler sampler = make_sampler(8);
  const auto& pts = sampler.world().line().points;
  SampledFrame frame;
  for (int i = 0; i < 20; ++i) {
    sampler.next(frame);
    // The pose is a line point; the heading is that of the segment leaving
    // it, ± 30°.
    std::size_t k = 0;
    while (k + 1 < pts.size() && (pts[k].x != frame.pose.x_m || pts[k].y != frame.pose.y_m)) ++k;
    ASSERT_LT(k + 1, pts.size()) << "frame " << i << " is not on a line point";
    const double along = std::atan2(pts[k + 1].y - pts[k].y, pts[k + 1].x - pts[k].x);
    const double yaw = std::remainder(frame.pose.theta_rad - along, 2 * std::numbers::pi);
    EXPECT_LE(std::abs(yaw), 30.0 * std::numbers::pi / 180.0) << "frame " << i;
  }
}

TEST(FrameSampler, TruthCountsAndBoxesTheLabels) {
  FrameSampler sampler = make_sampler(2);
  const std::size_t n = sampler.world().targets().size();
  ASSERT_GT(n, 0u);
  EXPECT_EQ(sampler.robot().camera.width_px, 320);
  EXPECT_EQ(sampler.robot().camera.height_px, 240);
  EXPECT_EQ(sampler.robot().course.target_height_m, sampler.world().arena().target_height_m);
  SampledFrame frame;
  int seen = 0;
  for (int f = 0; f < 30; ++f) {
    sampler.next(frame);
    ASSERT_EQ(frame.targets.size(), n);
    int all = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const cv::Mat mine = frame.labels == static_cast<int>(i + 1);
      const TargetTruth& t = frame.targets[i];
      EXPECT_EQ(t.kind, sampler.world().targets()[i].target.kind);
      EXPECT_EQ(t.pixels, cv::countNonZero(mine)) << "target " << i;
      all += t.pixels;
      if (t.pixels == 0) {
        EXPECT_TRUE(t.box_px.empty());
        continue;
      }
      ++seen;
      EXPECT_EQ(t.box_px, cv::boundingRect(mine)) << "target " << i;
    }
    EXPECT_EQ(frame.target_pixels(), all);
    EXPECT_EQ(all, cv::countNonZero(frame.labels));
  }
  EXPECT_GT(seen, 0) << "no target in view in 30 frames";
}

}  // namespace
}  // namespace robocop::sim
