// stereo_eval.h's JSON and SVG.
#include <cmath>

#include "eval/stereo_eval.h"
#include "report/svg_plot.h"

namespace robocop::eval {

namespace {

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

nlohmann::json stereo_eval_json(const StereoEvalResult& r) {
  const StereoEvalOptions& o = r.options;
  nlohmann::json bins = nlohmann::json::array();
  for (const StereoBin& b : r.bins)
    bins.push_back({{"from_m", b.lo_m}, {"to_m", b.hi_m}, {"ranged", b.stereo_n}, {"both", b.both_n},
                    {"stereo_median_pct", number_or_null(b.stereo_pct)},
                    {"both_stereo_median_pct", number_or_null(b.both_stereo_pct)},
                    {"both_known_height_median_pct", number_or_null(b.both_mono_pct)},
                    {"both_fused_median_pct", number_or_null(b.both_fused_pct)}});
  return {{"seed", o.seed},
          {"targets", r.samples.size()},
          {"frames", r.frames},
          {"image", std::to_string(o.width_px) + "x" + std::to_string(o.height_px)},
          {"baseline_m", o.baseline_m},
          {"detected", r.detected},
          {"ranged", r.ranged},
          {"wrong_matches", r.wrong_matches},
          {"median_error_pct_at_1m", number_or_null(stereo_median_error_pct(r, 1.0, 0.125))},
          {"median_error_pct_at_3m", number_or_null(stereo_median_error_pct(r, 3.0, 0.125))},
          {"disparity_sigma_px", r.disparity_sigma_px},
          {"known_height_sigma_per_m", r.known_height_sigma_per_m},
          {"assumed_disparity_sigma_px", o.stereo.disparity_sigma_px},
          {"assumed_known_height_sigma_per_m", o.known_height_sigma_per_m},
          {"with_both_estimates", r.both_n},
          {"median_pct", {{"stereo", number_or_null(r.median_stereo_pct)}, {"known_height", number_or_null(r.median_mono_pct)},
                          {"fused", number_or_null(r.median_fused_pct)}}},
          {"rms_pct", {{"stereo", number_or_null(r.rms_stereo_pct)}, {"known_height", number_or_null(r.rms_mono_pct)},
                       {"fused", number_or_null(r.rms_fused_pct)}}},
          {"bins", bins}};
}

std::string stereo_eval_svg(const StereoEvalResult& r) {
  report::Plot plot;
  plot.id = "stereo-error";
  plot.title = "Depth error, median per " + std::to_string(static_cast<int>(std::lround(r.options.bin_m * 100))) +
               " cm (" + std::to_string(r.samples.size()) + " targets, seed " + std::to_string(r.options.seed) + ")";
  plot.y_label = "median |error| [%]";
  plot.x_label = "distance to the cylinder [m]";
  plot.fixed_range = false;
  report::TimeSeries stereo{"stereo", "#1f77b4", false, {}, {}};
  report::TimeSeries mono{"known height", "#ff7f0e", false, {}, {}};
  report::TimeSeries fused{"fused", "#2ca02c", false, {}, {}};
  for (const StereoBin& b : r.bins) {
    const double mid = 0.5 * (b.lo_m + b.hi_m);
    stereo.add(mid, b.both_stereo_pct);
    mono.add(mid, b.both_mono_pct);
    fused.add(mid, b.both_fused_pct);
  }
  plot.series = {stereo, mono, fused};
  return report::svg_plot(plot, r.options.max_distance_m);
}

}  // namespace robocop::eval
