#include "vision/blob_split.h"

#include <algorithm>
#include <utility>
#include <cmath>
#include <cstdlib>

namespace robocop::vision {

namespace {

// A glossy highlight's edge: white light added to a paint raises its dimmest
// channel about as much as its brightest (a specular reflection is
// uncoloured), where the step from one cylinder's shading to another's scales
// the channels together. Such a step is no occlusion edge; the ratio is the
// highlight joins' (HighlightOptions::white_step_den), one rule for both.
bool white_light_step(int d_hi, int d_lo, double den) {
  return d_hi != 0 && (d_hi > 0) == (d_lo > 0) && den * std::abs(d_lo) >= std::abs(d_hi);
}
constexpr int kClippedLevel = 250;  // a channel this bright has lost its value (colour_model.h clips at 252)
constexpr std::size_t kMinEdgeColumns = 8;  // [upright columns] a narrower blob is too narrow for an occlusion edge
constexpr std::size_t kNeighbourColumns = 2;  // [columns] a neighbouring part is this wide or more
constexpr int kFixedOne = 256;      // 1.0 in the edge test's fixed-point arithmetic
}  // namespace

void BlobSplitter::reserve(int width_px, int height_px) {
  const auto w = static_cast<std::size_t>(width_px) + 2;
  profile_.top.reserve(w);
  profile_.bottom.reserve(w);
  profile_.top_clipped.reserve(w);
  cuts_.reserve(2 * w + 4);
  firm_cuts_.reserve(w);
  edge_votes_.reserve(w);
  scratch_.notch_left.reserve(w);
  scratch_.notch_right.reserve(w);
  scratch_.nearest_before.reserve(w + 1);
  row_scale_.reserve(static_cast<std::size_t>(height_px));
  row_inverse_.reserve(static_cast<std::size_t>(height_px));
}

double BlobSplitter::upright(double x, int row) const {
  return cx_ + (x - cx_) * row_scale_[static_cast<std::size_t>(row - blob_y_)];
}

bool BlobSplitter::behind_neighbour(std::size_t part, int margin) const {
  const ColumnExtent own = profile_.extent(cuts_[part], cuts_[part + 1]);
  auto hides = [&](std::size_t from, std::size_t to) {
    const ColumnExtent n = profile_.extent(from, to);
    return n.bottom >= own.bottom + margin && n.top <= own.top - margin;
  };
  std::size_t left = part, right = part + 1;
  while (left > 0 && cuts_[part] - cuts_[left] < kNeighbourColumns) --left;
  while (right + 1 < cuts_.size() && cuts_[right] - cuts_[part + 1] < kNeighbourColumns) ++right;
  return (left < part && hides(cuts_[left], cuts_[part])) ||
         (right > part + 1 && hides(cuts_[part + 1], cuts_[right]));
}

int BlobSplitter::column(std::size_t at, int row) const {
  if (at == 0) return blob_x0_;
  if (at >= cuts_.back()) return blob_x1_;
  // First pixel whose centre lies at or right of the cut's upright column.
  const double c =
      cx_ + (profile_.origin + static_cast<double>(at) - cx_) * row_inverse_[static_cast<std::size_t>(row - blob_y_)];
  return std::clamp(static_cast<int>(std::ceil(c - 0.5)), blob_x0_, blob_x1_);
}

void BlobSplitter::bin_columns(const Blob& b, std::span<const Run> runs, const CameraModel& camera) {
  // Upright columns (camera_model.h): the blob's pixels binned by the vertical
  // they lie on, measured along its bottom row, so that leaning cylinder sides
  // and the occlusion boundaries between them fall on bin boundaries.
  blob_x0_ = b.x;
  blob_x1_ = b.x + b.w;
  blob_y_ = b.y;
  profile_.y0 = b.y;
  profile_.rows = b.h;
  cx_ = camera.cx();
  ref_row_ = b.y + b.h - 0.5;
  vanishing_ = camera.vanishing_row();
  row_scale_.resize(static_cast<std::size_t>(b.h));
  row_inverse_.resize(static_cast<std::size_t>(b.h));
  for (int y = 0; y < b.h; ++y) {
    const double scale = CameraModel::lean_scale_from(vanishing_, b.y + y + 0.5, ref_row_);
    row_scale_[static_cast<std::size_t>(y)] = scale;
    row_inverse_[static_cast<std::size_t>(y)] = 1.0 / scale;
  }
  double left = b.x + b.w, right = b.x;
  for (const Run& r : runs) {
    left = std::min(left, upright(r.x0, r.y));
    right = std::max(right, upright(r.x1, r.y));
  }
  profile_.origin = std::floor(left);
  const auto w = static_cast<std::size_t>(std::max(1.0, std::ceil(right) - profile_.origin));
  profile_.top.assign(w, b.y + b.h);
  profile_.bottom.assign(w, b.y - 1);
}

std::pair<std::size_t, std::size_t> BlobSplitter::bins_of(const Run& r) const {
  const std::size_t w = profile_.width();
  const double u0 = upright(r.x0, r.y) - profile_.origin, u1 = upright(r.x1, r.y) - profile_.origin;
  auto k0 = static_cast<std::size_t>(std::max(0.0, std::ceil(u0 - 0.5)));
  auto k1 = static_cast<std::size_t>(std::max(0.0, std::ceil(u1 - 0.5)));
  k1 = std::min(k1, w);
  if (k0 >= k1) {
    k0 = std::min(w - 1, static_cast<std::size_t>(std::max(0.0, (u0 + u1) / 2.0)));
    k1 = k0 + 1;
  }
  return {k0, k1};
}

void BlobSplitter::build_profiles(std::span<const Run> runs) {
  int* top = profile_.top.data();
  int* bottom = profile_.bottom.data();
  for (const Run& r : runs) {
    const auto [k0, k1] = bins_of(r);
    const int y = r.y, n = static_cast<int>(k1) - static_cast<int>(k0), from = static_cast<int>(k0);
    for (int k = from; k < from + n; ++k) {
      const int t = top[k], u = bottom[k];
      top[k] = t < y ? t : y;
      bottom[k] = u > y ? u : y;
    }
  }
}

void BlobSplitter::mark_clipped_tops(const cv::Mat& bgr) {
  const std::size_t w = profile_.width();
  profile_.top_clipped.assign(w, 0);
  for (std::size_t k = 0; k < w; ++k) {
    if (!profile_.filled(k) || profile_.top[k] <= 0) continue;
    const int y = profile_.top[k] - 1;
    const double inverse = y >= blob_y_ ? row_inverse_[static_cast<std::size_t>(y - blob_y_)]
                                        : 1.0 / CameraModel::lean_scale_from(vanishing_, y + 0.5, ref_row_);
    const double column = cx_ + (profile_.origin + static_cast<double>(k) + 0.5 - cx_) * inverse;
    const int x = std::clamp(static_cast<int>(std::lround(column - 0.5)), 0, bgr.cols - 1);
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(y) + 3 * x;
    profile_.top_clipped[k] = std::max({p[0], p[1], p[2]}) >= kClippedLevel;
  }
}

void BlobSplitter::count_edge_votes(const cv::Mat& bgr, std::span<const Run> runs, const EdgeBand& band,
                                    const TargetOptions& options) {
  // Integer arithmetic: step·256 > frac·256·max + levels·256.
  const std::size_t w = profile_.width();
  edge_votes_.assign(w, 0);
  const int frac = static_cast<int>(options.edge_step_frac * kFixedOne);
  const int offset = options.edge_step_levels * kFixedOne;
  for (const Run& r : runs) {
    if (r.y < band.row0 || r.y >= band.row1 || (r.y - band.row0) % band.stride != 0) continue;
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(r.y) + 3 * r.x0;
    // Brightest and dimmest channel, in linear levels.
    const auto levels = [this](const std::uint8_t* q) {
      const std::uint8_t hi = std::max({q[0], q[1], q[2]}), lo = std::min({q[0], q[1], q[2]});
      return linearise_ ? std::pair<int, int>{linear_[hi], linear_[lo]} : std::pair<int, int>{hi, lo};
    };
    auto [prev, prev_lo] = levels(p);
    const double scale = row_scale_[static_cast<std::size_t>(r.y - blob_y_)];
    // u(x) − origin + ½ = at + x·scale; truncation rounds it where it counts
    // (below 0 the clamp takes over).
    const double at = cx_ - cx_ * scale - profile_.origin + 0.5;
    for (int x = r.x0 + 1; x < r.x1; ++x) {
      p += 3;
      const auto [v, lo] = levels(p);
      const bool step = std::abs(v - prev) * kFixedOne > frac * std::max(v, prev) + offset;
      if (step && !white_light_step(v - prev, lo - prev_lo, options.highlight.white_step_den)) {
        // The step between pixels x−1 and x: at upright column u(x).
        const auto k = static_cast<long>(at + x * scale);
        ++edge_votes_[static_cast<std::size_t>(std::clamp(k, 0L, static_cast<long>(w) - 1))];
      }
      prev = v;
      prev_lo = lo;
    }
  }
}

void BlobSplitter::find_cuts(const cv::Mat& bgr, std::span<const Run> runs, const CameraModel& camera,
                             const TargetOptions& options) {
  cuts_.clear();
  cuts_.push_back(0);
  find_step_cuts(profile_, step_jump_px(profile_.rows), cuts_);
  find_firm_cuts(profile_, camera, firm_cuts_);
  // Occlusion edges: where one cylinder stands in front of another of the
  // same colour, the brightness steps between neighbouring columns along most
  // of their common height (the tutorial's edge test, across columns only);
  // the smooth shading of a single cylinder does not.
  if (profile_.width() >= kMinEdgeColumns) {
    const EdgeBand band = edge_band(profile_.y0, profile_.rows);
    count_edge_votes(bgr, runs, band, options);
    find_edge_cuts(profile_, edge_votes_, band, options.edge_rows_frac, cuts_);
  }
  cuts_.insert(cuts_.end(), firm_cuts_.begin(), firm_cuts_.end());
  std::sort(cuts_.begin(), cuts_.end());
  cuts_.erase(std::unique(cuts_.begin(), cuts_.end()), cuts_.end());
  cuts_.push_back(profile_.width());
}

std::span<const std::size_t> BlobSplitter::cut(const cv::Mat& bgr, const Blob& b, std::span<const Run> runs,
                                               const CameraModel& camera, const TargetOptions& options) {
  bin_columns(b, runs, camera);
  build_profiles(runs);
  mark_clipped_tops(bgr);
  // 1. Cuts at steps, firm two-sided steps and occlusion edges.
  find_cuts(bgr, runs, camera, options);
  // 2. Neighbours that are one cylinder are joined again.
  join_one_cylinder_parts(profile_, camera, options, firm_cuts_, cuts_);
  // 3. A part wider than one target at its floor distance: cut at the deepest
  // notch between two bottom arcs, else peel off the nearest cylinder (repeat
  // while parts stay too wide).
  split_wide_parts(profile_, camera, options, scratch_, cuts_);
  return {cuts_.data(), cuts_.size()};
}

}  // namespace robocop::vision
