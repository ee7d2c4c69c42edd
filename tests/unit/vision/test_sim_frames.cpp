// Perception on frames rendered by the simulator, scored against the
// renderer's per-pixel labels: a small version of `robocop vision-eval`
// (docs/vision.md has the 2200-frame table). Guards against regressions.
#include <vector>

#include <gtest/gtest.h>

#include "sim/arena_generator.h"
#include "sim/frame_sampler.h"
#include "vision/camera_model.h"
#include "vision/evaluation.h"
#include "vision/perception.h"

using namespace robocop;

namespace {

vision::Score run(vision::ModelKind model, double ambient, int frames, std::uint64_t seed) {
  sim::GeneratorOptions go;
  go.rooms = 3;
  go.ambient = ambient;
  sim::FrameSampler sampler(sim::generate_arena(seed, go), {640, 480, 40.0, seed + 1});
  vision::Perception perception(vision::default_colours(model), vision::camera_model_of(sampler.robot()));
  std::vector<vision::ColourClass> kinds;
  for (const auto& t : sampler.world().targets())
    kinds.push_back(t.target.kind == sim::TargetKind::Criminal ? vision::ColourClass::Criminal
                                                               : vision::ColourClass::Hostage);
  sim::SampledFrame frame;
  vision::Score total;
  for (int f = 0; f < frames; ++f) {
    sampler.next(frame);
    total += vision::score_frame(perception.process(frame.bgr), perception, frame.labels, kinds, 200);
  }
  return total;
}

}  // namespace

TEST(SimFrames, ChromaFindsTargetsAcrossDarknessWithoutConfusions) {
  vision::Score s;
  for (double ambient : {1.0, 0.5, 0.1, 0.0}) s += run(vision::ModelKind::Chroma, ambient, 15, 77);
  // Measured on these 60 frames: 80 visible targets (margin 10), 79 found
  // (recall 0.9875; margin 1.25 points: one more miss), 82 correct of 82
  // counted detections (precision 1.000; margin 1.5 points: one false
  // detection is 1.2), no confusion. docs/vision.md has the 2200-frame table.
  ASSERT_GE(s.visible, 70);
  EXPECT_EQ(s.confusions, 0);
  EXPECT_GE(s.precision(), 0.985) << s.correct << " correct of " << s.detections;
  EXPECT_GE(s.recall(), 0.975) << s.found << " of " << s.visible;
  RecordProperty("recall_permille", static_cast<int>(1000 * s.recall()));
}

TEST(SimFrames, TutorialBoxFailsOnTheSameFrames) {
  vision::Score chroma, box;
  for (double ambient : {1.0, 0.1}) {
    chroma += run(vision::ModelKind::Chroma, ambient, 10, 78);
    box += run(vision::ModelKind::Tutorial, ambient, 10, 78);
  }
  // Measured on these 20 frames: 14 visible targets, the chroma model finds
  // all 14 (margin one miss: 13/14 = 0.929), the tutorial's box none (margin
  // one found: 1/14 = 0.071).
  EXPECT_EQ(chroma.visible, box.visible);
  EXPECT_GE(chroma.recall(), 0.92) << chroma.found << " of " << chroma.visible;
  EXPECT_LE(box.recall(), 0.08) << box.found << " of " << box.visible;
}
