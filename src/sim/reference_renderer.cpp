#include "sim/reference_renderer.h"

#include <algorithm>
#include <limits>

#include "common/multiversion.h"

namespace robocop::sim {

ReferenceRenderer::ReferenceRenderer(const World& world, const robot::CameraParams& camera, double eye_offset_m)
    : geo_(world, camera, eye_offset_m),
      luminance_(static_cast<size_t>(camera.width_px) * 3),
      sensor_(camera, world.arena().lighting) {}

ROBOCOP_MULTIVERSION
void ReferenceRenderer::shade_surfaces(const Pose& pose, const std::vector<TargetInstance>& targets, Rng& rng,
                                       cv::Mat& bgr, cv::Mat* labels) {
  const Materials& mat = geo_.world().materials();
  const FloorMap& floor = geo_.world().floor();
  const Lighting& light = geo_.light();
  const float ambient = static_cast<float>(light.ambient);
  const float cast[3] = {static_cast<float>(light.colour_cast[0]), static_cast<float>(light.colour_cast[1]),
                         static_cast<float>(light.colour_cast[2])};
  const float fc = static_cast<float>(std::cos(pose.theta_rad)), fs = static_cast<float>(std::sin(pose.theta_rad));
  const float px = static_cast<float>(pose.x_m), py = static_cast<float>(pose.y_m);
  const float sky = mat.sky * ambient;
  const int width = geo_.width();
  for (int v = 0; v < geo_.height(); ++v) {
    const PixelRay* ray = &geo_.rays()[static_cast<size_t>(v) * static_cast<size_t>(width)];
    float* lum = luminance_.data();
    std::uint8_t* lab = labels ? labels->ptr<std::uint8_t>(v) : nullptr;
    for (int u = 0; u < width; ++u, ++ray, lum += 3) {
      const int hit = geo_.shade_vertical(*ray, geo_.bins()[ray->bin], targets, lum);
      const std::uint8_t label = static_cast<std::uint8_t>(std::max(hit, 0));
      const bool done = hit >= 0;
      if (!done) {
        if (ray->floor_dist < kNoHit) {
          const float wx = px + fc * ray->floor_x - fs * ray->floor_y;
          const float wy = py + fs * ray->floor_x + fc * ray->floor_y;
          const float e = floor.level(wx, wy) * (1.0f / 255.0f) * ray->floor_scale + ray->floor_sheen;
          for (int ch = 0; ch < 3; ++ch) lum[ch] = e * cast[ch];
        } else {
          for (int ch = 0; ch < 3; ++ch) lum[ch] = sky * ray->gain * cast[ch];
        }
      }
      if (lab) lab[u] = label;
    }
    sensor_.quantise_row_reference(luminance_.data(), sensor_.noise_row(rng), bgr.ptr<std::uint8_t>(v), width * 3);
  }
}

void ReferenceRenderer::render(const Pose& pose, const std::vector<TargetInstance>& targets, Rng& rng,
                               cv::Mat& bgr, cv::Mat* labels, double yaw_rate_radps) {
  const int w = geo_.width(), h = geo_.height();
  if (bgr.rows != h || bgr.cols != w || bgr.type() != CV_8UC3) bgr.create(h, w, CV_8UC3);
  if (labels && (labels->rows != h || labels->cols != w || labels->type() != CV_8UC1)) labels->create(h, w, CV_8UC1);
  geo_.cast_bins(pose, targets);
  shade_surfaces(pose, targets, rng, bgr, labels);
  sensor_.end_frame(static_cast<long>(w) * h);
  sensor_.finish(bgr, yaw_rate_radps, geo_.focal_px());
}

double share_beyond(const cv::Mat& a, const cv::Mat& b, int levels) {
  CV_Assert(a.size() == b.size() && a.type() == b.type() && a.depth() == CV_8U);
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  const cv::Mat flat = diff.reshape(1);
  return static_cast<double>(cv::countNonZero(flat > levels)) / static_cast<double>(flat.total());
}

}  // namespace robocop::sim
