#include "vision/perception.h"

#include <algorithm>
#include <stdexcept>

namespace robocop::vision {

Perception::Perception(const ColourSet& colours, const CameraModel& camera, const PerceptionOptions& options)
    : lut_(colours), camera_(camera), options_(options) {
  segmenter_.reserve(camera.width_px, camera.height_px);
  shapes_.reserve(camera.height_px);
  const auto pixels = static_cast<std::size_t>(camera.width_px) * static_cast<std::size_t>(camera.height_px);
  targets_.reserve(pixels / static_cast<std::size_t>(std::max(options.targets.min_area, 1)) + 1);
  for (auto& v : by_class_) v.reserve(pixels / static_cast<std::size_t>(std::max(options.segment.min_area, 1)) + 1);
  col_top_.reserve(static_cast<std::size_t>(camera.width_px));
  col_bottom_.reserve(static_cast<std::size_t>(camera.width_px));
  sub_runs_.reserve(pixels);
  cuts_.reserve(2 * static_cast<std::size_t>(camera.width_px) + 4);
  edge_votes_.reserve(static_cast<std::size_t>(camera.width_px));
  notch_left_.reserve(static_cast<std::size_t>(camera.width_px) + 1);
  notch_right_.reserve(static_cast<std::size_t>(camera.width_px));
  candidates_.reserve(targets_.capacity());
}

bool Perception::split_and_evaluate(const cv::Mat& bgr, const Blob& b, int blob_index) {
  // Column profiles: first and last row of the blob in each column.
  const auto w = static_cast<std::size_t>(b.w);
  col_top_.assign(w, b.y + b.h);
  col_bottom_.assign(w, b.y - 1);
  const auto runs = segmenter_.runs_of(b);
  for (const Run& r : runs)
    for (int x = r.x0; x < r.x1; ++x) {
      const auto k = static_cast<std::size_t>(x - b.x);
      col_top_[k] = std::min(col_top_[k], r.y);
      col_bottom_[k] = std::max(col_bottom_[k], r.y);
    }
  auto filled = [&](std::size_t k) { return col_bottom_[k] >= col_top_[k]; };
  // 1. Cuts where the bottom or the (uncut) top jumps between neighbours.
  const int jump = std::max(3, static_cast<int>(0.03 * b.h));
  cuts_.clear();
  cuts_.push_back(0);
  for (std::size_t k = 1; k < w; ++k) {
    if (!filled(k) || !filled(k - 1)) continue;
    const bool top_cut_here = col_top_[k] <= 0 || col_top_[k - 1] <= 0;
    if (std::abs(col_bottom_[k] - col_bottom_[k - 1]) > jump ||
        (!top_cut_here && std::abs(col_top_[k] - col_top_[k - 1]) > jump))
      cuts_.push_back(k);
  }
  // Occlusion edges: where one cylinder stands in front of another of the
  // same colour, the brightness steps between neighbouring columns along most
  // of their common height (the tutorial's edge test, across columns only);
  // the smooth shading of a single cylinder does not.
  if (w >= 8) {
    // Only the middle half of the rows vote (enough evidence, half the cost);
    // integer arithmetic: step·256 > frac·256·max + 6·256.
    edge_votes_.assign(w, 0);
    const int band0 = b.y + b.h / 4, band1 = b.y + b.h - b.h / 4;
    const int frac = static_cast<int>(options_.targets.edge_step_frac * 256.0);
    for (const Run& r : runs) {
      if (r.y < band0 || r.y >= band1) continue;
      const std::uint8_t* p = bgr.ptr<std::uint8_t>(r.y) + 3 * r.x0;
      int prev = std::max({p[0], p[1], p[2]});
      int* votes = edge_votes_.data() + (r.x0 - b.x);
      for (int x = r.x0 + 1; x < r.x1; ++x) {
        p += 3;
        const int v = std::max({p[0], p[1], p[2]});
        ++votes;
        *votes += std::abs(v - prev) * 256 > frac * std::max(v, prev) + 6 * 256;
        prev = v;
      }
    }
    for (std::size_t k = 2; k + 2 < w; ++k) {
      const int top = std::max({col_top_[k], col_top_[k - 1], band0});
      const int bottom = std::min({col_bottom_[k], col_bottom_[k - 1], band1 - 1});
      const int rows = bottom - top + 1;
      if (rows < 4) continue;
      // A step may straddle two columns: count the better of k and its neighbour.
      const int votes = edge_votes_[k] + std::max(edge_votes_[k - 1], edge_votes_[k + 1]) / 2;
      if (votes >= rows * options_.targets.edge_rows_frac && edge_votes_[k] >= edge_votes_[k - 1] &&
          edge_votes_[k] >= edge_votes_[k + 1] && k - cuts_.back() >= 3)
        cuts_.push_back(k);
    }
  }
  std::sort(cuts_.begin(), cuts_.end());
  cuts_.erase(std::unique(cuts_.begin(), cuts_.end()), cuts_.end());
  cuts_.push_back(w);
  // Neighbours that are one cylinder (a cut through the middle of one: the
  // same distance by foot or top, and together no wider than a cylinder
  // there) are joined again.
  {
    auto part_distance = [&](std::size_t a, std::size_t e) -> std::optional<double> {
      int bottom = b.y - 1, top = b.y + b.h;
      for (std::size_t k = a; k < e; ++k) {
        if (!filled(k)) continue;
        bottom = std::max(bottom, col_bottom_[k]);
        top = std::min(top, col_top_[k]);
      }
      if (bottom + 1 < camera_.height_px) return camera_.distance_from_floor(bottom + 1);
      if (top > 0) return camera_.distance_from_top(top);
      return std::nullopt;
    };
    for (std::size_t s = 1; s + 1 < cuts_.size();) {
      const std::size_t a = cuts_[s - 1], m = cuts_[s], e = cuts_[s + 1];
      const auto dl = part_distance(a, m), dr = part_distance(m, e), du = part_distance(a, e);
      bool join = false;
      if (dl && dr && du && std::abs(std::log(*dl / *dr)) < options_.targets.same_distance_tol) {
        const double expected = camera_.box_width_at(*du, b.x + static_cast<double>(a + e) / 2.0, b.h);
        join = static_cast<double>(e - a) <= expected * (1.0 + options_.targets.width_tol) + 2.0;
      }
      if (join) cuts_.erase(cuts_.begin() + static_cast<std::ptrdiff_t>(s));
      else ++s;
    }
  }
  // 2. A part much wider than one target at its floor distance: cut at the
  // deepest notch between two bottom arcs (repeat while parts stay too wide).
  for (int round = 0; round < 8; ++round) {
    bool added = false;
    for (std::size_t s = 0; s + 1 < cuts_.size() && !added; ++s) {
      const std::size_t a = cuts_[s], e = cuts_[s + 1];
      int bottom = b.y - 1;
      for (std::size_t k = a; k < e; ++k) bottom = std::max(bottom, col_bottom_[k]);
      const auto d = camera_.distance_from_floor(bottom + 1);
      if (!d) continue;
      const double expected = camera_.box_width_at(*d, b.x + static_cast<double>(a + e) / 2.0, b.h);
      const double width = static_cast<double>(e - a);
      if (width <= expected * (1.0 + options_.targets.split_width_tol) + 2.0) continue;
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
      int lowest = b.y - 1, highest = b.y + b.h;
      for (std::size_t k = a; k < e; ++k)
        if (filled(k)) {
          lowest = std::max(lowest, col_bottom_[k]);
          highest = std::min(highest, col_top_[k]);
        }
      const int tol_rows = std::max(2, static_cast<int>(0.03 * b.h));
      const bool top_seen = highest > 0;
      const auto span = std::min(e - a, static_cast<std::size_t>(std::lround(expected)));
      // notch_left_[i] = how many of the part's first i columns are the nearest's.
      notch_left_.assign(e - a + 1, 0);
      for (std::size_t k = a; k < e; ++k) {
        const bool nearest = filled(k) && col_bottom_[k] >= lowest - tol_rows &&
                             (!top_seen || col_top_[k] <= highest + tol_rows);
        notch_left_[k - a + 1] = notch_left_[k - a] + (nearest ? 1 : 0);
      }
      std::size_t from = a;
      int best_count = -1;
      for (std::size_t f = a; f + span <= e; ++f) {
        const int count = notch_left_[f - a + span] - notch_left_[f - a];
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
  if (cuts_.size() <= 2) return false;  // no split point: nothing new to try
  bool any = false;
  for (std::size_t s = 0; s + 1 < cuts_.size(); ++s) {
    const int x0 = b.x + static_cast<int>(cuts_[s]), x1 = b.x + static_cast<int>(cuts_[s + 1]);
    if (x1 - x0 < 2) continue;
    // The part as a blob of its own: runs clipped to [x0, x1).
    sub_runs_.clear();
    Blob sub;
    sub.cls = b.cls;
    std::int64_t sx = 0, sy = 0;
    int y0 = b.y + b.h, y1 = b.y - 1, sx0 = x1, sx1 = x0;
    for (const Run& r : runs) {
      const int ra = std::max(r.x0, x0), re = std::min(r.x1, x1);
      if (ra >= re) continue;
      sub_runs_.push_back(Run{r.y, ra, re, r.bit});
      const int len = re - ra;
      sub.area += len;
      sx += static_cast<std::int64_t>(len) * (ra + re - 1) / 2;
      sy += static_cast<std::int64_t>(len) * r.y;
      y0 = std::min(y0, r.y);
      y1 = std::max(y1, r.y);
      sx0 = std::min(sx0, ra);
      sx1 = std::max(sx1, re);
    }
    if (sub.area < options_.targets.min_area) continue;
    sub.x = sx0;
    sub.w = sx1 - sx0;
    sub.y = y0;
    sub.h = y1 - y0 + 1;
    sub.cx = static_cast<double>(sx) / sub.area;
    sub.cy = static_cast<double>(sy) / sub.area;
    if (judge(bgr, sub, {sub_runs_.data(), sub_runs_.size()}, blob_index, true)) any = true;
  }
  return any;
}

bool Perception::judge(const cv::Mat& bgr, const Blob& b, std::span<const Run> runs, int blob_index, bool part) {
  Shape shape;
  if (options_.targets.filter == ShapeFilter::Cylinder) shape = shapes_.analyse(b, runs, options_.targets.shape);
  Target t;
  bool ok = evaluate_target(b, shape, camera_, options_.targets, t);
  const char* verdict = t.rejected ? t.rejected : "accepted";
  if (ok && options_.targets.filter == ShapeFilter::Cylinder && !stands_on_floor(bgr, t)) {
    ok = false;
    verdict = "brighter below its foot than a floor";
  }
  if (record_) candidates_.push_back({blob_index, b.x, b.y, b.w, b.h, part, verdict});
  if (!ok) return false;
  t.blob = blob_index;
  targets_.push_back(t);
  return true;
}

bool Perception::stands_on_floor(const cv::Mat& bgr, const Target& t) const {
  if (t.y + t.h >= camera_.height_px) return true;  // its foot is out of view: no evidence
  const int x0 = t.x + t.w / 5, x1 = std::max(x0 + 1, t.x + t.w - t.w / 5);
  const int bottom = t.y + t.h;  // first row below the blob
  const cv::Mat& cls = classes();
  const std::uint8_t bit = class_bit(t.kind);
  // Brightest channel of the target's own pixels just above its foot…
  long own = 0, own_n = 0;
  for (int y = std::max(t.y, bottom - 6); y < bottom - 1; ++y) {
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(y);
    const std::uint8_t* c = cls.ptr<std::uint8_t>(y);
    for (int x = x0; x < x1; ++x)
      if (c[x] == bit) {
        own += std::max({p[3 * x], p[3 * x + 1], p[3 * x + 2]});
        ++own_n;
      }
  }
  // …and of what lies just below it: the dark floor for a cylinder, the wall
  // for a painted patch. Pixels of either target colour there are a target in
  // front, not evidence; the white line may cross below a foot, so the test
  // asks only that the darker quarter of what is left be floor-dark.
  std::array<int, 256> histogram{};
  int below_n = 0;
  const std::uint8_t target_bits = class_bit(ColourClass::Criminal) | class_bit(ColourClass::Hostage);
  for (int y = bottom + 1; y < std::min(bottom + 4, camera_.height_px); ++y) {
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(y);
    const std::uint8_t* c = cls.ptr<std::uint8_t>(y);
    for (int x = x0; x < x1; ++x)
      if (!(c[x] & target_bits)) {
        ++histogram[std::max({p[3 * x], p[3 * x + 1], p[3 * x + 2]})];
        ++below_n;
      }
  }
  if (own_n == 0 || below_n == 0) return true;
  int quartile = 0;
  for (int seen = histogram[0]; 4 * seen < below_n; seen += histogram[static_cast<std::size_t>(++quartile)]) {
  }
  return quartile < options_.targets.floor_contrast * static_cast<double>(own) / static_cast<double>(own_n);
}

std::span<const Target> Perception::process(const cv::Mat& bgr) {
  if (bgr.type() != CV_8UC3 || bgr.cols != camera_.width_px || bgr.rows != camera_.height_px)
    throw std::invalid_argument("Perception::process: expected a CV_8UC3 frame of the camera's size");
  segmenter_.process(bgr, lut_, options_.segment);
  targets_.clear();
  candidates_.clear();
  for (auto& v : by_class_) v.clear();
  const auto blobs = segmenter_.blobs();
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    const Blob& b = blobs[i];
    by_class_[static_cast<std::size_t>(b.cls)].push_back(b);
    if (b.cls != ColourClass::Criminal && b.cls != ColourClass::Hostage) continue;
    if (b.area < options_.targets.min_area) continue;
    // Same-coloured targets side by side merge into one blob: split it where
    // the floor contact (or the top) jumps, or at the notch between two
    // bottom arcs, and try each part; the whole blob counts only when no part does.
    if (options_.targets.filter == ShapeFilter::Cylinder && b.w >= 6 && split_and_evaluate(bgr, b, static_cast<int>(i)))
      continue;
    judge(bgr, b, segmenter_.runs_of(b), static_cast<int>(i), false);
  }
  std::sort(targets_.begin(), targets_.end(), [](const Target& a, const Target& b) {
    return a.cx != b.cx ? a.cx < b.cx : a.cy < b.cy;
  });
  for (std::size_t i = 0; i < targets_.size(); ++i) targets_[i].number = static_cast<int>(i) + 1;
  return targets();
}

void Perception::mask(ColourClass c, cv::Mat& out) const {
  const cv::Mat& cls = classes();
  out.create(cls.rows, cls.cols, CV_8UC1);
  const std::uint8_t bit = class_bit(c);
  for (int y = 0; y < cls.rows; ++y) {
    const std::uint8_t* s = cls.ptr<std::uint8_t>(y);
    std::uint8_t* d = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < cls.cols; ++x) d[x] = (s[x] & bit) ? 255 : 0;
  }
}

}  // namespace robocop::vision
