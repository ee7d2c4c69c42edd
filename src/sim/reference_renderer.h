// The reference renderer: the camera's image shaded pixel by pixel from the
// per-pixel rays, as plainly as possible. It is what the fast renderer
// (camera_renderer.h) is tested against — same geometry (camera_geometry.h),
// same sensor (camera_sensor.h), and within ±1 level on 99.9 % of pixels
// without noise — and the peer the benchmark measures it beside. It is not
// used by the simulation.
//
// Light: irradiance = ambient + headlight, the headlight sitting at the
// camera, aimed along its axis, with inverse-square fall-off, Lambert's
// cosine and its cone. A pixel's level is 255 · albedo · irradiance · colour
// cast · vignetting (+ emission for the red light; + the headlight's
// Blinn-Phong highlight on glossy cylinders and the floor's sheen,
// uncoloured); the sensor then adds noise, gains, the response, motion blur
// and JPEG. Each finished row gets its noise and is quantised while it is
// still in cache; rendering allocates nothing after the first frame.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "common/rng.h"
#include "sim/camera_geometry.h"
#include "sim/camera_sensor.h"

namespace robocop::sim {

class ReferenceRenderer {
public:
  ReferenceRenderer(const World& world, const robot::CameraParams& camera, double eye_offset_m = 0.0);

  // As CameraRenderer::render.
  void render(const Pose& pose, const std::vector<TargetInstance>& targets, Rng& rng, cv::Mat& bgr,
              cv::Mat* labels = nullptr, double yaw_rate_radps = 0.0);

private:
  using PixelRay = CameraGeometry::PixelRay;
  void shade_surfaces(const Pose& pose, const std::vector<TargetInstance>& targets, Rng& rng, cv::Mat& bgr,
                      cv::Mat* labels);

  CameraGeometry geo_;
  std::vector<float> luminance_;  // one row: 3 floats per pixel, noise-free level
  CameraSensor sensor_;
};

// The share of the 8-bit values (pixels × channels) of two same-sized images
// that differ by more than `levels`: how the fast renderer is held to the
// reference (tests, bench).
double share_beyond(const cv::Mat& a, const cv::Mat& b, int levels);

}  // namespace robocop::sim
