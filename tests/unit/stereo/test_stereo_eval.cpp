// The simulator's stereo measurement (`robocop stereo-eval`, eval/stereo_eval.h)
// on a few scenes: everything found is ranged, nothing matched to the wrong
// cylinder, and depth within the bounds the full run shows.
#include <gtest/gtest.h>

#include "eval/stereo_eval.h"

namespace robocop::eval {
namespace {

TEST(StereoEval, AFewScenesMeetTheBoundsAndRepeatBitForBit) {
  StereoEvalOptions o;
  o.targets = 90;  // 30 frames: ~0.3 s (Release)
  o.seed = 3;      // neither the tuning seed (1) nor the reported one (2)
  const StereoEvalResult r = run_stereo_eval(o);
  ASSERT_EQ(r.samples.size(), 90u);
  // Measured on seed 3: 90 detected, 89 ranged, no wrong match, median error
  // 0.4 % of the distance overall; asserted with a margin.
  EXPECT_GE(r.detected, 88);
  EXPECT_GE(r.ranged, 85);
  EXPECT_EQ(r.wrong_matches, 0);
  std::vector<double> err;
  for (const StereoSample& s : r.samples)
    if (s.ranged) err.push_back(std::abs(s.stereo_m - s.truth_m) / s.truth_m);
  std::nth_element(err.begin(), err.begin() + static_cast<std::ptrdiff_t>(err.size() / 2), err.end());
  EXPECT_LT(err[err.size() / 2], 0.01);
  const StereoEvalResult again = run_stereo_eval(o);
  ASSERT_EQ(again.samples.size(), r.samples.size());
  for (std::size_t i = 0; i < r.samples.size(); ++i) EXPECT_EQ(again.samples[i].stereo_m, r.samples[i].stereo_m);
  EXPECT_FALSE(stereo_eval_svg(r).empty());
  EXPECT_EQ(stereo_eval_json(r)["targets"], 90);
}

}  // namespace
}  // namespace robocop::eval
