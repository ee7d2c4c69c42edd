#include "sim/frame_sampler.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "robot/lens.h"

namespace robocop::sim {

namespace {

robot::RobotDescription robot_with_image(const Arena& arena, const FrameSamplerOptions& options) {
  robot::RobotDescription robot = robot_as_run(arena);
  robot.camera.width_px = options.width_px;
  robot.camera.height_px = options.height_px;
  if (options.lens) robot.camera = robot::with_lens_of(robot.camera, *options.lens);
  return robot;
}

}  // namespace

int SampledFrame::target_pixels() const {
  int n = 0;
  for (const TargetTruth& t : targets) n += t.pixels;
  return n;
}

FrameSampler::FrameSampler(Arena arena, const FrameSamplerOptions& options)
    : world_(std::move(arena)), robot_(robot_with_image(world_.arena(), options)), renderer_(world_, robot_.camera),
      rng_(options.seed), motion_rng_(options.seed ^ 0x6d6f74696f6eull), max_yaw_deg_(options.max_yaw_deg),
      max_yaw_rate_radps_(options.max_yaw_rate_radps) {
  for (const auto& t : world_.targets()) standing_.push_back({t.target.position_m, t.target.kind, false, t.target.glossy});
}

void FrameSampler::count_truth(const cv::Mat& labels, std::vector<TargetTruth>& truth) {
  const auto& targets = world_.targets();
  const std::size_t n = targets.size();
  truth.resize(n);
  corners_.assign(n, Corners{labels.cols, labels.rows, -1, -1});
  for (std::size_t i = 0; i < n; ++i) truth[i] = {targets[i].target.kind, 0, cv::Rect()};
  for (int y = 0; y < labels.rows; ++y) {
    const std::uint8_t* row = labels.ptr<std::uint8_t>(y);
    for (int x = 0; x < labels.cols; ++x) {
      const std::size_t label = row[x];
      if (label == 0 || label > n) continue;
      ++truth[label - 1].pixels;
      Corners& c = corners_[label - 1];
      c.x0 = std::min(c.x0, x);
      c.y0 = std::min(c.y0, y);
      c.x1 = std::max(c.x1, x);
      c.y1 = std::max(c.y1, y);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Corners& c = corners_[i];
    if (truth[i].pixels > 0) truth[i].box_px = cv::Rect(c.x0, c.y0, c.x1 - c.x0 + 1, c.y1 - c.y0 + 1);
  }
}

void FrameSampler::next(SampledFrame& out) {
  const auto& pts = world_.line().points;
  const int i = rng_.uniform_int(0, static_cast<int>(pts.size()) - 2);
  const Vec2 p = pts[static_cast<std::size_t>(i)], q = pts[static_cast<std::size_t>(i + 1)];
  const double heading =
      std::atan2(q.y - p.y, q.x - p.x) + rng_.uniform(-max_yaw_deg_, max_yaw_deg_) * std::numbers::pi / 180.0;
  out.pose = Pose{p.x, p.y, heading};
  out.yaw_rate_radps = max_yaw_rate_radps_ > 0.0 ? motion_rng_.uniform(-max_yaw_rate_radps_, max_yaw_rate_radps_) : 0.0;
  renderer_.render(out.pose, standing_, rng_, out.bgr, &out.labels, out.yaw_rate_radps);
  count_truth(out.labels, out.targets);
  const Vec2 eye = Vec2{p.x, p.y} + unit(heading) * robot_.camera.forward_m;
  for (std::size_t t = 0; t < out.targets.size(); ++t)
    out.targets[t].distance_m = norm(world_.targets()[t].target.position_m - eye);
}

}  // namespace robocop::sim
