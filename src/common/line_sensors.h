// The five LED-LDR line sensors' readings as every layer sees them: raw 10-bit
// ADC counts (0..1023), index 0 = leftmost sensor, 4 = rightmost, looking
// forward. A white line reads high, the dark floor reads low.
#pragma once

#include <array>
#include <cstdint>

namespace robocop {

inline constexpr int kLineSensorCount = 5;
inline constexpr std::uint16_t kLineSensorMax = 1023;
using LineSensorReadings = std::array<std::uint16_t, kLineSensorCount>;

}  // namespace robocop
