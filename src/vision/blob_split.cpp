#include "vision/blob_split.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>

namespace robocop::vision {

namespace {
constexpr int kClippedLevel = 250;  // a channel this bright has lost its value (colour_model.h clips at 252)
}  // namespace

void BlobSplitter::reserve(int width_px, int height_px) {
  const auto w = static_cast<std::size_t>(width_px) + 2;
  col_top_.reserve(w);
  col_bottom_.reserve(w);
  cuts_.reserve(2 * w + 4);
  firm_cuts_.reserve(w);
  edge_votes_.reserve(w);
  notch_left_.reserve(w);
  notch_right_.reserve(w);
  nearest_before_.reserve(w + 1);
  row_scale_.reserve(static_cast<std::size_t>(height_px));
  row_inverse_.reserve(static_cast<std::size_t>(height_px));
  top_clipped_.reserve(w);
}

double BlobSplitter::upright(double x, int row) const {
  return cx_ + (x - cx_) * row_scale_[static_cast<std::size_t>(row - blob_y_)];
}

BlobSplitter::Extent BlobSplitter::extent(std::size_t from, std::size_t to) const {
  Extent x{blob_y_ + blob_h_, blob_y_ - 1};
  for (std::size_t k = from; k < to && k < col_top_.size(); ++k)
    if (filled(k)) {
      x.bottom = std::max(x.bottom, col_bottom_[k]);
      x.top = std::min(x.top, col_top_[k]);
    }
  return x;
}

void BlobSplitter::find_firm_cuts(const CameraModel& camera) {
  // Nearer on both ends: where the top rises and the bottom drops together
  // between two flat stretches of columns, by more than a cylinder's own rim
  // and foot arcs curve at that distance, a nearer cylinder begins — however
  // small the steps (a pair at nearly one distance). Such cuts are firm: step
  // 2 does not join them again.
  firm_cuts_.clear();
  const std::size_t w = col_top_.size();
  for (std::size_t k = 3; k + 3 < w; ++k) {
    const std::size_t l0 = k - 3, r0 = k + 1;
    bool flat = true;
    for (std::size_t i = 0; i < 3 && flat; ++i) {
      const std::size_t l = l0 + i, r = r0 + i;
      flat = filled(l) && filled(r) && col_top_[l] == col_top_[l0] && col_bottom_[l] == col_bottom_[l0] &&
             col_top_[r] == col_top_[r0] && col_bottom_[r] == col_bottom_[r0] && top_clipped_[l] == 0 &&
             top_clipped_[r] == 0;
    }
    if (!flat || col_top_[l0] <= 0 || col_top_[r0] <= 0 || col_bottom_[l0] + 1 >= camera.height_px ||
        col_bottom_[r0] + 1 >= camera.height_px)
      continue;
    const int rise = col_top_[l0] - col_top_[r0], drop = col_bottom_[r0] - col_bottom_[l0];  // > 0: right nearer
    if (rise == 0 || drop == 0 || (rise > 0) != (drop > 0)) continue;
    const auto near = camera.distance_from_floor(std::max(col_bottom_[l0], col_bottom_[r0]) + 1);
    if (!near) continue;
    const double radius = camera.target_diameter_m / 2.0;
    const auto foot_front = camera.row_of(*near, 0.0), foot_axis = camera.row_of(*near + radius, 0.0);
    const auto rim_front = camera.row_of(*near, camera.target_height_m),
               rim_axis = camera.row_of(*near + radius, camera.target_height_m);
    if (!foot_front || !foot_axis || !rim_front || !rim_axis) continue;
    if (std::abs(drop) > std::abs(*foot_front - *foot_axis) && std::abs(rise) > std::abs(*rim_axis - *rim_front) &&
        (firm_cuts_.empty() || k - firm_cuts_.back() >= 3))
      firm_cuts_.push_back(k);
  }
}

bool BlobSplitter::behind_neighbour(std::size_t part, int margin) const {
  const Extent own = extent(cuts_[part], cuts_[part + 1]);
  auto hides = [&](std::size_t from, std::size_t to) {
    const Extent n = extent(from, to);
    return n.bottom >= own.bottom + margin && n.top <= own.top - margin;
  };
  std::size_t left = part, right = part + 1;
  while (left > 0 && cuts_[part] - cuts_[left] < 2) --left;
  while (right + 1 < cuts_.size() && cuts_[right] - cuts_[part + 1] < 2) ++right;
  return (left < part && hides(cuts_[left], cuts_[part])) ||
         (right > part + 1 && hides(cuts_[part + 1], cuts_[right]));
}

int BlobSplitter::column(std::size_t at, int row) const {
  if (at == 0) return blob_x0_;
  if (at >= cuts_.back()) return blob_x1_;
  // First pixel whose centre lies at or right of the cut's upright column.
  const double c = cx_ + (origin_ + static_cast<double>(at) - cx_) * row_inverse_[static_cast<std::size_t>(row - blob_y_)];
  return std::clamp(static_cast<int>(std::ceil(c - 0.5)), blob_x0_, blob_x1_);
}

std::span<const std::size_t> BlobSplitter::cut(const cv::Mat& bgr, const Blob& b, std::span<const Run> runs,
                                               const CameraModel& camera, const TargetOptions& options) {
  // Upright columns (camera_model.h): the blob's pixels binned by the vertical
  // they lie on, measured along its bottom row, so that leaning cylinder sides
  // and the occlusion boundaries between them fall on bin boundaries.
  blob_x0_ = b.x;
  blob_x1_ = b.x + b.w;
  blob_y_ = b.y;
  blob_h_ = b.h;
  cx_ = camera.cx();
  const double ref_row = b.y + b.h - 0.5;
  const double vanishing = camera.vanishing_row();
  row_scale_.resize(static_cast<std::size_t>(b.h));
  row_inverse_.resize(static_cast<std::size_t>(b.h));
  for (int y = 0; y < b.h; ++y) {
    const double scale = CameraModel::lean_scale_from(vanishing, b.y + y + 0.5, ref_row);
    row_scale_[static_cast<std::size_t>(y)] = scale;
    row_inverse_[static_cast<std::size_t>(y)] = 1.0 / scale;
  }
  double left = b.x + b.w, right = b.x;
  for (const Run& r : runs) {
    left = std::min(left, upright(r.x0, r.y));
    right = std::max(right, upright(r.x1, r.y));
  }
  origin_ = std::floor(left);
  const auto w = static_cast<std::size_t>(std::max(1.0, std::ceil(right) - origin_));
  // Bins a run covers: those whose centre its upright span holds (at least one).
  auto bins_of = [&](const Run& r) {
    const double u0 = upright(r.x0, r.y) - origin_, u1 = upright(r.x1, r.y) - origin_;
    auto k0 = static_cast<std::size_t>(std::max(0.0, std::ceil(u0 - 0.5)));
    auto k1 = static_cast<std::size_t>(std::max(0.0, std::ceil(u1 - 0.5)));
    k1 = std::min(k1, w);
    if (k0 >= k1) {
      k0 = std::min(w - 1, static_cast<std::size_t>(std::max(0.0, (u0 + u1) / 2.0)));
      k1 = k0 + 1;
    }
    return std::pair{k0, k1};
  };
  // Column profiles: first and last row of the blob in each upright column.
  col_top_.assign(w, b.y + b.h);
  col_bottom_.assign(w, b.y - 1);
  for (const Run& r : runs) {
    const auto [k0, k1] = bins_of(r);
    int* top = col_top_.data();
    int* bottom = col_bottom_.data();
    const int y = r.y, n = static_cast<int>(k1) - static_cast<int>(k0), from = static_cast<int>(k0);
    for (int k = from; k < from + n; ++k) {
      const int t = top[k], u = bottom[k];
      top[k] = t < y ? t : y;
      bottom[k] = u > y ? u : y;
    }
  }
  // 1. Cuts where the bottom or the (uncut) top jumps between neighbours.
  const int jump = std::max(2, static_cast<int>(0.02 * b.h));
  cuts_.clear();
  cuts_.push_back(0);
  // A top that borders clipped pixels (the headlight's highlight washing out
  // a near cylinder's middle) is not the silhouette's: its steps are not cuts.
  top_clipped_.assign(w, 0);
  for (std::size_t k = 0; k < w; ++k) {
    if (!filled(k) || col_top_[k] <= 0) continue;
    const int y = col_top_[k] - 1;
    const double inverse = y >= b.y ? row_inverse_[static_cast<std::size_t>(y - b.y)]
                                     : 1.0 / CameraModel::lean_scale_from(vanishing, y + 0.5, ref_row);
    const double column = cx_ + (origin_ + static_cast<double>(k) + 0.5 - cx_) * inverse;
    const int x = std::clamp(static_cast<int>(std::lround(column - 0.5)), 0, bgr.cols - 1);
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(y) + 3 * x;
    top_clipped_[k] = std::max({p[0], p[1], p[2]}) >= kClippedLevel;
  }
  for (std::size_t k = 1; k < w; ++k) {
    if (!filled(k) || !filled(k - 1)) continue;
    const bool top_cut_here =
        col_top_[k] <= 0 || col_top_[k - 1] <= 0 || top_clipped_[k] != 0 || top_clipped_[k - 1] != 0;
    if (std::abs(col_bottom_[k] - col_bottom_[k - 1]) > jump ||
        (!top_cut_here && std::abs(col_top_[k] - col_top_[k - 1]) > jump))
      cuts_.push_back(k);
  }
  find_firm_cuts(camera);
  // Occlusion edges: where one cylinder stands in front of another of the
  // same colour, the brightness steps between neighbouring columns along most
  // of their common height (the tutorial's edge test, across columns only);
  // the smooth shading of a single cylinder does not.
  if (w >= 8) {
    // Only the middle half of the rows vote (enough evidence, half the cost),
    // and of a tall blob's only every stride-th, at most about 48 rows;
    // integer arithmetic: step·256 > frac·256·max + 6·256.
    edge_votes_.assign(w, 0);
    const int band0 = b.y + b.h / 4, band1 = b.y + b.h - b.h / 4;
    const int stride = std::max(1, (band1 - band0) / 48);
    const int frac = static_cast<int>(options.edge_step_frac * 256.0);
    for (const Run& r : runs) {
      if (r.y < band0 || r.y >= band1 || (r.y - band0) % stride != 0) continue;
      const std::uint8_t* p = bgr.ptr<std::uint8_t>(r.y) + 3 * r.x0;
      int prev = std::max({p[0], p[1], p[2]});
      const double scale = row_scale_[static_cast<std::size_t>(r.y - b.y)];
      // u(x) − origin + ½ = at + x·scale; truncation rounds it where it counts
      // (below 0 the clamp takes over).
      const double at = cx_ - cx_ * scale - origin_ + 0.5;
      for (int x = r.x0 + 1; x < r.x1; ++x) {
        p += 3;
        const int v = std::max({p[0], p[1], p[2]});
        if (std::abs(v - prev) * 256 > frac * std::max(v, prev) + 6 * 256) {
          // The step between pixels x−1 and x: at upright column u(x).
          const auto k = static_cast<long>(at + x * scale);
          ++edge_votes_[static_cast<std::size_t>(std::clamp(k, 0L, static_cast<long>(w) - 1))];
        }
        prev = v;
      }
    }
    for (std::size_t k = 2; k + 2 < w; ++k) {
      const int top = std::max({col_top_[k], col_top_[k - 1], band0});
      const int bottom = std::min({col_bottom_[k], col_bottom_[k - 1], band1 - 1});
      if (bottom - top + 1 < 4) continue;
      // Voting rows in [top, bottom].
      const int rows = (bottom - band0) / stride - (top - band0 + stride - 1) / stride + 1;
      // A step may straddle two columns: count the better of k and its neighbour.
      const int votes = edge_votes_[k] + std::max(edge_votes_[k - 1], edge_votes_[k + 1]) / 2;
      if (votes >= rows * options.edge_rows_frac && edge_votes_[k] >= edge_votes_[k - 1] &&
          edge_votes_[k] >= edge_votes_[k + 1] && k - cuts_.back() >= 3)
        cuts_.push_back(k);
    }
  }
  cuts_.insert(cuts_.end(), firm_cuts_.begin(), firm_cuts_.end());
  std::sort(cuts_.begin(), cuts_.end());
  cuts_.erase(std::unique(cuts_.begin(), cuts_.end()), cuts_.end());
  cuts_.push_back(w);
  // 2. Neighbours that are one cylinder (a cut through the middle of one: the
  // same distance by foot, or by top where the foot is cut, and together no
  // wider than a cylinder there) are joined again.
  {
    auto part_distance = [&](std::size_t a, std::size_t e) -> std::optional<double> {
      const Extent x = extent(a, e);
      if (x.bottom + 1 < camera.height_px) return camera.distance_from_floor(x.bottom + 1);
      if (x.top > 0) return camera.distance_from_top(x.top);
      return std::nullopt;
    };
    for (std::size_t s = 1; s + 1 < cuts_.size();) {
      const std::size_t a = cuts_[s - 1], m = cuts_[s], e = cuts_[s + 1];
      const auto dl = part_distance(a, m), dr = part_distance(m, e), du = part_distance(a, e);
      bool join = false;
      const bool firm = std::binary_search(firm_cuts_.begin(), firm_cuts_.end(), m);
      if (!firm && dl && dr && du && std::abs(std::log(*dl / *dr)) < options.same_distance_tol) {
        const double expected = camera.box_width_at(*du, origin_ + static_cast<double>(a + e) / 2.0, 0.0);
        join = static_cast<double>(e - a) <= expected * (1.0 + options.width_tol) + 2.0;
      }
      if (join) cuts_.erase(cuts_.begin() + static_cast<std::ptrdiff_t>(s));
      else ++s;
    }
  }
  // 3. A part wider than one target at its floor distance: cut at the deepest
  // notch between two bottom arcs, else peel off the nearest cylinder (repeat
  // while parts stay too wide).
  for (int round = 0; round < 8; ++round) {
    bool added = false;
    for (std::size_t s = 0; s + 1 < cuts_.size() && !added; ++s) {
      const std::size_t a = cuts_[s], e = cuts_[s + 1];
      const Extent x = extent(a, e);
      const auto d = camera.distance_from_floor(x.bottom + 1);
      if (!d) continue;
      const double expected = camera.box_width_at(*d, origin_ + static_cast<double>(a + e) / 2.0, 0.0);
      const double width = static_cast<double>(e - a);
      if (width <= expected * (1.0 + options.split_width_tol) + 2.0) continue;
      // Deepest notch: prefix and suffix maxima of the bottom profile.
      std::size_t best = 0;
      int best_depth = 1;
      notch_left_.assign(e - a, b.y - 1);
      notch_right_.assign(e - a, b.y - 1);
      for (std::size_t k = a + 1; k < e; ++k)
        notch_left_[k - a] = std::max(notch_left_[k - a - 1], col_bottom_[k - 1]);
      for (std::size_t k = e - 1; k-- > a;)
        notch_right_[k - a] = std::max(notch_right_[k - a + 1], col_bottom_[k + 1]);
      const std::size_t lo = a + (e - a) / 5, hi = width >= 1.6 * expected ? e - (e - a) / 5 : lo;
      for (std::size_t k = lo; k < hi; ++k) {
        if (!filled(k)) continue;
        const int depth = std::min(notch_left_[k - a], notch_right_[k - a]) - col_bottom_[k];
        if (depth > best_depth) {
          best_depth = depth;
          best = k;
        }
      }
      if (best > a) {
        cuts_.insert(cuts_.begin() + static_cast<std::ptrdiff_t>(s + 1), best);
        added = true;
        continue;
      }
      // No notch: peel off the nearest cylinder. Nothing of its colour stands
      // in front of it, so it shows its whole width, and in its columns the
      // blob reaches its lowest foot and (when seen) its highest top; a
      // cylinder behind reaches neither. Its span is the window of one
      // cylinder's width holding most such columns (the first of equals:
      // several side by side at one distance).
      const int tol_rows = std::max(2, static_cast<int>(0.03 * b.h));
      const bool top_seen = x.top > 0;
      const auto span = std::min(e - a, static_cast<std::size_t>(std::lround(expected)));
      if (span < 2) continue;
      // nearest_before_[i]: how many of the part's first i columns are the nearest's.
      nearest_before_.assign(e - a + 1, 0);
      for (std::size_t k = a; k < e; ++k) {
        const bool nearest = filled(k) && col_bottom_[k] >= x.bottom - tol_rows &&
                             (!top_seen || col_top_[k] <= x.top + tol_rows);
        nearest_before_[k - a + 1] = nearest_before_[k - a] + (nearest ? 1 : 0);
      }
      std::size_t from = a;
      int best_count = -1;
      for (std::size_t f = a; f + span <= e; ++f) {
        const int count = nearest_before_[f - a + span] - nearest_before_[f - a];
        if (count > best_count) {
          best_count = count;
          from = f;
        }
      }
      const std::size_t to = from + span;
      if (from > a + 1) {
        cuts_.insert(cuts_.begin() + static_cast<std::ptrdiff_t>(s + 1), from);
        added = true;
      }
      if (to + 1 < e) {
        cuts_.insert(std::upper_bound(cuts_.begin(), cuts_.end(), to - 1), to);
        added = true;
      }
    }
    if (!added) break;
  }
  return {cuts_.data(), cuts_.size()};
}

}  // namespace robocop::vision
