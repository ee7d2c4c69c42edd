// Perception on frames rendered by the simulator, scored against the
// renderer's per-pixel labels: a small version of `robocop vision-eval`
// (docs/vision.md has the 2200-frame table). Guards against regressions.
// Through a distorting lens (docs/vision.md, "Lens"): the distances to the
// targets found are as accurate as through an ideal one when the distortion
// is undone, and much less so when it is ignored.
#include <cstdio>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "sim/arena_generator.h"
#include "sim/frame_sampler.h"
#include "vision/camera_model.h"
#include "vision/evaluation.h"
#include "vision/perception.h"

using namespace robocop;

namespace {

// Each target's colour class, in the order of the labels.
std::vector<vision::ColourClass> kinds_of(const sim::World& world) {
  std::vector<vision::ColourClass> kinds;
  for (const auto& t : world.targets())
    kinds.push_back(t.target.kind == sim::TargetKind::Criminal ? vision::ColourClass::Criminal
                                                               : vision::ColourClass::Hostage);
  return kinds;
}

vision::Score run(vision::ModelKind model, double ambient, int frames, std::uint64_t seed) {
  sim::GeneratorOptions go;
  go.rooms = 3;
  go.ambient = ambient;
  sim::FrameSampler sampler(sim::generate_arena(seed, go), {640, 480, 40.0, seed + 1});
  vision::Perception perception(vision::default_colours(model), vision::camera_model_of(sampler.robot()));
  const std::vector<vision::ColourClass> kinds = kinds_of(sampler.world());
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

namespace {

constexpr double kWebcamK1 = -0.25, kWebcamK2 = 0.08;  // a typical webcam's barrel distortion

// The distance errors of the correct detections (not bounds) in `frames`
// frames of three arenas, rendered through the webcam lens or an ideal one,
// perceived with the distortion undone as `how` says.
vision::DistanceErrors distance_errors(bool lens, vision::LensCorrection how, int frames) {
  vision::DistanceErrors errors;
  std::optional<robot::CameraParams> webcam;
  if (lens) {
    webcam.emplace();
    webcam->k1 = kWebcamK1;
    webcam->k2 = kWebcamK2;
  }
  for (const std::uint64_t seed : {91, 92, 93}) {
    sim::GeneratorOptions go;
    go.ambient = 0.5;
    sim::FrameSampler sampler(sim::generate_arena(seed, go), {640, 480, 40.0, seed + 1, webcam});
    vision::PerceptionOptions po;
    po.lens = how;
    vision::Perception perception(vision::default_colours(), vision::camera_model_of(sampler.robot()), po);
    const std::vector<vision::ColourClass> kinds = kinds_of(sampler.world());
    sim::SampledFrame frame;
    cv::Mat labels;
    for (int f = 0; f < frames; ++f) {
      sampler.next(frame);
      const auto found = perception.process(frame.bgr);
      perception.map_like_frame(frame.labels, labels);
      std::vector<int> on;
      vision::score_frame(found, perception, labels, kinds, 200, nullptr, nullptr, nullptr, 0, &on);
      for (std::size_t d = 0; d < found.size(); ++d)
        if (on[d] >= 0 && found[d].distance_source != vision::DistanceSource::Bound)
          errors.add(found[d].distance_m, frame.targets[static_cast<std::size_t>(on[d])].distance_m);
    }
  }
  return errors;
}

}  // namespace

TEST(SimFrames, LensCorrectedDistancesAreAsAccurateAsThroughAnIdealLens) {
  constexpr int kFrames = 12;  // per arena
  const vision::DistanceErrors ideal = distance_errors(false, vision::LensCorrection::Image, kFrames);
  const vision::DistanceErrors corrected = distance_errors(true, vision::LensCorrection::Image, kFrames);
  const vision::DistanceErrors ignored = distance_errors(true, vision::LensCorrection::None, kFrames);
  std::printf("distance error, median / p95: ideal %.2f / %.2f %% (%zu), corrected %.2f / %.2f %% (%zu), ignored "
              "%.2f / %.2f %% (%zu)\n", 100 * ideal.quantile(0.5), 100 * ideal.quantile(0.95), ideal.count(),
              100 * corrected.quantile(0.5), 100 * corrected.quantile(0.95), corrected.count(),
              100 * ignored.quantile(0.5), 100 * ignored.quantile(0.95), ignored.count());
  // Measured on these 36 frames: 83 distances each through the ideal and the
  // corrected lens, median 3.92 % / 4.70 %, 95th percentile 12.03 % / 12.69 %;
  // ignoring the distortion 76, 3.60 % / 19.53 %. Bounds: the corrected within
  // 1 point of the ideal (docs/vision.md), and ignoring it at least 2 points
  // worse in the tail (measured 6.8).
  ASSERT_GE(corrected.count(), 60u);
  EXPECT_LT(corrected.quantile(0.5), ideal.quantile(0.5) + 0.01);
  EXPECT_LT(corrected.quantile(0.95), ideal.quantile(0.95) + 0.01);
  EXPECT_GT(ignored.quantile(0.95), corrected.quantile(0.95) + 0.02);
}

TEST(SimFrames, WithoutDistortionEveryLensCorrectionIsTheSame) {
  sim::GeneratorOptions go;
  go.ambient = 0.3;
  sim::FrameSampler sampler(sim::generate_arena(95, go), {640, 480, 40.0, 96});
  std::vector<vision::Perception> each;
  for (const auto how : {vision::LensCorrection::Image, vision::LensCorrection::Points, vision::LensCorrection::None}) {
    vision::PerceptionOptions po;
    po.lens = how;
    each.emplace_back(vision::default_colours(), vision::camera_model_of(sampler.robot()), po);
  }
  sim::SampledFrame frame;
  std::size_t seen = 0;
  for (int f = 0; f < 8; ++f) {
    sampler.next(frame);
    const auto first = each[0].process(frame.bgr);
    const std::vector<vision::Target> image(first.begin(), first.end());
    EXPECT_EQ(each[0].undistorted(), nullptr);
    for (std::size_t m = 1; m < each.size(); ++m) {
      const auto other = each[m].process(frame.bgr);
      ASSERT_EQ(other.size(), image.size());
      for (std::size_t t = 0; t < image.size(); ++t) {
        EXPECT_EQ(other[t].distance_m, image[t].distance_m);
        EXPECT_EQ(other[t].bearing_rad, image[t].bearing_rad);
        EXPECT_EQ(other[t].x, image[t].x);
        EXPECT_EQ(other[t].confidence, image[t].confidence);
      }
    }
    seen += image.size();
  }
  EXPECT_GT(seen, 0u);
}
