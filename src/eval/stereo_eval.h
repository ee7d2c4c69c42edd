// Stereo ranging measured in the simulator against ground truth
// (`robocop stereo-eval`): cylinders stood at known distances in front of a
// rendered stereo rig, both eyes rendered (sim/camera_renderer.h, the eyes at
// ± baseline / 2 as the simulation renders them), ranged by
// stereo::StereoRanger with the rig's designed calibration
// (stereo::rig_of_camera), and each target's stereo range, known-height
// (monocular) distance and their inverse-variance fusion (stereo/fusion.h)
// compared with the truth: the horizontal distance forward from the eyes to
// the cylinder's axis.
//
// Scenes: one generated room 6 m × 4 m (distractors on: wall patches, the red
// light), the robot near its west wall facing east ± max_yaw_deg; per frame
// `per_frame` cylinders (criminal or hostage, one in four glossy) at forward
// distances uniform in [min_distance_m, max_distance_m], bearings inside the
// field of view, never overlapping in either eye (so each has one truth).
// Frames are drawn until `targets` cylinders have been placed. Each
// cylinder's truth is matched to the left perception's target whose box it
// covers most; a stereo match is wrong when the right target's box is mostly
// another cylinder. Deterministic: same options, same result, bit for bit.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "stereo/fusion.h"
#include "stereo/stereo_ranger.h"

namespace robocop::eval {

struct StereoEvalOptions {
  int targets = 600;
  std::uint64_t seed = 1;
  int width_px = 640, height_px = 480;
  double baseline_m = 0.06;
  double min_distance_m = 0.5, max_distance_m = 3.5;
  int per_frame = 3;
  double max_yaw_deg = 10.0;
  double bin_m = 0.25;                  // width of the distance bins reported
  stereo::StereoOptions stereo;
  double known_height_sigma_per_m = stereo::kKnownHeightSigmaPerM;
};

struct StereoSample {
  double truth_m = 0.0;          // forward from the eyes to the axis
  bool detected = false;         // the left frame's perception found it
  bool ranged = false;
  bool wrong_match = false;      // matched to another cylinder in the right frame
  const char* why = "";          // when detected but not ranged (StereoRanger's reason)
  double stereo_m = 0.0, sigma_stereo_m = 0.0;
  bool mono = false;
  double mono_m = 0.0;
  double fused_m = 0.0;
  double disparity_error_px = 0.0;  // refined − true (of the axis point triangulated)
};

struct StereoBin {
  double lo_m = 0.0, hi_m = 0.0;
  int stereo_n = 0, both_n = 0;
  // Median |relative error| [%]: of every ranged target, and of those with
  // both estimates (stereo, known height, fused on the same targets).
  double stereo_pct = 0.0, both_stereo_pct = 0.0, both_mono_pct = 0.0, both_fused_pct = 0.0;
};

struct StereoEvalResult {
  StereoEvalOptions options;
  int frames = 0;
  std::vector<StereoSample> samples;
  std::vector<StereoBin> bins;
  double disparity_sigma_px = 0.0;   // 1.4826 × MAD of the disparity errors
  double known_height_sigma_per_m = 0.0;  // 1.4826 × MAD of ln(mono / truth) / truth [1/m]
  int detected = 0, ranged = 0, wrong_matches = 0;
  // Over every target with both estimates: median and RMS |relative error| [%].
  double both_n = 0;
  double median_stereo_pct = 0.0, median_mono_pct = 0.0, median_fused_pct = 0.0;
  double rms_stereo_pct = 0.0, rms_mono_pct = 0.0, rms_fused_pct = 0.0;
  cv::Mat first_left, first_right;   // the first scene's frames, for `stereo-eval --pair-out`
  stereo::StereoCalibration rig;     // the rig's designed calibration (rig_of_camera)
};

StereoEvalResult run_stereo_eval(const StereoEvalOptions& options);

// The scenes' frames alone (the first `count` of run_stereo_eval's), for
// benchmarks; `robot` gets the robot they were rendered for.
struct StereoPairFrames {
  robot::RobotDescription robot;
  stereo::StereoCalibration rig;
  std::vector<cv::Mat> left, right;
};
StereoPairFrames render_stereo_pairs(const StereoEvalOptions& options, int count);
// Median |relative error| [%] of ranged targets whose truth is within ±half_m of at_m.
double stereo_median_error_pct(const StereoEvalResult& r, double at_m, double half_m);
nlohmann::json stereo_eval_json(const StereoEvalResult& r);
// Error against distance: stereo, known height and fused, median per bin.
std::string stereo_eval_svg(const StereoEvalResult& r);

}  // namespace robocop::eval
