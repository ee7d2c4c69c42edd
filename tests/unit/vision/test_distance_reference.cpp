// What Target::distance_m is measured to (targets.h): the cylinder's axis,
// horizontally, along the camera's heading — the forward depth of the axis.
// The simulator's ground truth (sim/frame_sampler.h) is the straight-line
// horizontal range to the axis: straight ahead the two are one, off to the
// side the depth is range × cos(bearing). On rendered frames, targets ranged
// from their height: straight ahead within a fraction of a percent of the
// truth (were it the front surface, a radius — 5 cm, 4 % at 1.25 m — short),
// and off to the side depth / range follows cos(bearing).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "sim/arena_generator.h"
#include "sim/frame_sampler.h"
#include "vision/evaluation.h"
#include "vision/perception.h"

using namespace robocop;

namespace {

struct Sample {
  double bearing_deg, found_m, truth_m;
};

std::vector<Sample> samples(int frames_per_arena) {
  std::vector<Sample> out;
  for (const std::uint64_t seed : {91, 92, 93}) {
    sim::GeneratorOptions go;
    go.ambient = 0.5;
    sim::FrameSampler sampler(sim::generate_arena(seed, go), {640, 480, 40.0, seed + 1});
    vision::Perception perception(vision::default_colours(), vision::camera_model_of(sampler.robot()));
    std::vector<vision::ColourClass> kinds;
    for (const auto& t : sampler.world().targets())
      kinds.push_back(t.target.kind == sim::TargetKind::Criminal ? vision::ColourClass::Criminal
                                                                 : vision::ColourClass::Hostage);
    sim::SampledFrame frame;
    for (int f = 0; f < frames_per_arena; ++f) {
      sampler.next(frame);
      const auto found = perception.process(frame.bgr);
      std::vector<int> on;
      vision::score_frame(found, perception, frame.labels, kinds, 200, nullptr, nullptr, nullptr, 0, &on);
      for (std::size_t d = 0; d < found.size(); ++d)
        if (on[d] >= 0 && found[d].distance_source == vision::DistanceSource::Height)
          out.push_back({found[d].bearing_rad * 180.0 / std::numbers::pi, found[d].distance_m,
                         frame.targets[static_cast<std::size_t>(on[d])].distance_m});
    }
  }
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

TEST(DistanceReference, RenderedTargetsAreRangedToTheirAxisAlongTheHeading) {
  const std::vector<Sample> all = samples(80);
  std::size_t counted = 0;
  for (const auto& [lo, hi] : {std::pair{0.0, 5.0}, std::pair{5.0, 10.0}, std::pair{10.0, 20.0}, std::pair{20.0, 35.0}}) {
    std::vector<double> metres, relative, cosine;
    for (const Sample& s : all) {
      if (std::abs(s.bearing_deg) < lo || std::abs(s.bearing_deg) >= hi) continue;
      metres.push_back(s.found_m - s.truth_m);
      relative.push_back((s.found_m - s.truth_m) / s.truth_m);
      cosine.push_back(s.found_m / s.truth_m - std::cos(s.bearing_deg * std::numbers::pi / 180.0));
    }
    std::printf("  |bearing| %4.1f-%4.1f deg: %3zu targets, signed error median %+.4f m (%+.2f %%), found/truth - cos "
                "median %+.4f\n",
                lo, hi, metres.size(), median(metres), 100 * median(relative), median(cosine));
    counted += metres.size();
    // Measured (these seeds; the frames are deterministic): straight ahead
    // (72 targets) the signed error's median -0.15 %, margin 0.85 points
    // (the front surface would be about -4 %); in every bin depth / range
    // minus cos(bearing) has a median within +0.40 %, margin 0.6 points.
    if (lo == 0.0) {
      EXPECT_LT(std::abs(median(relative)), 0.01);
    }
    EXPECT_LT(std::abs(median(cosine)), 0.01) << lo << "-" << hi << " deg";
  }
  ASSERT_GE(counted, 300u);  // measured 394
}
