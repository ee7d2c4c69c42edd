// The fast renderer (camera_renderer.h) against the reference
// (reference_renderer.h): over frames across darkness, distance along the
// line, the wide variety's looks (paints, glossy highlights, floor sheen,
// sRGB, auto exposure and white balance, JPEG, motion blur) and the camera's
// geometry (off-centre intrinsics, a distorting lens, a stereo eye), at most
// 0.1 % of the 8-bit values may differ by more than one level, and the labels
// agree on 99.9 % of pixels. Both renderers draw the same noise, so the
// frames are compared with the noise on as well as off.
#include <gtest/gtest.h>

#include <cstdio>

#include <opencv2/core.hpp>

#include "sim/arena_generator.h"
#include "sim/arena_variety.h"
#include "sim/camera_renderer.h"
#include "sim/reference_renderer.h"

namespace robocop::sim {
namespace {

// The bar: ±1 level on at least 99.9 % of the values.
constexpr double kMaxShareBeyondOneLevel = 0.001;
constexpr double kMinLabelAgreement = 0.999;

struct Tally {
  double values = 0, beyond = 0, differ = 0, pixels = 0, labels_equal = 0, level_sum = 0;
};

// Frames along the line (from a quarter to three quarters of it, facing along
// it), `frames` at each point so that auto exposure moves; `yaw` for the blur.
void compare_along_line(const Arena& arena, Tally& tally, double eye_offset_m = 0.0, double yaw_radps = 0.0) {
  const World world(arena);
  std::vector<TargetInstance> targets;
  for (const FlatTarget& t : world.targets()) targets.push_back({t.target.position_m, t.target.kind, false, t.target.glossy});
  CameraRenderer fast(world, arena.robot.camera, eye_offset_m);
  ReferenceRenderer reference(world, arena.robot.camera, eye_offset_m);
  Rng rng_fast(5), rng_reference(5);
  cv::Mat a, b, la, lb;
  const auto& points = world.line().points;
  for (double at : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    const auto i = static_cast<size_t>(at * static_cast<double>(points.size() - 2));
    const Vec2 p = points[i], q = points[i + 1];
    const Pose pose{p.x, p.y, std::atan2(q.y - p.y, q.x - p.x)};
    for (int f = 0; f < 2; ++f) {
      fast.render(pose, targets, rng_fast, a, &la, yaw_radps);
      reference.render(pose, targets, rng_reference, b, &lb, yaw_radps);
      const double n = static_cast<double>(a.total() * 3);
      tally.values += n;
      tally.beyond += share_beyond(a, b, 1) * n;
      tally.differ += share_beyond(a, b, 0) * n;
      tally.level_sum += cv::sum(b)[0] + cv::sum(b)[1] + cv::sum(b)[2];
      tally.pixels += static_cast<double>(la.total());
      tally.labels_equal += static_cast<double>(cv::countNonZero(la == lb));
    }
  }
}

void expect_close(const Tally& t, const char* what) {
  const double beyond = t.beyond / t.values, labels = t.labels_equal / t.pixels;
  std::printf("%s: %.4f %% of values differ, %.4f %% by more than 1 level; labels agree on %.4f %%; mean %.1f\n",
              what, 100 * t.differ / t.values, 100 * beyond, 100 * labels, t.level_sum / t.values);
  EXPECT_GT(t.level_sum / t.values, 2.0) << what << ": frames too dark to tell anything";
  EXPECT_LE(beyond, kMaxShareBeyondOneLevel) << what;
  EXPECT_GE(labels, kMinLabelAgreement) << what;
}

Arena quiet(Arena a) {
  a.lighting.read_noise_dn = 0.0;
  a.lighting.shot_noise_gain = 0.0;
  return a;
}

TEST(RendererMatch, AcrossDarknessWithAndWithoutNoise) {
  Tally off, on;
  for (double ambient : {1.0, 0.5, 0.1, 0.0}) {
    Arena a = default_arena();
    a.lighting.ambient = ambient;
    compare_along_line(quiet(a), off);
    compare_along_line(a, on);
  }
  expect_close(off, "default arena, ambient 1..0, noise off");
  expect_close(on, "default arena, ambient 1..0, noise on");
}

TEST(RendererMatch, AcrossTheWideVariety) {
  Tally t;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    GeneratorOptions options;
    options.rooms = 2;
    options.ambient = 0.15 * static_cast<double>(seed - 1);
    Arena a = generate_arena(seed, options);
    apply_variety(a, Variety::Wide, seed);
    compare_along_line(quiet(a), t, 0.0, seed % 2 ? 0.0 : 1.5);
  }
  expect_close(t, "wide variety, 6 arenas");
}

TEST(RendererMatch, AcrossCameraGeometry) {
  Tally pinhole, distorted, stereo;
  Arena a = quiet(default_arena());
  compare_along_line(a, stereo, 0.03);
  robot::CameraParams& c = a.robot.camera;
  c.fx_px = 0.85 * c.width_px;
  c.fy_px = 0.86 * c.width_px;
  c.cx_px = 0.51 * c.width_px;
  c.cy_px = 0.48 * c.height_px;
  compare_along_line(a, pinhole);
  c.k1 = -0.25;
  c.k2 = 0.08;
  c.p1 = 0.001;
  compare_along_line(a, distorted);
  expect_close(stereo, "stereo eye 3 cm left");
  expect_close(pinhole, "off-centre pinhole intrinsics");
  expect_close(distorted, "distorting lens");
}

}  // namespace
}  // namespace robocop::sim
