// What a camera in the arena looks at, before any shading: the part that the
// fast renderer (camera_renderer.h) and the reference renderer
// (reference_renderer.h) share, so that they see the same world.
//
// Model. Pinhole with the camera's intrinsics (robot/lens.h: by default
// square pixels, principal point at the image centre, focal length
// f = (width/2) / tan(hfov/2)), mounted `forward_m` ahead of the axle at
// `height_m`, pitched down by `tilt_deg` (stereo: shifted sideways by the eye
// offset). Lens distortion: each pixel's ray is the one the lens brings to the
// pixel's centre (Lens::ray_of_pixel, worked out once per camera), so a
// distorted image is point-sampled at pixel centres exactly as an ideal one.
// A lens whose model folds inside the image (robot::lens_issue) throws
// std::invalid_argument.
//
// Per pixel, once per camera (PixelRay): the ray's slope, where it meets the
// floor, and the light factors that never change for a fixed mount —
// vignetting, the headlight's cone (full out to 70 % of its half-angle,
// fading smoothly to nothing at it), its inverse-square fall-off and
// Lambert's cosine on the floor, the floor's sheen. Per frame (cast_bins):
// horizontal ray directions are quantised into `3 × width` azimuth bins,
// which the walls (one-sided, seen from inside their room) and the cylinders
// (fallen ones as a stub as high as the cylinder is wide) are ray-cast
// against; each bin keeps its nearest wall and its nearest
// kMaxCylindersPerBin cylinder hits, so a pixel only tests its bin's hits
// against its own elevation.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "robot/lens.h"
#include "sim/world.h"

namespace robocop::sim {

// A distance [m] that nothing is at: no floor along a ray, no wall in a bin.
inline constexpr float kNoHit = std::numeric_limits<float>::infinity();

// A target as the renderer and physics see it now.
struct TargetInstance {
  Vec2 position_m;
  TargetKind kind = TargetKind::Criminal;
  bool fallen = false;
  bool glossy = false;  // shiny plastic: a headlight highlight (Lighting::specular)
};

class CameraGeometry {
public:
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

  // `eye_offset_m`: sideways shift of this camera (+ = left), for stereo pairs.
  CameraGeometry(const World& world, const robot::CameraParams& camera, double eye_offset_m = 0.0);

  // Fills bins() for this pose and these targets.
  void cast_bins(const Pose& pose, const std::vector<TargetInstance>& targets);

  // Where a world point appears, by the pinhole equations and the lens's
  // distortion; nullopt if behind.
  std::optional<cv::Point2d> project(const Pose& pose, double x_m, double y_m, double z_m) const;

  // The light of the vertical surface (cylinder or wall) a pixel sees, into
  // lum (B, G, R): 1 + i for flat target i, 0 for a wall, -1 if the pixel
  // sees the floor or the sky instead (lum untouched). Vertical surfaces are
  // a small part of most frames, so both renderers shade them this way.
  int shade_vertical(const PixelRay& ray, const BinHits& bh, const std::vector<TargetInstance>& targets,
                     float* lum) const;
  // The Blinn-Phong highlight of a glossy cylinder hit (uncoloured, before
  // the colour cast) for a pixel of `gain` and `vertical_light`.
  float highlight(float gain, float vertical_light, const CylinderHit& hit) const;

  const World& world() const { return world_; }
  const robot::CameraParams& camera() const { return camera_; }
  const Lighting& light() const { return light_; }
  const robot::Lens& lens() const { return lens_; }
  double focal_px() const { return lens_.fx; }
  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<PixelRay>& rays() const { return rays_; }  // row-major, width × height
  const std::vector<BinHits>& bins() const { return bins_; }
  // Per wall segment: indices into World::patches() of its patches.
  const std::vector<std::vector<int>>& wall_patches() const { return wall_patches_; }

private:
  void build_rays();
  // One wall segment (end points a, b in the camera's floor frame f, l) and
  // one cylinder (centre c in that frame) cast into the azimuth bins.
  void cast_wall(const WallSegment& wall, std::int32_t index, Vec2 a, Vec2 b, Vec2 f, Vec2 l);
  void cast_cylinder(const TargetInstance& target, size_t index, Vec2 c);
  // The bins k0..k1 that azimuths az_lo..az_hi [rad] fall in, clamped to the image.
  void bin_range(double az_lo, double az_hi, int& k0, int& k1) const;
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
  double tilt_rad_;
  int bins_count_;
  double azimuth_min_, azimuth_step_;
  std::vector<PixelRay> rays_;
  std::vector<BinHits> bins_;
  std::vector<float> bin_fwd_, bin_left_;   // robot-frame unit direction of each bin
  std::vector<std::vector<int>> wall_patches_;
};

}  // namespace robocop::sim
