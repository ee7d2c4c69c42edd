// The floor as a raster: reflectance of the dark floor and the white line,
// sampled every `kFloorCell_m` over the arena's bounding box plus a margin.
//
// Built once per arena; both the camera renderer and the line sensors read it,
// so they agree on where the line is. The line is drawn anti-aliased from the
// dense line (arena_geometry.h): cells on the line edge get intermediate values.
// Outside the rooms the floor has the `outside` reflectance.
//
// For speed the raster is also stored in 16 × 16-cell tiles: the tiles that
// are all one value (most of the floor) share one tile of cells per value,
// the others (along the line and the room edges) keep their own, 256 bytes
// each, so a look-up is two loads and no branch on the kind of tile. The renderer's
// per-pixel look-ups then stay in cache; level() and reflectance() read the
// tiles and agree with cells() exactly.
#pragma once

#include <cstdint>
#include <vector>
#include <opencv2/core.hpp>

#include "sim/arena.h"
#include "sim/arena_geometry.h"
#include "sim/materials.h"

namespace robocop::sim {

inline constexpr double kFloorCell_m = 0.002;

class FloorMap {
public:
  FloorMap(const Arena& arena, const DenseLine& line, const Materials& materials);

  // Reflectance at world point (x, y) in [0, 1] (the cell containing it).
  float reflectance(double x_m, double y_m) const {
    return level(static_cast<float>(x_m), static_cast<float>(y_m)) * (1.0f / 255.0f);
  }

  // The same as an 8-bit level (reflectance · 255), from the tiles.
  std::uint8_t level(float x_m, float y_m) const {
    const float fx = (x_m - origin_xf_) * inv_cellf_, fy = (y_m - origin_yf_) * inv_cellf_;
    if (!(fx >= 0.0f && fy >= 0.0f && fx < cols_f_ && fy < rows_f_)) return outside_level_;
    const int cx = static_cast<int>(fx), cy = static_cast<int>(fy);
    const std::int32_t t = tile_index_[static_cast<size_t>((cy >> kTileShift) * tile_cols_ + (cx >> kTileShift))];
    return detail_[static_cast<size_t>(t) * kTileCells + static_cast<size_t>(((cy & kTileMask) << kTileShift) | (cx & kTileMask))];
  }

  // level(x[i], y[i]) · scale into out[i], i < n, in loops that vectorise
  // (with AVX2, gathers); `cell` is n ints of scratch space. The same values
  // as level() (tests/unit/sim: FloorMap.RowLookUpsEqualLevel).
  void levels(const float* x_m, const float* y_m, int n, float scale, std::int32_t* cell, float* out) const;

  const cv::Mat& cells() const { return cells_; }  // CV_8UC1, row 0 = south
  double origin_x_m() const { return origin_x_; }
  double origin_y_m() const { return origin_y_; }

private:
  static constexpr int kTileShift = 4, kTileSize = 1 << kTileShift, kTileMask = kTileSize - 1;
  static constexpr size_t kTileCells = kTileSize * kTileSize;
  void build_tiles();
  // levels() by the plain loops over [from, n), and (x86-64 with AVX2) by the
  // vector instructions over a prefix, returning its length.
  void levels_plain(const float* x_m, const float* y_m, int from, int n, float scale, std::int32_t* cell,
                    float* out) const;
  int levels_avx2(const float* x_m, const float* y_m, int n, float scale, float* out) const;
  static constexpr int kGatherPad = 3;  // bytes after the last tile
  cv::Mat cells_;
  std::vector<std::int32_t> tile_index_;  // the tile's cells in detail_ (uniform tiles of a level share theirs)
  std::int32_t outside_tile_ = 0;          // a tile of the outside level, for points off the raster
  std::vector<std::uint8_t> detail_;
  int tile_cols_ = 0;
  float origin_xf_ = 0, origin_yf_ = 0, inv_cellf_ = 0, cols_f_ = 0, rows_f_ = 0;
  std::uint8_t outside_level_ = 0;
  double origin_x_ = 0.0, origin_y_ = 0.0, inv_cell_ = 1.0 / kFloorCell_m;
  float outside_ = 0.0f;
};

}  // namespace robocop::sim
