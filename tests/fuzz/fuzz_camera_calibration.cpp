// libFuzzer target for the camera calibration file (OpenCV FileStorage YAML,
// vision/camera_calibration_file.h): any bytes must either parse into a
// calibration that writes and reads back the same, or be rejected with
// robocop::InputError — never crash or throw anything else.
// fuzz-links: robocop_vision
// fuzz-seeds: tests/data/camera
// fuzz-max-len: 2048
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "common/errors.h"
#include "vision/camera_calibration_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  robocop::vision::CameraCalibration c;
  try {
    c = robocop::vision::parse_camera_calibration(text, "fuzz");
  } catch (const robocop::InputError&) {
    return 0;
  }
  const auto again =
      robocop::vision::parse_camera_calibration(robocop::vision::camera_calibration_to_yaml(c), "fuzz-roundtrip");
  if (again.width_px != c.width_px || again.height_px != c.height_px || again.fx != c.fx || again.fy != c.fy ||
      again.cx != c.cx || again.cy != c.cy || again.distortion != c.distortion || again.images_used != c.images_used)
    std::abort();
  return 0;
}
