// The floor raster's row look-up (FloorMap::levels, vectorised, with AVX2
// gathers where the CPU has them) against the one-point look-up (level()):
// the same value for points on the line, on the plain floor, on the raster's
// edges and off it, and for rows whose length is not a multiple of 8.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "common/rng.h"
#include "sim/arena_generator.h"
#include "sim/world.h"

namespace robocop::sim {
namespace {

TEST(FloorMap, RowLookUpsEqualLevel) {
  const World world(default_arena());
  const FloorMap& floor = world.floor();
  Rng rng(11);
  constexpr int kN = 1003;
  std::vector<float> x(kN), y(kN), got(kN);
  std::vector<std::int32_t> scratch(kN);
  const double x0 = floor.origin_x_m(), y0 = floor.origin_y_m();
  const double w = floor.cells().cols * kFloorCell_m, h = floor.cells().rows * kFloorCell_m;
  const auto& line = world.line().points;
  for (int i = 0; i < kN; ++i) {
    const auto k = static_cast<size_t>(i);
    if (i % 3 == 0) {  // near the line, where the cells vary
      const Vec2 p = line[k * 7 % line.size()];
      x[k] = static_cast<float>(p.x + rng.uniform(-0.02, 0.02));
      y[k] = static_cast<float>(p.y + rng.uniform(-0.02, 0.02));
    } else {  // anywhere, 10 % beyond the raster on every side
      x[k] = static_cast<float>(x0 + rng.uniform(-0.1, 1.1) * w);
      y[k] = static_cast<float>(y0 + rng.uniform(-0.1, 1.1) * h);
    }
  }
  x[1] = static_cast<float>(x0);  // the raster's corner cells
  y[1] = static_cast<float>(y0);
  x[2] = std::numeric_limits<float>::quiet_NaN();
  floor.levels(x.data(), y.data(), kN, 0.5f, scratch.data(), got.data());
  int on_line = 0;
  for (int i = 0; i < kN; ++i) {
    const auto k = static_cast<size_t>(i);
    const std::uint8_t want = floor.level(x[k], y[k]);
    ASSERT_EQ(got[k], static_cast<float>(want) * 0.5f) << "point " << i << " at " << x[k] << ", " << y[k];
    on_line += want > 100;
  }
  EXPECT_GT(on_line, 50) << "the points near the line should meet it";
}

}  // namespace
}  // namespace robocop::sim
