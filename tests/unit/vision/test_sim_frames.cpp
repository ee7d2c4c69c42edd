// Perception on frames rendered by the simulator, scored against the
// renderer's per-pixel labels: a small version of `robocop vision-eval`
// (docs/vision.md has the 2200-frame table). Guards against regressions.
// Through a distorting lens (docs/camera_calibration.md, "Lens correction"): the distances to the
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

void print_errors(const char* name, const vision::DistanceErrors& e) {
  std::printf("  %-28s %4zu distances: |error| median %.2f %%, mean %.2f %%, p95 %.2f %%; signed median %+.2f %%\n",
              name, e.count(), 100 * e.quantile(0.5), 100 * e.mean_abs(), 100 * e.quantile(0.95), 100 * e.bias());
}

TEST(SimFrames, LensCorrectedDistancesAreAsAccurateAsThroughAnIdealLens) {
  constexpr int kFrames = 80;  // per arena: 240 frames, over 500 distances in each case
  const vision::DistanceErrors ideal = distance_errors(false, vision::LensCorrection::Image, kFrames);
  const vision::DistanceErrors image = distance_errors(true, vision::LensCorrection::Image, kFrames);
  const vision::DistanceErrors points = distance_errors(true, vision::LensCorrection::Points, kFrames);
  const vision::DistanceErrors ignored = distance_errors(true, vision::LensCorrection::None, kFrames);
  std::printf("distance errors on %d frames (640x480, k1 %.2f, k2 %.2f):\n", 3 * kFrames, kWebcamK1, kWebcamK2);
  print_errors("ideal lens", ideal);
  print_errors("webcam lens, image undone", image);
  print_errors("webcam lens, points undone", points);
  print_errors("webcam lens, ignored", ignored);
  // Measured (these seeds; the frames are deterministic): ideal 521
  // distances, |error| median 4.11 %, mean 5.00 %, p95 12.25 %; image undone
  // 520: 4.53 / 5.37 / 13.05 %; points undone 543: 4.68 / 5.96 / 15.19 %;
  // ignored 487: 3.81 / 5.46 / 19.80 % (its median is lower only because the
  // barrel's error has the opposite sign of the ideal lens's bias, -4.1 %).
  ASSERT_GE(ideal.count(), 500u);
  ASSERT_GE(image.count(), 500u);
  ASSERT_GE(points.count(), 500u);
  // The claim (docs/camera_calibration.md): undoing the image is within 1
  // percentage point of the ideal lens (measured +0.42 median, +0.37 mean),
  // and the tail within 1.5 (measured +0.80).
  EXPECT_LT(image.quantile(0.5) - ideal.quantile(0.5), 0.01);
  EXPECT_LT(image.mean_abs() - ideal.mean_abs(), 0.01);
  EXPECT_LT(image.quantile(0.95) - ideal.quantile(0.95), 0.015);
  // Undoing the points only: within 1 point in the median (measured +0.57)
  // and 1.2 in the mean (+0.96), but 3 worse in the tail (+2.94): less
  // accurate, hence not the default.
  EXPECT_LT(points.quantile(0.5) - ideal.quantile(0.5), 0.01);
  EXPECT_LT(points.mean_abs() - ideal.mean_abs(), 0.012);
  EXPECT_LT(points.quantile(0.95) - ideal.quantile(0.95), 0.035);
  // Ignoring the distortion costs the tail (measured +6.75 points over image undone).
  EXPECT_GT(ignored.quantile(0.95), image.quantile(0.95) + 0.05);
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
