// The frame around a blob, as Perception measures it (perception.h): the
// floor test below a target's foot, whether its top fades into the dark and
// whether its foot is hidden behind something nearer (BlobSurroundings,
// targets.h).
#include <algorithm>
#include <array>

#include "vision/perception.h"

namespace robocop::vision {

namespace {
constexpr int kFootEndDivisor = 5;           // a fifth of the columns off each side: the foot's middle three fifths
constexpr int kFootBandMinRows = 3;          // [rows] a foot within this of the bottom stands on it…
constexpr int kFootBandDivisor = 30;         // …or within this part of the target's height (a lower foot arc)
constexpr int kOwnRowsAboveFoot = 4;         // [rows] the target's own brightness: its foot row and these above
constexpr int kFloorGapRows = 2;             // [rows] the floor from this far below the foot (the edge blurs)…
constexpr int kFloorEndRows = 5;             // …to before this far: close enough to be what it stands on
constexpr int kFloorQuantileDivisor = 4;     // the darker quarter below the foot must be floor-dark
constexpr int kBesideDivisor = 4;            // beside a blob: a quarter of its width (2 px or more) each side…
constexpr int kBesideMinPx = 2;
constexpr int kEdgeRowsDivisor = 8;          // …over an eighth of its height (2 rows or more) above and below its bottom
constexpr int kEdgeMinRows = 2;
constexpr std::uint8_t kInFrontBits =        // classes that stand in front rather than lie on the floor
    class_bit(ColourClass::Criminal) | class_bit(ColourClass::Hostage) | class_bit(ColourClass::Door);
}  // namespace

void Perception::lowest_rows(std::span<const Run> runs, int x0, int x1, int from_row) {
  foot_row_.assign(static_cast<std::size_t>(x1 - x0), -1);
  for (const Run& r : runs) {
    if (r.y < from_row) continue;
    for (int x = std::max(r.x0, x0); x < std::min(r.x1, x1); ++x) {
      int& f = foot_row_[static_cast<std::size_t>(x - x0)];
      f = std::max(f, r.y);
    }
  }
}

bool Perception::top_in_dark(const cv::Mat& bgr, const Blob& b, std::span<const Run> runs) const {
  const TargetOptions& o = options_.targets;
  if (b.y < o.dark_top_above_rows) return false;
  long own = 0, own_n = 0;
  for (const Run& r : runs) {
    if (r.y >= b.y + o.dark_top_rows) break;  // runs come in raster order
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(r.y) + 3 * r.x0;
    for (int x = r.x0; x < r.x1; ++x, p += 3) own += linear_[std::max({p[0], p[1], p[2]})];
    own_n += r.x1 - r.x0;
  }
  if (own_n == 0 || static_cast<double>(own) >= o.dark_top_fade * min_value_ * static_cast<double>(own_n))
    return false;  // a lit top: the silhouette's own
  const std::uint8_t* above = bgr.ptr<std::uint8_t>(b.y - o.dark_top_above_rows) + 3 * b.x;
  int dark = 0;
  const double dim = o.dark_top_above * min_value_;
  for (int x = 0; x < b.w; ++x, above += 3) dark += linear_[std::max({above[0], above[1], above[2]})] < dim;
  return dark >= o.dark_top_above_frac * b.w;
}

bool Perception::stands_on_floor(const cv::Mat& bgr, const Target& t, std::span<const Run> runs) {
  if (t.y + t.h >= camera_.height_px) return true;  // its foot is out of view: no evidence
  // The foot: in each of the middle three fifths of the target's columns, its
  // lowest pixel; the columns whose lowest pixel lies within a few rows of the
  // target's bottom stand on its floor contact (the others end at an occluder
  // or at the foot arc's raised sides).
  const int x0 = t.x + t.w / kFootEndDivisor, x1 = std::max(x0 + 1, t.x + t.w - t.w / kFootEndDivisor);
  const int bottom = t.y + t.h;  // first row below the target
  const int foot_band = std::max(kFootBandMinRows, t.h / kFootBandDivisor);
  lowest_rows(runs, x0, x1, bottom - foot_band);  // only feet in the bottom band count
  const cv::Mat& cls = classes();
  const std::uint8_t bit = class_bit(t.kind);
  // Brightest channel of the target's own pixels just above its foot, and of
  // what lies just below it: the dark floor for a cylinder, the wall for a
  // painted patch. Pixels of either target colour or of a door frame there
  // are something standing in front, not evidence; the white line may cross
  // below a foot, so the test asks only that the darker quarter of what is
  // left be floor-dark.
  long own = 0, own_n = 0;
  std::array<int, 256> histogram{};
  int below_n = 0;
  for (int x = x0; x < x1; ++x) {
    const int foot = foot_row_[static_cast<std::size_t>(x - x0)];
    if (foot < bottom - foot_band) continue;
    for (int y = std::max(t.y, foot - kOwnRowsAboveFoot); y <= foot; ++y) {
      const std::uint8_t* p = bgr.ptr<std::uint8_t>(y) + 3 * x;
      if (cls.ptr<std::uint8_t>(y)[x] == bit) {
        own += linear_[std::max({p[0], p[1], p[2]})];
        ++own_n;
      }
    }
    for (int y = foot + kFloorGapRows; y < std::min(foot + kFloorEndRows, camera_.height_px); ++y) {
      const std::uint8_t* p = bgr.ptr<std::uint8_t>(y) + 3 * x;
      if (!(cls.ptr<std::uint8_t>(y)[x] & kInFrontBits)) {
        ++histogram[linear_[std::max({p[0], p[1], p[2]})]];
        ++below_n;
      }
    }
  }
  if (own_n == 0 || below_n == 0) return true;
  int quartile = 0;
  for (int seen = histogram[0]; kFloorQuantileDivisor * seen < below_n;
       seen += histogram[static_cast<std::size_t>(++quartile)]) {
  }
  return quartile < options_.targets.floor_contrast * static_cast<double>(own) / static_cast<double>(own_n);
}

namespace {

// Mean brightest channel over columns [x0, x1) and rows [y0, y1) (clipped
// to the image); -1 when that holds no pixel.
double mean_level(const cv::Mat& bgr, int x0, int x1, int y0, int y1) {
  x0 = std::max(x0, 0);
  x1 = std::min(x1, bgr.cols);
  y0 = std::max(y0, 0);
  y1 = std::min(y1, bgr.rows);
  if (x0 >= x1 || y0 >= y1) return -1.0;
  long sum = 0;
  for (int y = y0; y < y1; ++y) {
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(y) + 3 * x0;
    for (int x = x0; x < x1; ++x, p += 3) sum += std::max({p[0], p[1], p[2]});
  }
  return static_cast<double>(sum) / ((x1 - x0) * (y1 - y0));
}

// Whether, just beside the blob on either side, the brightness steps from
// the rows above its bottom to the rows below (as an occlusion edge does,
// TargetOptions::edge_step_*): the top edge of something nearer that hides
// its foot. A patch painted on a wall has the same wall beside it above and
// below its bottom.
bool occluder_edge_beside(const cv::Mat& bgr, const Blob& b, const TargetOptions& o) {
  const int side = std::max(kBesideMinPx, b.w / kBesideDivisor), rows = std::max(kEdgeMinRows, b.h / kEdgeRowsDivisor);
  const int bottom = b.y + b.h;
  for (const int x0 : {b.x - side, b.x + b.w}) {
    const double above = mean_level(bgr, x0, x0 + side, bottom - rows, bottom);
    const double below = mean_level(bgr, x0, x0 + side, bottom + 1, bottom + 1 + rows);
    if (above >= 0.0 && below >= 0.0 &&
        std::abs(above - below) > o.edge_step_frac * std::max(above, below) + o.edge_step_levels)
      return true;
  }
  return false;
}

}  // namespace

bool Perception::foot_hidden(const cv::Mat& bgr, const Blob& b, std::span<const Run> runs, const MeasuredBox& box) {
  const TargetOptions& o = options_.targets;
  const int bottom = b.y + b.h;  // first row below the blob
  if (b.y <= 0 || bottom >= camera_.height_px || b.x <= 0 || b.x + b.w >= camera_.width_px) return false;
  // Where a cylinder whose top is the blob's would stand.
  const auto near = camera_.distance_from_top(box.y);
  const auto foot = near ? camera_.row_of(*near, 0.0) : std::nullopt;
  if (!foot) return false;
  const double hidden_rows = *foot - (box.y + box.h);  // in the ideal image; the frame's rows below follow
  if (hidden_rows < o.hidden_foot_min_frac * camera_.height_rows_at(*near) || !occluder_edge_beside(bgr, b, o))
    return false;
  const int end = std::min(camera_.height_px, bottom + static_cast<int>(hidden_rows) + o.hidden_foot_below_rows);
  // In the middle three fifths of its columns, from just below its lowest
  // pixel down past that foot row: something nearer — neither floor-dark
  // (under floor_contrast of its own brightest channel, as the floor test)
  // nor its own colour.
  const int x0 = b.x + b.w / kFootEndDivisor, x1 = std::max(x0 + 1, b.x + b.w - b.w / kFootEndDivisor);
  lowest_rows(runs, x0, x1, b.y);
  const cv::Mat& cls = classes();
  const std::uint8_t bit = class_bit(b.cls);
  long own = 0, own_n = 0;
  for (int x = x0; x < x1; ++x) {
    const int f = foot_row_[static_cast<std::size_t>(x - x0)];
    for (int y = std::max(b.y, f - kOwnRowsAboveFoot); f >= 0 && y <= f; ++y) {
      if (cls.ptr<std::uint8_t>(y)[x] != bit) continue;
      const std::uint8_t* p = bgr.ptr<std::uint8_t>(y) + 3 * x;
      own += linear_[std::max({p[0], p[1], p[2]})];
      ++own_n;
    }
  }
  if (own_n == 0) return false;
  const double floor_dark = o.floor_contrast * static_cast<double>(own) / static_cast<double>(own_n);
  // Counted apart above and below the foot row: the occluder must reach past
  // it, not end on the floor line of the wall a patch is painted on.
  const int foot_at = bottom + static_cast<int>(hidden_rows);
  std::array<long, 2> checked{}, occluded{};
  for (int x = x0; x < x1; ++x) {
    const int f = foot_row_[static_cast<std::size_t>(x - x0)];
    if (f < 0) continue;
    for (int y = f + kFloorGapRows; y < end; ++y) {
      const std::uint8_t c = cls.ptr<std::uint8_t>(y)[x];
      const std::uint8_t* p = bgr.ptr<std::uint8_t>(y) + 3 * x;
      const std::size_t k = y >= foot_at ? 1 : 0;
      ++checked[k];
      occluded[k] += c != bit && ((c & kInFrontBits) || linear_[std::max({p[0], p[1], p[2]})] >= floor_dark);
    }
  }
  auto enough = [&](std::size_t k) {
    return checked[k] > 0 && static_cast<double>(occluded[k]) >= o.hidden_foot_occluded_frac * static_cast<double>(checked[k]);
  };
  // A foot row below the image: the occluder runs off its bottom, nearer still.
  return enough(0) && (foot_at >= camera_.height_px || enough(1));
}

}  // namespace robocop::vision
