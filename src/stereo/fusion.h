// Two estimates of one distance combined by their uncertainties: the stereo
// range (its σ from the disparity's, stereo_ranger.h) and the known-height
// estimate (vision/targets.h: from the cylinder's height, floor contact or
// width in one image; its σ measured, below).
//
// fuse() is the inverse-variance weighted mean, the minimum-variance unbiased
// combination of independent unbiased estimates:
//   x = (x1/σ1² + x2/σ2²) / (1/σ1² + 1/σ2²),   σ = (1/σ1² + 1/σ2²)^(−1/2);
// an estimate without a value (or with σ ≤ 0 or non-finite) is left out, and
// with neither the result has none.
#pragma once

#include <cmath>

#include "vision/targets.h"

namespace robocop::stereo {

// The known-height distance's σ grows as the square of the distance, as the
// stereo range's does: a fixed error in rows of the cylinder's height (or
// floor row) is a relative error proportional to the distance. So σ = k·d²,
// k [1/m] the spread of ln(estimate / truth) / truth, measured by
// `robocop stereo-eval --seed 1` (the tuning seed; docs/stereo.md reports on
// --seed 2): 1.4826 × its median absolute deviation over 600 targets at
// 0.5–3.5 m was 0.0031 / m (0.4 px of a 0.25 m cylinder's height). That is
// the simulator's exact cylinders on a flat floor; a real course's estimate
// is worse, and a team should measure theirs.
inline constexpr double kKnownHeightSigmaPerM = 0.0031;

struct Estimate {
  bool valid = false;
  double value = 0.0;  // [m]
  double sigma = 0.0;  // [m]
};

inline bool usable(const Estimate& e) {
  return e.valid && std::isfinite(e.value) && std::isfinite(e.sigma) && e.sigma > 0.0;
}

inline Estimate fuse(const Estimate& a, const Estimate& b) {
  if (!usable(a)) return usable(b) ? b : Estimate{};
  if (!usable(b)) return a;
  const double wa = 1.0 / (a.sigma * a.sigma), wb = 1.0 / (b.sigma * b.sigma);
  return Estimate{true, (wa * a.value + wb * b.value) / (wa + wb), 1.0 / std::sqrt(wa + wb)};
}

// The known-height estimate of a target's forward distance, σ = k·d²; none
// without a distance or when it is only an upper bound (DistanceSource::Bound).
inline Estimate mono_estimate(const vision::Target& t, double sigma_per_m = kKnownHeightSigmaPerM) {
  if (!(t.distance_m > 0.0) || t.distance_source == vision::DistanceSource::Bound ||
      t.distance_source == vision::DistanceSource::None)
    return {};
  return Estimate{true, t.distance_m, sigma_per_m * t.distance_m * t.distance_m};
}

}  // namespace robocop::stereo
