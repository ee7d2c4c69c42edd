// What the robot's camera sees: a pinhole camera in a dark arena.
//
// Model. Pinhole with the camera's intrinsics (robot/lens.h: by default
// square pixels, principal point at the image centre, focal length
// f = (width/2) / tan(hfov/2)), mounted `forward_m` ahead of the axle at
// `height_m`, pitched down by `tilt_deg` (stereo: shifted sideways by the eye
// offset). Lens distortion: each pixel's ray is the one the lens brings to the
// pixel's centre (Lens::ray_of_pixel, worked out once per camera), so a
// distorted image is point-sampled at pixel centres exactly as an ideal one —
// no resampling of a rendered ideal image, no blur, no per-frame cost, and the
// labels stay exact. A lens whose model folds inside the image
// (robot::lens_issue) throws std::invalid_argument. Surfaces: the floor raster (floor_map.h), vertical walls of
// height `wall_height_m` with door frames and distractor patches, and upright
// cylinders (fallen ones are drawn as a stub as high as the cylinder is wide,
// where they fell). Light: irradiance = ambient + headlight, the headlight
// sitting at the camera, aimed along its axis, with inverse-square fall-off,
// Lambert's cosine, and a cone that is full out to 70 % of its half-angle and
// fades smoothly to nothing at the half-angle. A pixel's level is
// 255 · albedo · irradiance · colour cast · vignetting (+ emission for the red
// light; + the headlight's Blinn-Phong highlight on glossy cylinders and the
// floor's sheen, uncoloured); the sensor (camera_sensor.h) then applies
// exposure and white balance, noise of variance read² + shot_gain · level,
// the camera's response into 8 bits, motion blur and JPEG.
//
// Horizontal ray directions are quantised into `3 × width` azimuth bins, which
// the walls and cylinders are ray-cast against once per frame; each pixel then
// only tests its bin's few hits against its own elevation. Rendering allocates
// nothing after the first frame of a given size.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "common/rng.h"
#include "robot/lens.h"
#include "sim/camera_sensor.h"
#include "sim/world.h"

namespace robocop::sim {

// A target as the renderer and physics see it now.
struct TargetInstance {
  Vec2 position_m;
  TargetKind kind = TargetKind::Criminal;
  bool fallen = false;
  bool glossy = false;  // shiny plastic: a headlight highlight (Lighting::specular)
};

class CameraRenderer {
public:
  // `eye_offset_m`: sideways shift of this camera (+ = left), for stereo pairs.
  CameraRenderer(const World& world, const robot::CameraParams& camera, double eye_offset_m = 0.0);

  // Renders into `bgr` (CV_8UC3, reallocated only if its size differs). If
  // `labels` is given, it gets CV_8UC1 ground truth: 0 = no target, 1 + i for
  // flat target i. `yaw_rate_radps`: how fast the robot turns during the
  // shutter time (motion blur, camera_sensor.h).
  void render(const Pose& pose, const std::vector<TargetInstance>& targets, Rng& rng,
              cv::Mat& bgr, cv::Mat* labels = nullptr, double yaw_rate_radps = 0.0);

  // Where a world point appears, by the pinhole equations and the lens's
  // distortion; nullopt if behind.
  std::optional<cv::Point2d> project(const Pose& pose, double x_m, double y_m, double z_m) const;

  double focal_px() const { return focal_px_; }
  int width() const { return width_; }
  int height() const { return height_; }

private:
  struct PixelRay {
    float slope;             // rise per metre of horizontal travel
    float floor_dist;        // horizontal distance to the floor hit (inf if none)
    float floor_x, floor_y;  // floor hit in the robot frame [m]
    float floor_scale;       // 255 · (ambient + headlight on that floor point) · vignetting
    float vertical_light;    // headlight on a vertical surface: E = this · cos / t²
    float gain;              // 255 · vignetting
    float floor_sheen;       // 255 · vignetting · the floor's headlight highlight there
    std::uint16_t bin;
  };
  struct CylinderHit {
    float t, light, top_z;   // light = cos(incidence) / t²
    float cos_in;            // cos(incidence), horizontally
    std::uint16_t target;
  };
  static constexpr int kMaxCylindersPerBin = 4;
  struct BinHits {
    float wall_t, wall_u, wall_light;
    std::int32_t wall;
    int cylinders;
    CylinderHit cyl[kMaxCylindersPerBin];
  };

  void cast_bins(const Pose& pose, const std::vector<TargetInstance>& targets);
  // One wall segment (end points a, b in the camera's floor frame f, l) and
  // one cylinder (centre c in that frame) cast into the azimuth bins.
  void cast_wall(const WallSegment& wall, std::int32_t index, Vec2 a, Vec2 b, Vec2 f, Vec2 l);
  void cast_cylinder(const TargetInstance& target, size_t index, Vec2 c);
  // The bins k0..k1 that azimuths az_lo..az_hi [rad] fall in, clamped to the image.
  void bin_range(double az_lo, double az_hi, int& k0, int& k1) const;
  // Shades row by row; each finished row gets its noise and is quantised
  // while it is still in cache.
  void shade_surfaces(const Pose& pose, const std::vector<TargetInstance>& targets, Rng& rng,
                      cv::Mat& bgr, cv::Mat* labels);
  void add_noise_and_quantise(Rng& rng, std::uint8_t* out_row);
  // The Blinn-Phong highlight of a glossy cylinder hit, added to every channel.
  void add_highlight(const PixelRay& ray, const CylinderHit& hit, float* lum) const;
  Vec2 eye_position(const Pose& pose) const;
  // Ideal normalised ray (x right, y down) of pixel (u, v)'s centre.
  std::array<double, 2> pixel_ray(int u, int v) const;
  // The least and greatest azimuth [rad] of any pixel's ray, for a camera
  // pitched down with cos and sin of the tilt ct, st.
  void azimuth_range(double ct, double st, double& lo, double& hi) const;

  const World& world_;
  robot::CameraParams camera_;
  Lighting light_;
  double eye_offset_m_;
  int width_, height_;
  robot::Lens lens_;
  double focal_px_;
  double tilt_rad_;
  int bins_count_;
  double azimuth_min_, azimuth_step_;
  std::vector<PixelRay> rays_;
  std::vector<BinHits> bins_;
  std::vector<float> bin_fwd_, bin_left_;   // robot-frame unit direction of each bin
  std::vector<float> luminance_;            // one row: 3 floats per pixel, noise-free level
  std::vector<float> noise_;                // standard normal table
  std::vector<std::vector<int>> wall_patches_;  // per wall segment: indices into patches
  CameraSensor sensor_;
};

}  // namespace robocop::sim
