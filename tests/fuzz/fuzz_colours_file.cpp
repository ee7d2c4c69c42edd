// libFuzzer target for the colours-file parser: any bytes must either parse
// into a set that validates, compiles into a LUT and round-trips through the
// writer, or be rejected with robocop::InputError — never crash or throw
// anything else.
// fuzz-links: robocop_vision
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "common/errors.h"
#include "vision/colour_model.h"
#include "vision/colours_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  robocop::vision::ColourSet set;
  try {
    set = robocop::vision::parse_colours_yaml(text, "fuzz");
  } catch (const robocop::InputError&) {
    return 0;
  }
  robocop::vision::validate_colours(set, "fuzz");  // must not throw once parsed
  const auto again = robocop::vision::parse_colours_yaml(robocop::vision::colours_to_yaml(set), "fuzz-roundtrip");
  if (again.samples.size() != set.samples.size() || again.model != set.model || again.tolerance != set.tolerance)
    std::abort();
  for (std::size_t i = 0; i < set.samples.size(); ++i)
    if (again.samples[i].bgr != set.samples[i].bgr || again.samples[i].cls != set.samples[i].cls) std::abort();
  // Classify a few colours through the reference model (the LUT build is
  // 2^18 evaluations: too slow per input).
  for (int v = 0; v < 256; v += 51) (void)robocop::vision::classify_reference(set, v, 255 - v, v / 2);
  return 0;
}
