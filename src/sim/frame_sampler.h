// Frames along the line with ground truth, for measuring vision on rendered
// frames: the camera of the arena's robot stands on a random point of the
// line, facing along it ± a random yaw, and each frame comes with the
// renderer's per-pixel target labels and, per target, the pixels it covers.
//
// Guarantees: for the same arena and options the same frames, bit for bit.
// Each frame draws from one Rng, seeded by the options: the line point, then
// the yaw, then the renderer's noise — so frames with and without a lens
// distortion are taken from the same poses with the same noise. The targets stand (none fallen), in the
// order of World::targets(); label 1 + i is target i.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "common/rng.h"
#include "robot/description.h"
#include "sim/arena.h"
#include "sim/camera_renderer.h"
#include "sim/world.h"

namespace robocop::sim {

// One target's ground truth in a frame.
struct TargetTruth {
  TargetKind kind = TargetKind::Criminal;
  int pixels = 0;   // pixels labelled with it [px]
  cv::Rect box_px;  // their bounding box; empty when pixels == 0
  double distance_m = 0.0;  // horizontal, from the camera's optical centre to the cylinder's axis
};

struct SampledFrame {
  Pose pose;                         // the robot's, in the world frame
  double yaw_rate_radps = 0.0;       // how fast it turned while the shutter was open
  cv::Mat bgr;                       // CV_8UC3
  cv::Mat labels;                    // CV_8UC1: 0 = no target, 1 + i = target i
  std::vector<TargetTruth> targets;  // target i's ground truth
  int target_pixels() const;         // pixels of all targets [px]
};

struct FrameSamplerOptions {
  int width_px = 640;         // the frames' size [px]
  int height_px = 480;
  double max_yaw_deg = 40.0;  // the camera faces along the line ± up to this [deg]
  std::uint64_t seed = 1;     // of the poses and the noise
  // The camera's intrinsics and lens distortion (robot/lens.h), laid over the
  // arena robot's camera when given: only its fx_px … k3 are taken.
  std::optional<robot::CameraParams> lens = std::nullopt;
  // Each frame is taken turning at a yaw rate drawn uniformly within ± this
  // [rad/s] (motion blur, with the camera's exposure_time_s), from a stream of
  // its own so that the poses and the noise stay those of a still camera.
  double max_yaw_rate_radps = 0.0;
};

class FrameSampler {
public:
  FrameSampler(Arena arena, const FrameSamplerOptions& options);
  FrameSampler(const FrameSampler&) = delete;
  FrameSampler& operator=(const FrameSampler&) = delete;

  const World& world() const { return world_; }
  // The robot as run in the arena (robot_as_run), its camera's image at the
  // frames' size: what vision's camera model of these frames is made from.
  const robot::RobotDescription& robot() const { return robot_; }
  // Renders the next frame into `out` (its images are reallocated only when
  // their size differs).
  void next(SampledFrame& out);

private:
  // Each target's pixel count and bounding box in `labels`.
  void count_truth(const cv::Mat& labels, std::vector<TargetTruth>& truth);

  struct Corners {
    int x0, y0, x1, y1;  // least and greatest labelled column and row
  };
  World world_;
  robot::RobotDescription robot_;
  CameraRenderer renderer_;
  std::vector<TargetInstance> standing_;
  Rng rng_;
  Rng motion_rng_;
  double max_yaw_deg_;
  double max_yaw_rate_radps_;
  std::vector<Corners> corners_;
};

}  // namespace robocop::sim
