#include "apps/vision_eval_lens.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "common/errors.h"
#include "config/robot_schema.h"
#include "robot/lens.h"
#include "vision/camera_calibration.h"
#include "vision/camera_calibration_file.h"

namespace robocop::cli {

robot::CameraParams with_lens_coefficients(robot::CameraParams camera, const std::string& lens) {
  std::array<double, 5> k{};
  std::istringstream in(lens);
  std::string part;
  std::size_t n = 0;
  while (std::getline(in, part, ',')) {
    char* end = nullptr;
    const double v = part.empty() ? NAN : std::strtod(part.c_str(), &end);
    if (n == k.size() || part.empty() || *end != '\0' || !std::isfinite(v))
      throw InputError("--lens '" + lens + "': expected up to five numbers k1,k2,p1,p2,k3 (OpenCV's order)");
    k[n++] = v;
  }
  if (n == 0) throw InputError("--lens: empty, expected up to five numbers k1,k2,p1,p2,k3");
  camera = robot::with_intrinsics(camera, {camera.fx_px, camera.fy_px, camera.cx_px, camera.cy_px}, k);
  if (const auto issue = config::check_camera(camera, "camera"))
    throw InputError("--lens '" + lens + "': " + issue->path + ": " + issue->message);
  return camera;
}

std::optional<robot::CameraParams> rendered_lens(int width, int height, const std::string& lens,
                                                 const std::string& camera_calib) {
  if (lens.empty() && camera_calib.empty()) return std::nullopt;
  robot::CameraParams camera;
  camera.width_px = width;
  camera.height_px = height;
  if (!camera_calib.empty())
    camera = vision::with_calibration(camera, vision::load_camera_calibration(camera_calib), camera_calib);
  if (!lens.empty()) camera = with_lens_coefficients(camera, lens);
  return camera;
}

}  // namespace robocop::cli
