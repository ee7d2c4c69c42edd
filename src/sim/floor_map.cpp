#include "sim/floor_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "common/multiversion.h"

#ifdef ROBOCOP_AVX2_PATH
#include <immintrin.h>
#endif

namespace robocop::sim {

FloorMap::FloorMap(const Arena& arena, const DenseLine& line, const Materials& materials) {
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
  bool first = true;
  for (const Room& r : arena.rooms) {
    const double x0 = r.origin_m.x, y0 = r.origin_m.y, x1 = x0 + r.size_m.x, y1 = y0 + r.size_m.y;
    if (first) { min_x = x0; min_y = y0; max_x = x1; max_y = y1; first = false; }
    min_x = std::min(min_x, x0); min_y = std::min(min_y, y0);
    max_x = std::max(max_x, x1); max_y = std::max(max_y, y1);
  }
  constexpr double kMargin_m = 0.5;
  origin_x_ = min_x - kMargin_m;
  origin_y_ = min_y - kMargin_m;
  const int cols = static_cast<int>(std::ceil((max_x - min_x + 2 * kMargin_m) / kFloorCell_m));
  const int rows = static_cast<int>(std::ceil((max_y - min_y + 2 * kMargin_m) / kFloorCell_m));
  outside_ = materials.outside;
  const auto level = [](float reflectance) { return cv::Scalar(std::round(reflectance * 255.0f)); };
  cells_ = cv::Mat(rows, cols, CV_8UC1, level(materials.outside));
  for (const Room& r : arena.rooms) {
    const cv::Point p0(static_cast<int>((r.origin_m.x - origin_x_) / kFloorCell_m),
                       static_cast<int>((r.origin_m.y - origin_y_) / kFloorCell_m));
    const cv::Point p1(static_cast<int>((r.origin_m.x + r.size_m.x - origin_x_) / kFloorCell_m),
                       static_cast<int>((r.origin_m.y + r.size_m.y - origin_y_) / kFloorCell_m));
    cv::rectangle(cells_, p0, p1, level(materials.floor), cv::FILLED);
  }
  // The line, with sub-cell precision (shift = 4 bits) and anti-aliased edges.
  constexpr int kShift = 4;
  const double scale = (1 << kShift) / kFloorCell_m;
  std::vector<cv::Point> pts;
  pts.reserve(line.points.size());
  for (const Vec2& p : line.points)
    pts.emplace_back(static_cast<int>(std::lround((p.x - origin_x_) * scale)),
                     static_cast<int>(std::lround((p.y - origin_y_) * scale)));
  const int thickness = std::max(1, static_cast<int>(std::lround(arena.line_width_m / kFloorCell_m)));
  if (pts.size() >= 2)
    cv::polylines(cells_, pts, false, level(materials.line), thickness, cv::LINE_AA, kShift);
  outside_level_ = static_cast<std::uint8_t>(std::lround(materials.outside * 255.0f));
  build_tiles();
}

void FloorMap::build_tiles() {
  // Pad the raster to whole tiles with the outside level.
  const int tcols = (cells_.cols + kTileSize - 1) / kTileSize, trows = (cells_.rows + kTileSize - 1) / kTileSize;
  cv::Mat padded(trows * kTileSize, tcols * kTileSize, CV_8UC1, cv::Scalar(outside_level_));
  cells_.copyTo(padded(cv::Rect(0, 0, cells_.cols, cells_.rows)));
  tile_cols_ = tcols;
  tile_index_.assign(static_cast<size_t>(tcols) * static_cast<size_t>(trows), 0);
  detail_.clear();
  // Uniform tiles of one level share one tile of cells, so a look-up never branches on the kind of tile.
  std::array<std::int32_t, 256> uniform_tile;
  uniform_tile.fill(-1);
  const auto shared_tile = [&](std::uint8_t level) {
    if (uniform_tile[level] < 0) {
      uniform_tile[level] = static_cast<std::int32_t>(detail_.size() / kTileCells);
      detail_.insert(detail_.end(), kTileCells, level);
    }
    return uniform_tile[level];
  };
  outside_tile_ = shared_tile(outside_level_);
  for (int ty = 0; ty < trows; ++ty)
    for (int tx = 0; tx < tcols; ++tx) {
      const cv::Mat tile = padded(cv::Rect(tx * kTileSize, ty * kTileSize, kTileSize, kTileSize));
      double lo = 0, hi = 0;
      cv::minMaxLoc(tile, &lo, &hi);
      std::int32_t& entry = tile_index_[static_cast<size_t>(ty * tcols + tx)];
      if (lo == hi) {
        entry = shared_tile(static_cast<std::uint8_t>(lo));
        continue;
      }
      entry = static_cast<std::int32_t>(detail_.size() / kTileCells);
      for (int r = 0; r < kTileSize; ++r) {
        const std::uint8_t* row = tile.ptr<std::uint8_t>(r);
        detail_.insert(detail_.end(), row, row + kTileSize);
      }
    }
  detail_.insert(detail_.end(), kGatherPad, 0);  // a 4-byte gather at the last cell stays inside
  origin_xf_ = static_cast<float>(origin_x_);
  origin_yf_ = static_cast<float>(origin_y_);
  inv_cellf_ = static_cast<float>(inv_cell_);
  cols_f_ = static_cast<float>(cells_.cols);
  rows_f_ = static_cast<float>(cells_.rows);
}

#ifdef ROBOCOP_AVX2_PATH
// Eight points a step, the plain loops' arithmetic in the same order; the
// tiles and then the cells gathered (a cell read as the low byte of 4).
ROBOCOP_AVX2 int FloorMap::levels_avx2(const float* x_m, const float* y_m, int n, float scale, float* out) const {
  const __m256 ox = _mm256_set1_ps(origin_xf_), oy = _mm256_set1_ps(origin_yf_), inv = _mm256_set1_ps(inv_cellf_);
  const __m256 cols = _mm256_set1_ps(cols_f_), rows = _mm256_set1_ps(rows_f_), zero = _mm256_setzero_ps();
  const __m256i tile_cols = _mm256_set1_epi32(tile_cols_), mask = _mm256_set1_epi32(kTileMask);
  const __m256i outside = _mm256_set1_epi32(outside_tile_ * static_cast<std::int32_t>(kTileCells));
  const auto* cells = reinterpret_cast<const int*>(detail_.data());
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 fx = _mm256_mul_ps(_mm256_sub_ps(_mm256_loadu_ps(x_m + i), ox), inv);
    const __m256 fy = _mm256_mul_ps(_mm256_sub_ps(_mm256_loadu_ps(y_m + i), oy), inv);
    const __m256 inside = _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(fx, zero, _CMP_GE_OQ), _mm256_cmp_ps(fy, zero, _CMP_GE_OQ)),
                                        _mm256_and_ps(_mm256_cmp_ps(fx, cols, _CMP_LT_OQ), _mm256_cmp_ps(fy, rows, _CMP_LT_OQ)));
    const __m256i cx = _mm256_cvttps_epi32(_mm256_and_ps(fx, inside)), cy = _mm256_cvttps_epi32(_mm256_and_ps(fy, inside));
    const __m256i tile = _mm256_add_epi32(_mm256_mullo_epi32(_mm256_srai_epi32(cy, kTileShift), tile_cols),
                                          _mm256_srai_epi32(cx, kTileShift));
    const __m256i t = _mm256_i32gather_epi32(tile_index_.data(), tile, 4);
    const __m256i place = _mm256_or_si256(_mm256_slli_epi32(_mm256_and_si256(cy, mask), kTileShift), _mm256_and_si256(cx, mask));
    const __m256i at = _mm256_blendv_epi8(outside, _mm256_add_epi32(_mm256_slli_epi32(t, 2 * kTileShift), place),
                                          _mm256_castps_si256(inside));
    const __m256i level = _mm256_and_si256(_mm256_i32gather_epi32(cells, at, 1), _mm256_set1_epi32(0xff));
    _mm256_storeu_ps(out + i, _mm256_mul_ps(_mm256_cvtepi32_ps(level), _mm256_set1_ps(scale)));
  }
  return i;
}
#endif

void FloorMap::levels(const float* x_m, const float* y_m, int n, float scale, std::int32_t* cell, float* out) const {
  int from = 0;
#ifdef ROBOCOP_AVX2_PATH
  if (cpu_has_avx2()) from = levels_avx2(x_m, y_m, n, scale, out);
#endif
  levels_plain(x_m, y_m, from, n, scale, cell, out);
}

ROBOCOP_MULTIVERSION
void FloorMap::levels_plain(const float* x_m, const float* y_m, int from, int n, float scale, std::int32_t* cell,
                            float* out) const {
  // Two loops: the cells' places (vectorised: no gathers, no branches), then the look-ups (two
  // independent loads a point). The members are copied first: stores through `cell` and `out`
  // could otherwise alias them. A point off the raster reads cell 0 of the outside tile.
  const float ox = origin_xf_, oy = origin_yf_, inv = inv_cellf_, cols = cols_f_, rows = rows_f_;
  const std::int32_t tile_cols = tile_cols_, off_raster = -1;
  for (int i = from; i < n; ++i) {
    const float fx = (x_m[i] - ox) * inv, fy = (y_m[i] - oy) * inv;
    const bool inside = (fx >= 0.0f) & (fy >= 0.0f) & (fx < cols) & (fy < rows);  // no branches
    const int cx = static_cast<int>(inside ? fx : 0.0f), cy = static_cast<int>(inside ? fy : 0.0f);
    // tile number · 256 + the cell's place in its tile
    const std::int32_t place = (((cy >> kTileShift) * tile_cols + (cx >> kTileShift)) << (2 * kTileShift)) |
                               ((cy & kTileMask) << kTileShift) | (cx & kTileMask);
    cell[i] = inside ? place : off_raster;
  }
  const std::int32_t* tiles = tile_index_.data();
  const std::uint8_t* cells = detail_.data();
  const std::int32_t outside = outside_tile_ * static_cast<std::int32_t>(kTileCells);
  for (int i = from; i < n; ++i) {
    const std::int32_t c = cell[i];
    const std::int32_t at = c < 0 ? outside : tiles[c >> (2 * kTileShift)] * static_cast<std::int32_t>(kTileCells) +
                                                  (c & static_cast<std::int32_t>(kTileCells - 1));
    out[i] = static_cast<float>(cells[at]) * scale;
  }
}

}  // namespace robocop::sim
