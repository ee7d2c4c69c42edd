// The floor as a raster: reflectance of the dark floor and the white line,
// sampled every `kFloorCell_m` over the arena's bounding box plus a margin.
//
// Built once per arena; both the camera renderer and the line sensors read it,
// so they agree on where the line is. The line is drawn anti-aliased from the
// dense line (arena_geometry.h): cells on the line edge get intermediate values.
// Outside the rooms the floor has the `outside` reflectance.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

#include "sim/arena.h"
#include "sim/arena_geometry.h"
#include "sim/materials.h"

namespace robocop::sim {

inline constexpr double kFloorCell_m = 0.002;

class FloorMap {
public:
  FloorMap(const Arena& arena, const DenseLine& line, const Materials& materials);

  // Reflectance at world point (x, y) in [0, 1] (nearest cell).
  float reflectance(double x_m, double y_m) const {
    const int cx = static_cast<int>((x_m - origin_x_) * inv_cell_);
    const int cy = static_cast<int>((y_m - origin_y_) * inv_cell_);
    if (cx < 0 || cy < 0 || cx >= cells_.cols || cy >= cells_.rows) return outside_;
    return cells_.ptr<std::uint8_t>(cy)[cx] * (1.0f / 255.0f);
  }

  const cv::Mat& cells() const { return cells_; }  // CV_8UC1, row 0 = south
  double origin_x_m() const { return origin_x_; }
  double origin_y_m() const { return origin_y_; }

private:
  cv::Mat cells_;
  double origin_x_ = 0.0, origin_y_ = 0.0, inv_cell_ = 1.0 / kFloorCell_m;
  float outside_ = 0.0f;
};

}  // namespace robocop::sim
