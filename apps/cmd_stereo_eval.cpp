// `robocop stereo-eval`: stereo ranging measured in the simulator against
// ground truth (eval/stereo_eval.h): the median depth error per distance bin
// for stereo, the known-height estimate and their fusion, the disparity's
// and the known-height estimate's measured spread, as a table, JSON and an
// SVG plot of error against distance.
//
//   robocop stereo-eval --targets 600 --seed 2 --json out.json --svg docs/img/stereo_error.svg
//
// Bad input exits 2 before any work: a count or range out of bounds, an
// output folder that does not exist.
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/output_paths.h"
#include "common/errors.h"
#include "config/atomic_file.h"
#include "eval/stereo_eval.h"
#include "stereo/stereo_file.h"
#include "vision/image_io.h"

namespace robocop::cli {

namespace {

constexpr int kMaxTargets = 100000;   // a sweep of this size runs for an hour: more is a typo
constexpr double kMaxDistanceM = 5.0; // [m] the eval room's length less the walls' clearance

struct StereoEvalArgs {
  eval::StereoEvalOptions options;
  std::string json, svg, samples, pair_out;
};

void check(const StereoEvalArgs& a) {
  const eval::StereoEvalOptions& o = a.options;
  if (o.targets < 1 || o.targets > kMaxTargets)
    throw InputError("--targets: got " + std::to_string(o.targets) + ", expected 1.." + std::to_string(kMaxTargets));
  if (!(o.min_distance_m >= 0.3 && o.min_distance_m < o.max_distance_m && o.max_distance_m <= kMaxDistanceM))
    throw InputError("--from/--to: expected 0.3 <= from < to <= " + std::to_string(kMaxDistanceM) + " m");
  if (!(o.baseline_m > 0.0 && o.baseline_m <= 1.0))
    throw InputError("--baseline: got " + std::to_string(o.baseline_m) + ", expected (0, 1] m");
  if (!a.json.empty()) require_writable_target(a.json, "JSON file");
  if (!a.svg.empty()) require_writable_target(a.svg, "SVG plot");
  if (!a.samples.empty()) require_writable_target(a.samples, "samples file");
  if (!a.pair_out.empty()) require_writable_target(a.pair_out + "/rig.yaml", "calibration file");
}

void print(const eval::StereoEvalResult& r) {
  std::printf("%d targets in %d frames (seed %llu, %dx%d, baseline %.3f m): detected %d, ranged %d, wrong matches %d\n",
              static_cast<int>(r.samples.size()), r.frames, static_cast<unsigned long long>(r.options.seed),
              r.options.width_px, r.options.height_px, r.options.baseline_m, r.detected, r.ranged, r.wrong_matches);
  std::printf("median depth error: %.2f %% at 1 m, %.2f %% at 3 m (ranged targets within 12.5 cm)\n",
              eval::stereo_median_error_pct(r, 1.0, 0.125), eval::stereo_median_error_pct(r, 3.0, 0.125));
  std::printf("measured: disparity sigma %.3f px (assumed %.3f), known-height sigma %.4f d^2 (assumed %.4f /m)\n",
              r.disparity_sigma_px, r.options.stereo.disparity_sigma_px, r.known_height_sigma_per_m,
              r.options.known_height_sigma_per_m);
  std::printf("%.0f targets with both estimates: median |error| stereo %.2f %%, known height %.2f %%, fused %.2f %%; "
              "RMS %.2f / %.2f / %.2f %%\n",
              r.both_n, r.median_stereo_pct, r.median_mono_pct, r.median_fused_pct, r.rms_stereo_pct, r.rms_mono_pct,
              r.rms_fused_pct);
  std::printf("%-11s %6s %8s | %5s %8s %8s %8s\n", "distance", "ranged", "stereo", "both", "stereo", "height",
              "fused");
  for (const eval::StereoBin& b : r.bins)
    std::printf("%4.2f-%4.2f m %6d %7.2f%% | %5d %7.2f%% %7.2f%% %7.2f%%\n", b.lo_m, b.hi_m, b.stereo_n, b.stereo_pct,
                b.both_n, b.both_stereo_pct, b.both_mono_pct, b.both_fused_pct);
}

void write(const std::string& path, const std::string& text) {
  try {
    config::write_file_atomically(path, text);
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
}

// One line per cylinder: truth, what each estimate said, the disparity's error.
std::string samples_tsv(const eval::StereoEvalResult& r) {
  std::string out = "truth_m\tdetected\tranged\twrong_match\tstereo_m\tsigma_stereo_m\tknown_height_m\tfused_m\tdisparity_error_px\tunranged_why\n";
  char line[512];
  for (const eval::StereoSample& s : r.samples) {
    std::snprintf(line, sizeof line, "%.4f\t%d\t%d\t%d\t%.4f\t%.4f\t%.4f\t%.4f\t%.4f\t%s\n", s.truth_m, s.detected, s.ranged,
                  s.wrong_match, s.stereo_m, s.sigma_stereo_m, s.mono ? s.mono_m : 0.0, s.fused_m, s.disparity_error_px, s.why);
    out += line;
  }
  return out;
}

}  // namespace

void add_stereo_eval_command(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<StereoEvalArgs>();
  CLI::App* cmd = root.add_subcommand(
      "stereo-eval",
      "Measure stereo ranging in the simulator against ground truth (docs/stereo.md): cylinders at known\n"
      "distances before a rendered stereo rig; median depth error per distance for stereo, the known-height\n"
      "estimate and their fusion.\n"
      "  robocop stereo-eval --targets 600 --seed 2 --svg stereo_error.svg");
  eval::StereoEvalOptions& o = args->options;
  cmd->add_option("--targets", o.targets, "Cylinders with ground truth to place")->capture_default_str();
  cmd->add_option("--seed", o.seed, "Seed of the room and the scenes, 0 .. 2^64-1 (tune on one, report on another)")
      ->check(u64_decimal())
      ->capture_default_str();
  cmd->add_option("--from", o.min_distance_m, "Nearest distance a cylinder is placed at [m]")->capture_default_str();
  cmd->add_option("--to", o.max_distance_m, "Farthest [m]")->capture_default_str();
  cmd->add_option("--baseline", o.baseline_m, "Distance between the eyes [m]")->capture_default_str();
  cmd->add_option("--json", args->json, "Write the summary and the bins as JSON here");
  cmd->add_option("--svg", args->svg, "Write the error-against-distance plot here");
  cmd->add_option("--samples", args->samples, "Write one tab-separated line per cylinder here");
  cmd->add_option("--pair-out", args->pair_out,
                  "Write the first scene's frames (left.png, right.png) and the rig's calibration (rig.yaml) into this "
                  "existing folder, for robocop stereo (--response linear)");
  cmd->callback([args, &exit_code] {
    check(*args);
    const eval::StereoEvalResult r = eval::run_stereo_eval(args->options);
    print(r);
    if (!args->json.empty()) write(args->json, eval::stereo_eval_json(r).dump(2) + "\n");
    if (!args->svg.empty()) write(args->svg, eval::stereo_eval_svg(r));
    if (!args->samples.empty()) write(args->samples, samples_tsv(r));
    if (!args->pair_out.empty()) {
      vision::save_image(r.first_left, args->pair_out + "/left.png");
      vision::save_image(r.first_right, args->pair_out + "/right.png");
      stereo::save_stereo_calibration(r.rig, args->pair_out + "/rig.yaml");
    }
    exit_code = 0;
  });
}

ROBOCOP_COMMAND(add_stereo_eval_command);

}  // namespace robocop::cli
