// Chessboard pairs rendered for a known parallel rig (sim/chessboard.h): the
// left eye's views, the right eye baseline_m to its right.
#pragma once

#include <string>
#include <vector>

#include "sim/chessboard.h"
#include "vision/camera_calibration.h"

namespace robocop::stereo::testing {

struct Pairs {
  std::vector<vision::CalibrationImage> left, right;
};

inline Pairs render_pairs(const robot::CameraParams& camera, int count, std::uint64_t seed) {
  const sim::ChessboardScene scene;
  Pairs p;
  int i = 0;
  for (const sim::ChessboardView& v : sim::stereo_calibration_views(camera, scene, count, seed, camera.baseline_m)) {
    vision::CalibrationImage l{"left" + std::to_string(i) + ".png", {}}, r{"right" + std::to_string(i) + ".png", {}};
    sim::render_chessboard(camera, scene, v, l.bgr);
    sim::render_chessboard(camera, scene, sim::right_eye_view(v, camera.baseline_m), r.bgr);
    p.left.push_back(std::move(l));
    p.right.push_back(std::move(r));
    ++i;
  }
  return p;
}

// The rig the tests calibrate: 640×480, 60° field, a 6 cm baseline, a mild barrel lens.
inline robot::CameraParams known_rig() {
  robot::CameraParams c;
  c.width_px = 640;
  c.height_px = 480;
  c.stereo = true;
  c.baseline_m = 0.06;
  c.k1 = -0.1;
  return c;
}

}  // namespace robocop::stereo::testing
