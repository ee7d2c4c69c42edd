// The sensor's two forms of the per-value arithmetic (camera_quantise.h):
// the vector one gives the plain loop's bytes exactly, for a linear and a
// table response, over levels from below 0 to far above 255, gains other
// than 1, and lengths that are not a multiple of the vector width.
#include <gtest/gtest.h>

#include <vector>

#include "common/rng.h"
#include "sim/camera_quantise.h"

namespace robocop::sim {
namespace {

TEST(CameraQuantise, TheVectorFormGivesThePlainLoopsBytes) {
  Rng rng(3);
  constexpr int kN = 3 * 321;  // a 321-pixel row: not a multiple of 8 or 32
  std::vector<float> linear(kN), noise(kN), gain(kN);
  for (int i = 0; i < kN; ++i) {
    linear[static_cast<size_t>(i)] = static_cast<float>(rng.uniform(-5.0, 400.0));
    noise[static_cast<size_t>(i)] = static_cast<float>(rng.normal());
    gain[static_cast<size_t>(i)] = static_cast<float>(rng.uniform(0.125, 8.0));
  }
  std::vector<std::uint8_t> table(kEncodeSize);
  for (int i = 0; i < kEncodeSize; ++i) table[static_cast<size_t>(i)] = static_cast<std::uint8_t>((i * 7) / 112);
  for (const std::uint8_t* encode : {static_cast<const std::uint8_t*>(nullptr), static_cast<const std::uint8_t*>(table.data())}) {
    const QuantiseArgs args{linear.data(), noise.data(), gain.data(), 4.0f, 0.6f, encode};
    std::vector<std::uint8_t> plain(kN), vector(kN);
    quantise_plain(args, plain.data(), 0, kN);
    if (!quantise_avx2(args, vector.data(), kN)) GTEST_SKIP() << "this CPU has no AVX2";
    EXPECT_EQ(plain, vector) << (encode ? "table response" : "linear response");
  }
}

}  // namespace
}  // namespace robocop::sim
