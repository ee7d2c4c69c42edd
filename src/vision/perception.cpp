#include "vision/perception.h"

#include <algorithm>
#include <cmath>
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
  col_light_.reserve(static_cast<std::size_t>(camera.width_px));
  col_count_.reserve(static_cast<std::size_t>(camera.width_px));
  row_left_.reserve(static_cast<std::size_t>(camera.height_px));
  row_right_.reserve(static_cast<std::size_t>(camera.height_px));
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
  const int jump = std::max(6, static_cast<int>(0.12 * b.h));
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
  // 2. A part whose rows are wider than one target at its floor distance holds
  // several side by side or one peeking out behind another: cut it into
  // n = round(row width / expected) parts, each cut at the column that looks
  // most like the seam between two cylinders — a notch between two bottom (or
  // top) arcs, a step of the bottom or top, and the dark edges or brightness
  // step of two shaded cylinders — or at the even position without evidence.
  // Row widths, not the box, because the box of a leaning cylinder is wider.
  const std::size_t first_cuts = cuts_.size();
  for (std::size_t s = 0; s + 1 < first_cuts; ++s) {
    const std::size_t a = cuts_[s], e = cuts_[s + 1];
    if (e - a < 6) continue;
    int bottom = b.y - 1, top = b.y + b.h;
    for (std::size_t k = a; k < e; ++k)
      if (filled(k)) {
        bottom = std::max(bottom, col_bottom_[k]);
        top = std::min(top, col_top_[k]);
      }
    if (bottom < top) continue;
    const auto d = camera_.distance_from_floor(bottom + 1);
    if (!d) continue;
    const double centre = b.x + static_cast<double>(a + e) / 2.0;
    const double expected = camera_.box_width_at(*d, centre, 0.0);
    const double expected_box = camera_.box_width_at(*d, centre, bottom - top + 1);
    if (expected < 2.0) continue;
    const auto width = static_cast<double>(e - a);
    const bool too_wide = width > expected_box * (1.0 + options_.targets.width_tol) + 2.0;
    // Mean span of the part's rows.
    const int xa = b.x + static_cast<int>(a), xe = b.x + static_cast<int>(e);
    row_left_.assign(static_cast<std::size_t>(b.h), xe);
    row_right_.assign(static_cast<std::size_t>(b.h), xa);
    for (const Run& r : runs) {
      const int ra = std::max(r.x0, xa), re = std::min(r.x1, xe);
      if (ra >= re) continue;
      const auto k = static_cast<std::size_t>(r.y - b.y);
      row_left_[k] = std::min(row_left_[k], ra);
      row_right_[k] = std::max(row_right_[k], re);
    }
    long span = 0, span_rows = 0;
    for (std::size_t k = 0; k < row_left_.size(); ++k)
      if (row_right_[k] > row_left_[k]) {
        span += row_right_[k] - row_left_[k];
        ++span_rows;
      }
    if (span_rows == 0) continue;
    const double ratio = static_cast<double>(span) / static_cast<double>(span_rows) / expected;
    if (!too_wide && ratio <= 1.0 + options_.targets.split_row_tol) continue;
    const int n = std::max(2, static_cast<int>(std::lround(too_wide ? width / expected_box : ratio)));
    const bool peek = !too_wide;  // one target peeking out behind another
    // Column brightness (mean brightest channel over the middle rows).
    col_light_.assign(e - a, 0);
    col_count_.assign(e - a, 0);
    const int band0 = top + (bottom - top) / 4, band1 = bottom - (bottom - top) / 4;
    for (const Run& r : runs) {
      if (r.y < band0 || r.y > band1) continue;
      const int x0 = std::max(r.x0, b.x + static_cast<int>(a)), x1 = std::min(r.x1, b.x + static_cast<int>(e));
      const std::uint8_t* p = bgr.ptr<std::uint8_t>(r.y) + 3 * x0;
      for (int x = x0; x < x1; ++x, p += 3) {
        col_light_[static_cast<std::size_t>(x - b.x) - a] += std::max({p[0], p[1], p[2]});
        ++col_count_[static_cast<std::size_t>(x - b.x) - a];
      }
    }
    for (std::size_t k = 0; k < e - a; ++k)
      if (col_count_[k] > 0) col_light_[k] /= col_count_[k];
    const auto reach = static_cast<std::size_t>(std::max(2.0, expected / 2.0));
    const auto margin = static_cast<std::size_t>(std::max(2.0, options_.targets.min_width_frac * expected));
    const double step = width / n;
    for (int j = 1; j < n; ++j) {
      const auto nominal = static_cast<std::size_t>(std::lround(static_cast<double>(a) + j * step));
      // A target peeking out behind another: the seam may be anywhere;
      // targets side by side: near the even positions.
      const std::size_t lo = peek ? a + margin : nominal - std::min(nominal - a, static_cast<std::size_t>(0.3 * step));
      const std::size_t hi = peek ? e - std::min(e - a, margin) : nominal + static_cast<std::size_t>(0.3 * step);
      std::size_t best = nominal;
      double best_score = 1.0;  // below this, no evidence: the even position
      for (std::size_t k = std::max(lo, a + 2); k <= hi && k + 2 < e; ++k) {
        if (!filled(k) || !filled(k - 1)) continue;
        int bl = b.y - 1, br = b.y - 1, tl = b.y + b.h, tr = b.y + b.h, vl = 0, vr = 0;
        for (std::size_t i = k - std::min(k - a, reach); i < k; ++i)
          if (filled(i)) {
            bl = std::max(bl, col_bottom_[i]);
            tl = std::min(tl, col_top_[i]);
            vl = std::max(vl, col_light_[i - a]);
          }
        for (std::size_t i = k + 1; i < std::min(e, k + 1 + reach); ++i)
          if (filled(i)) {
            br = std::max(br, col_bottom_[i]);
            tr = std::min(tr, col_top_[i]);
            vr = std::max(vr, col_light_[i - a]);
          }
        const double notch_bottom = std::max(0, std::min(bl, br) - col_bottom_[k]);
        const double notch_top = col_top_[k] <= 0 ? 0.0 : std::max(0, col_top_[k] - std::max(tl, tr));
        const int side = std::min(vl, vr);
        const double valley = side > 0 ? std::max(0.0, static_cast<double>(side - col_light_[k - a]) / side) : 0.0;
        // Steps between the three columns on each side of the seam.
        double t3l = 0, t3r = 0, b3l = 0, b3r = 0, v3l = 0, v3r = 0;
        int nl = 0, nr = 0;
        for (std::size_t i = k - std::min<std::size_t>(k - a, 3); i < k; ++i)
          if (filled(i)) {
            t3l += col_top_[i];
            b3l += col_bottom_[i];
            v3l += col_light_[i - a];
            ++nl;
          }
        for (std::size_t i = k; i < std::min(e, k + 3); ++i)
          if (filled(i)) {
            t3r += col_top_[i];
            b3r += col_bottom_[i];
            v3r += col_light_[i - a];
            ++nr;
          }
        double steps = 0.0;
        if (nl > 0 && nr > 0) {
          const bool top_cut = col_top_[k] <= 0 || col_top_[k - 1] <= 0;
          steps = std::abs(b3l / nl - b3r / nr) + (top_cut ? 0.0 : std::abs(t3l / nl - t3r / nr));
          const double vmax = std::max(v3l / nl, v3r / nr);
          if (vmax > 0.0) steps += 20.0 * std::abs(v3l / nl - v3r / nr) / vmax;
        }
        const double score = notch_bottom + notch_top + 20.0 * valley + steps;
        if (score > best_score) {
          best_score = score;
          best = k;
        }
      }
      if (peek && best_score < options_.targets.peek_evidence) continue;  // no seam seen: leave it whole
      cuts_.push_back(best);
    }
  }
  std::sort(cuts_.begin(), cuts_.end());
  cuts_.erase(std::unique(cuts_.begin(), cuts_.end()), cuts_.end());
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
    const std::span<const Run> sr{sub_runs_.data(), sub_runs_.size()};
    const Shape shape = shapes_.analyse(sub, sr, options_.targets.shape);
    Target t;
    if (evaluate_target(sub, shape, camera_, options_.targets, t) && stands_on_floor(bgr, t)) {
      t.blob = blob_index;
      targets_.push_back(t);
      any = true;
    }
  }
  return any;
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
  // for a painted patch. Per column the darkest of the first rows below counts,
  // so that a thin bright line crossing the floor there does not hide it; a
  // patch is at least 0.02 m above the floor, over 1/10 of its own height,
  // so these rows (at most h/10) still see only wall below a patch.
  const int rows = std::max(4, t.h / 10);
  const std::uint8_t targets_bits = class_bit(ColourClass::Criminal) | class_bit(ColourClass::Hostage);
  const int y_end = std::min(bottom + 1 + rows, camera_.height_px);
  long below = 0, below_n = 0;
  for (int x = x0; x < x1; ++x) {
    int darkest = 256;
    for (int y = bottom + 1; y < y_end; ++y) {
      if (cls.ptr<std::uint8_t>(y)[x] & targets_bits) continue;  // itself or a target in front
      const std::uint8_t* p = bgr.ptr<std::uint8_t>(y) + 3 * x;
      darkest = std::min(darkest, static_cast<int>(std::max({p[0], p[1], p[2]})));
    }
    if (darkest < 256) {
      below += darkest;
      ++below_n;
    }
  }
  if (own_n == 0 || below_n == 0) return true;
  return static_cast<double>(below) / static_cast<double>(below_n) <
         options_.targets.floor_contrast * static_cast<double>(own) / static_cast<double>(own_n);
}

std::span<const Target> Perception::process(const cv::Mat& bgr) {
  if (bgr.type() != CV_8UC3 || bgr.cols != camera_.width_px || bgr.rows != camera_.height_px)
    throw std::invalid_argument("Perception::process: expected a CV_8UC3 frame of the camera's size");
  segmenter_.process(bgr, lut_, options_.segment);
  targets_.clear();
  for (auto& v : by_class_) v.clear();
  const auto blobs = segmenter_.blobs();
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    const Blob& b = blobs[i];
    by_class_[static_cast<std::size_t>(b.cls)].push_back(b);
    if (b.cls != ColourClass::Criminal && b.cls != ColourClass::Hostage) continue;
    if (b.area < options_.targets.min_area) continue;
    Shape shape;
    if (options_.targets.filter == ShapeFilter::Cylinder)
      shape = shapes_.analyse(b, segmenter_.runs_of(b), options_.targets.shape);
    // Same-coloured targets side by side merge into one blob: split it where
    // the floor contact (or the top) jumps, along occlusion edges, or where its
    // rows are wider than one target, and try each part. The parts replace the
    // whole blob when they explain most of it or the whole is no target;
    // otherwise the whole stands, with the parts at another distance (a
    // target behind or in front of it).
    const std::size_t first_part = targets_.size();
    const bool split = options_.targets.filter == ShapeFilter::Cylinder && b.w >= 6 &&
                       split_and_evaluate(bgr, b, static_cast<int>(i));
    Target t;
    const bool whole = evaluate_target(b, shape, camera_, options_.targets, t) &&
                       (options_.targets.filter == ShapeFilter::Any || stands_on_floor(bgr, t));
    if (split) {
      long parts_area = 0;
      for (std::size_t k = first_part; k < targets_.size(); ++k) parts_area += targets_[k].area;
      if (!whole || static_cast<double>(parts_area) >= options_.targets.parts_cover * b.area) continue;
      const double tol = std::log(1.0 + options_.targets.distance_tol);
      std::size_t keep = first_part;
      for (std::size_t k = first_part; k < targets_.size(); ++k)
        if (t.distance_m > 0.0 && targets_[k].distance_m > 0.0 &&
            std::abs(std::log(targets_[k].distance_m / t.distance_m)) > tol)
          targets_[keep++] = targets_[k];
      targets_.resize(keep);
    }
    if (whole) {
      t.blob = static_cast<int>(i);
      targets_.push_back(t);
    }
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
