#include "vision/highlight_join.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <optional>

namespace robocop::vision {

namespace {

// The runs of one blob, a row at a time (raster order).
class RowWalk {
public:
  explicit RowWalk(std::span<const Run> runs) : runs_(runs) {}
  // The runs of row y (empty if none); rows must be asked in increasing order.
  std::span<const Run> row(int y) {
    while (at_ < runs_.size() && runs_[at_].y < y) ++at_;
    std::size_t end = at_;
    while (end < runs_.size() && runs_[end].y == y) ++end;
    return runs_.subspan(at_, end - at_);
  }

private:
  std::span<const Run> runs_;
  std::size_t at_ = 0;
};

// Mean colour of pixels [x0, x1) of row y.
struct Colour {
  double b = 0.0, g = 0.0, r = 0.0;
  double level() const { return (b + g + r) / 3.0; }
  double max() const { return std::max({b, g, r}); }
  double min() const { return std::min({b, g, r}); }
  double saturation() const {
    const double hi = std::max({b, g, r}), lo = std::min({b, g, r});
    return hi > 0.0 ? (hi - lo) / hi : 0.0;
  }
};

Colour mean_colour(const cv::Mat& bgr, int y, int x0, int x1, const LinearLevels* linear) {
  Colour c;
  if (x1 <= x0) return c;
  const std::uint8_t* p = bgr.ptr<std::uint8_t>(y) + 3 * x0;
  long sb = 0, sg = 0, sr = 0;
  const auto lin = [linear](std::uint8_t v) { return linear ? (*linear)[v] : v; };
  for (int x = x0; x < x1; ++x, p += 3) {
    sb += lin(p[0]);
    sg += lin(p[1]);
    sr += lin(p[2]);
  }
  const double n = x1 - x0;
  c.b = static_cast<double>(sb) / n;
  c.g = static_cast<double>(sg) / n;
  c.r = static_cast<double>(sr) / n;
  return c;
}

constexpr std::uint8_t kTargetOrDoorBits =
    class_bit(ColourClass::Criminal) | class_bit(ColourClass::Hostage) | class_bit(ColourClass::Door);

// Whether the gap [a, e) of row y, between left's run ending at a and right's
// starting at e, shows a highlight.
bool gap_is_highlight(const cv::Mat& bgr, const cv::Mat& classes, int y, const Run& left, const Run& right,
                      const HighlightOptions& o, const LinearLevels* linear) {
  const int a = left.x1, e = right.x0;
  const std::uint8_t* cls = classes.ptr<std::uint8_t>(y);
  // Another target colour or a door between: no highlight. Specks of the
  // blobs' own colour in it (a highlight's tinted edge in the noise) are.
  const std::uint8_t others = static_cast<std::uint8_t>(kTargetOrDoorBits & ~left.bit);
  for (int x = a; x < e; ++x)
    if (cls[x] & others) return false;
  const Colour gap = mean_colour(bgr, y, a, e, linear);
  const Colour l = mean_colour(bgr, y, std::max(left.x0, a - o.side_px), a, linear);
  const Colour r = mean_colour(bgr, y, e, std::min(right.x1, e + o.side_px), linear);
  // Against the diffuse colour: the dimmer and the more saturated side (the
  // other may be the highlight's core, classified as the blob's colour).
  // Near-white, or the dimmer side's paint with white light added (in linear
  // levels every channel rises about alike: a broad highlight keeps a tint).
  const Colour& dim = l.level() < r.level() ? l : r;
  const double d_hi = gap.max() - dim.max(), d_lo = gap.min() - dim.min();
  const bool white_added = d_hi > 0.0 && o.white_step_den * d_lo >= d_hi;
  return gap.level() > o.brighter * std::min(l.level(), r.level()) &&
         (white_added || gap.saturation() <= o.max_saturation_ratio * std::max(l.saturation(), r.saturation()));
}

// The distance whose cylinder width the union must fit: the nearer of its
// floor contact's and its top's (the more lenient); nullopt with neither.
std::optional<double> union_distance(const CameraModel& camera, int top, int bottom_edge) {
  std::optional<double> near;
  if (bottom_edge < camera.height_px) near = camera.distance_from_floor(bottom_edge);
  if (top > 0)
    if (const auto t = camera.distance_from_top(top); t && (!near || *t < *near)) near = t;
  return near;
}

}  // namespace

std::optional<double> highlight_gap_limit(const CameraModel& camera, int x0, int x1, int top, int bottom_edge,
                                          const HighlightOptions& o, double width_tol, double size_slack_px) {
  const auto near = union_distance(camera, top, bottom_edge);
  if (!near) return std::nullopt;
  const double expected = camera.box_width_at(*near, (x0 + x1) / 2.0, bottom_edge - top);
  if (x1 - x0 > expected * (1.0 + width_tol) + size_slack_px) return std::nullopt;
  return o.max_gap_frac * expected + size_slack_px;
}

bool split_by_highlight(const cv::Mat& bgr, const cv::Mat& classes, const Blob& left, std::span<const Run> left_runs,
                        const Blob& right, std::span<const Run> right_runs, const CameraModel& camera,
                        const HighlightOptions& o, double width_tol, double size_slack_px, const LinearLevels* linear) {
  if (left.cls != right.cls || right.x <= left.x || right.x + right.w <= left.x + left.w) return false;
  const int tol = std::max(o.row_tol_px, static_cast<int>(o.row_tol_frac * std::max(left.h, right.h)));
  if (std::abs(left.y - right.y) > tol || std::abs(left.y + left.h - right.y - right.h) > tol) return false;
  const int top = std::min(left.y, right.y), bottom_edge = std::max(left.y + left.h, right.y + right.h);
  const auto limit = highlight_gap_limit(camera, left.x, right.x + right.w, top, bottom_edge, o, width_tol, size_slack_px);
  if (!limit) return false;
  const double max_gap = *limit;
  const int y0 = std::max(left.y, right.y), y1 = std::min(left.y + left.h, right.y + right.h);
  RowWalk lw(left_runs), rw(right_runs);
  int highlight_rows = 0;
  for (int y = y0; y < y1; ++y) {
    const auto l = lw.row(y), r = rw.row(y);
    if (l.empty() || r.empty()) continue;
    const int gap = r.front().x0 - l.back().x1;
    if (gap < 0) return false;  // interleaved: not side by side
    if (gap <= max_gap && gap_is_highlight(bgr, classes, y, l.back(), r.front(), o, linear)) ++highlight_rows;
  }
  return y1 > y0 && highlight_rows >= o.gap_rows_frac * (y1 - y0);
}

void append_joined_runs(std::span<const Run> left, std::span<const Run> right, std::vector<Run>& out) {
  if (left.empty() || right.empty()) return;
  const int y0 = std::min(left.front().y, right.front().y), y1 = std::max(left.back().y, right.back().y);
  RowWalk lw(left), rw(right);
  for (int y = y0; y <= y1; ++y) {
    const auto l = lw.row(y), r = rw.row(y);
    if (l.empty() || r.empty()) {
      out.insert(out.end(), l.begin(), l.end());
      out.insert(out.end(), r.begin(), r.end());
      continue;
    }
    out.insert(out.end(), l.begin(), l.end() - 1);
    out.push_back(Run{y, l.back().x0, r.front().x1, l.back().bit});
    out.insert(out.end(), r.begin() + 1, r.end());
  }
}

int append_filled_runs(const cv::Mat& bgr, const cv::Mat& classes, std::span<const Run> runs, double max_gap_px,
                       const HighlightOptions& o, std::vector<Run>& out, const LinearLevels* linear) {
  int filled = 0;
  const std::size_t start = out.size();
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Run& r = runs[k];
    const bool same_row = out.size() > start && out.back().y == r.y;
    if (same_row && r.x0 - out.back().x1 <= max_gap_px && gap_is_highlight(bgr, classes, r.y, runs[k - 1], r, o, linear)) {
      out.back().x1 = r.x1;
      ++filled;
    } else {
      out.push_back(r);
    }
  }
  return filled;
}

Blob blob_of_runs(ColourClass cls, std::span<const Run> runs) {
  Blob b;
  b.cls = cls;
  b.first_run = 0;
  b.run_count = 0;
  if (runs.empty()) return b;
  std::int64_t sx = 0, sy = 0;
  int y0 = runs.front().y, y1 = runs.front().y, x0 = runs.front().x0, x1 = runs.front().x1;
  for (const Run& r : runs) {
    const int len = r.x1 - r.x0;
    b.area += len;
    sx += static_cast<std::int64_t>(len) * (r.x0 + r.x1 - 1) / 2;  // the sum of x over the run (an integer)
    sy += static_cast<std::int64_t>(len) * r.y;
    y0 = std::min(y0, r.y);
    y1 = std::max(y1, r.y);
    x0 = std::min(x0, r.x0);
    x1 = std::max(x1, r.x1);
  }
  b.x = x0;
  b.w = x1 - x0;
  b.y = y0;
  b.h = y1 - y0 + 1;
  if (b.area > 0) {
    b.cx = static_cast<double>(sx) / b.area;
    b.cy = static_cast<double>(sy) / b.area;
  }
  return b;
}

}  // namespace robocop::vision
