// What the robot's camera sees, fast: the renderer the simulation uses.
//
// It draws the image of camera_geometry.h's model — the same rays, bins and
// light as the reference renderer (reference_renderer.h), within ±1 level on
// 99.9 % of pixels without noise (tests/unit/sim/test_renderer_match.cpp) —
// and spends its time where the pixels are: on the floor, most of a
// down-tilted camera's image. Once per camera it keeps, per pixel and in
// separate arrays, only what the floor needs (the ray's bin, its floor
// distance, the floor point, the fixed light factors: vignetting, the
// headlight's cone, fall-off and cosine, the sheen); per frame, each bin's
// nearest vertical hit, so that a floor pixel is known as such by one
// comparison. A row is shaded in two passes: the floor's reflectance is
// looked up pixel by pixel (vertical surfaces and the sky shaded as the
// reference does), then the floor's light is applied to the whole row in one
// loop the compiler vectorises. The sensor (camera_sensor.h) then adds
// noise, gains, the response, motion blur and JPEG. Rendering allocates
// nothing after the first frame of a given size.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "common/rng.h"
#include "sim/camera_geometry.h"
#include "sim/camera_sensor.h"

namespace robocop::sim {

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
  std::optional<cv::Point2d> project(const Pose& pose, double x_m, double y_m, double z_m) const {
    return geo_.project(pose, x_m, y_m, z_m);
  }

  double focal_px() const { return geo_.focal_px(); }
  int width() const { return geo_.width(); }
  int height() const { return geo_.height(); }

private:
  // Row v's floor points in the world and the floor's reflectance (0..1)
  // there, into reflect_, for every pixel (vectorised; a pixel that does not
  // see the floor looks up a point of no matter).
  void floor_points(int v, const Pose& pose);
  // The pixels of row v that do not see the floor: their light into
  // luminance_, -1 into reflect_, their labels.
  void classify_row(int v, const std::vector<TargetInstance>& targets, std::uint8_t* labels);
  // Pass 2: the floor's light on the pixels pass 1 left to it.
  void light_floor(int v);
  // Per bin, this frame: its vertical surfaces nearest first, ready to shade.
  void cast_surfaces(const std::vector<TargetInstance>& targets);
  // A pixel whose floor is farther than its bin's nearest vertical surface:
  // that surface's light into lum, as the reference shades it; the label, or -1
  // if the pixel looks over every surface (to the floor or the sky).
  int shade_vertical(size_t pixel, int u, float floor_dist, const std::vector<TargetInstance>& targets, float* lum) const;
  // rows_ and column_x_ of an undistorted lens.
  void pinhole_rows();

  // A vertical surface that a bin's rays meet, with what shading it needs.
  struct Surface {
    float t;               // [m] horizontal distance from the eye
    float top_z;           // [m] its top: the cylinder's or the wall's height
    float light;           // the headlight's cos(incidence) / t² there
    const Albedo* albedo;  // B G R reflectance
    const CameraGeometry::CylinderHit* hit;  // cylinders: the hit, for the highlight
    std::uint8_t label;    // 1 + i for flat target i, 0 for a wall
    bool glossy;           // a highlight to add
    bool patched;          // a wall with patches at this bin: shaded as the reference does
  };
  static constexpr int kMaxSurfaces = CameraGeometry::kMaxCylindersPerBin + 1;
  struct BinSurfaces {
    int count;
    Surface s[kMaxSurfaces];
  };

  CameraGeometry geo_;
  // Through an undistorted lens (pinhole_), a row's floor points are on a
  // line: per row, the floor's distance k per metre of the ray's horizontal
  // travel (< 0: the row does not see the floor), the forward part² of the
  // ray, the floor points' forward coordinate [m] and sideways offset [m];
  // per column, the ray's x (right) per unit forward.
  struct PinholeRow {
    float k, fwd2, floor_x, eye_offset;
  };
  bool pinhole_;
  bool sheen_;  // the floor has a sheen: floor_sheen_ is per pixel (else one row of zeros)
  std::vector<PinholeRow> rows_;
  std::vector<float> column_x_;
  // Per pixel, row-major (SoA): the ray's bin, the floor's fixed light factors
  // (PixelRay); through a distorting lens also its floor distance and point [m].
  std::vector<std::uint16_t> bin_;
  std::vector<float> floor_scale_, floor_sheen_, floor_dist_, floor_x_, floor_y_;
  struct UprightRay {
    float slope, gain, vertical_light;  // the rest of PixelRay, for vertical surfaces (one cache line read)
  };
  std::vector<UprightRay> upright_;
  std::vector<float> nearest_;      // per bin: distance of its nearest vertical hit (inf if none) [m]
  std::vector<BinSurfaces> surfaces_;  // per bin
  std::vector<float> reflect_;      // one row: the floor's reflectance, or -1
  std::vector<float> world_x_, world_y_;  // one row: floor points in the world [m]
  std::vector<float> floor_dist_row_;     // one row: the floor's horizontal distance [m] (inf: none)
  std::vector<std::int32_t> cells_;       // one row: their cells, FloorMap::levels' scratch
  double eye_offset_m_;
  std::vector<float> luminance_;    // one row: 3 floats per pixel, noise-free level
  float cast_[3];                   // the light's colour cast, B G R
  float ambient_;                   // the ambient light
  CameraSensor sensor_;
};

}  // namespace robocop::sim
