// Perception on frames rendered by the simulator, scored against the
// renderer's per-pixel labels: a small version of `robocop vision-eval`
// (docs/vision.md has the 2200-frame table). Guards against regressions.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "common/rng.h"
#include "sim/arena_generator.h"
#include "sim/camera_renderer.h"
#include "sim/world.h"
#include "vision/evaluation.h"
#include "vision/perception.h"

using namespace robocop;

namespace {

vision::Score run(vision::ModelKind model, double ambient, int frames, std::uint64_t seed) {
  sim::GeneratorOptions go;
  go.rooms = 3;
  go.ambient = ambient;
  const sim::Arena arena = sim::generate_arena(seed, go);
  const sim::World world(arena);
  robot::CameraParams cam = arena.robot.camera;
  cam.width_px = 640;
  cam.height_px = 480;
  sim::CameraRenderer renderer(world, cam);
  vision::CameraModel cm;
  cm.hfov_deg = cam.hfov_deg;
  cm.height_m = cam.height_m;
  cm.tilt_deg = cam.tilt_deg;
  vision::Perception perception(vision::default_colours(model), cm);
  std::vector<sim::TargetInstance> targets;
  std::vector<vision::ColourClass> kinds;
  for (const auto& t : world.targets()) {
    targets.push_back({t.target.position_m, t.target.kind, false});
    kinds.push_back(t.target.kind == sim::TargetKind::Criminal ? vision::ColourClass::Criminal
                                                               : vision::ColourClass::Hostage);
  }
  Rng rng(seed + 1);
  const auto& pts = world.line().points;
  cv::Mat bgr, labels;
  vision::Score total;
  for (int f = 0; f < frames; ++f) {
    const int i = rng.uniform_int(0, static_cast<int>(pts.size()) - 2);
    const Vec2 p = pts[static_cast<std::size_t>(i)], q = pts[static_cast<std::size_t>(i + 1)];
    renderer.render(sim::Pose{p.x, p.y, std::atan2(q.y - p.y, q.x - p.x) + rng.uniform(-0.7, 0.7)}, targets, rng,
                    bgr, &labels);
    total += vision::score_frame(perception.process(bgr), perception, labels, kinds, 200);
  }
  return total;
}

}  // namespace

TEST(SimFrames, ChromaFindsTargetsAcrossDarknessWithoutConfusions) {
  vision::Score s;
  for (double ambient : {1.0, 0.5, 0.1, 0.0}) s += run(vision::ModelKind::Chroma, ambient, 15, 77);
  ASSERT_GT(s.visible, 40);
  EXPECT_EQ(s.confusions, 0);
  EXPECT_GE(s.precision(), 0.98) << s.correct << " correct of " << s.detections;
  // Measured 86 % over 2200 frames (docs/vision.md); the issue asks 99 %.
  EXPECT_GE(s.recall(), 0.75) << s.found << " of " << s.visible;
  RecordProperty("recall_permille", static_cast<int>(1000 * s.recall()));
}

TEST(SimFrames, TutorialBoxFailsOnTheSameFrames) {
  vision::Score chroma, box;
  for (double ambient : {1.0, 0.1}) {
    chroma += run(vision::ModelKind::Chroma, ambient, 10, 78);
    box += run(vision::ModelKind::Tutorial, ambient, 10, 78);
  }
  EXPECT_EQ(chroma.visible, box.visible);
  EXPECT_LT(box.recall(), chroma.recall() / 2);
}
