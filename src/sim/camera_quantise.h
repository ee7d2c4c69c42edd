// The sensor's per-value arithmetic (camera_sensor.h): noise of standard
// deviation sqrt(read² + shot_gain · level) scaled by the gains, then the
// response — rounding to 8 bits for a linear one, a 4096-entry table
// (1/16-level steps) otherwise. Two forms with the same results bit for bit:
// the plain loop (the reference) and, on x86-64 CPUs with AVX2, one written
// with the vector instructions (the compiler's own vectorisation of the plain
// loop spends half its time on IEEE-exact clamping); tests check they agree.
#pragma once

#include <cstdint>

namespace robocop::sim {

inline constexpr int kEncodeSteps = 16;            // table entries per linear level
inline constexpr int kEncodeSize = 256 * kEncodeSteps;

struct QuantiseArgs {
  const float* linear;          // noise-free levels
  const float* noise;           // standard normal numbers
  const float* gain;            // per value: exposure · white balance
  float read2, shot;            // read noise² [levels²], shot-noise gain [levels]
  const std::uint8_t* encode;   // the response's table; nullptr: linear (rounding)
};

// Values [from, to) into out.
void quantise_plain(const QuantiseArgs& a, std::uint8_t* out, int from, int to);
// All n values, if the CPU has AVX2 (false, and nothing done, otherwise).
bool quantise_avx2(const QuantiseArgs& a, std::uint8_t* out, int n);

}  // namespace robocop::sim
