// libFuzzer target for the stereo calibration file (OpenCV FileStorage YAML,
// stereo/stereo_file.h): any bytes must either parse into a calibration that
// writes and reads back the same, or be rejected with robocop::InputError —
// never crash or throw anything else.
// fuzz-links: robocop_stereo
// fuzz-seeds: tests/data/stereo
// fuzz-max-len: 4096
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "common/errors.h"
#include "stereo/stereo_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  robocop::stereo::StereoCalibration c;
  try {
    c = robocop::stereo::parse_stereo_calibration(text, "fuzz");
  } catch (const robocop::InputError&) {
    return 0;
  }
  const auto again =
      robocop::stereo::parse_stereo_calibration(robocop::stereo::stereo_calibration_to_yaml(c), "fuzz-roundtrip");
  if (again.width_px != c.width_px || again.height_px != c.height_px || again.k_left != c.k_left ||
      again.k_right != c.k_right || again.d_left != c.d_left || again.d_right != c.d_right || again.r != c.r ||
      again.t != c.t || again.pairs_used != c.pairs_used)
    std::abort();
  return 0;
}
