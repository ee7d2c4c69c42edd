// A webcam-like camera for the lens and calibration tests: 640×480,
// non-square pixels, the principal point off the centre, barrel distortion
// with a little decentring (values of the kind OpenCV calibrations of cheap
// webcams give).
#pragma once

#include "robot/description.h"

namespace robocop::testing {

inline robot::CameraParams webcam_camera() {
  robot::CameraParams c;
  c.width_px = 640;
  c.height_px = 480;
  c.fx_px = 520.0;
  c.fy_px = 515.0;
  c.cx_px = 324.5;
  c.cy_px = 236.0;
  c.k1 = -0.25;
  c.k2 = 0.08;
  c.p1 = 0.001;
  c.p2 = -0.0008;
  return c;
}

}  // namespace robocop::testing
