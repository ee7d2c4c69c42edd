#include "vision/perception.h"

#include <algorithm>
#include <stdexcept>

#include "vision/lens_correction.h"

namespace robocop::vision {

namespace {
constexpr int kMinSplitWidthPx = 6;          // [px] a narrower blob holds no two cylinders' parts: judged whole
constexpr std::size_t kMinPartColumns = 2;   // [upright columns] a narrower part is not tried
constexpr int kFootEndDivisor = 5;           // a fifth of the columns off each side: the foot's middle three fifths
constexpr int kFootBandMinRows = 3;          // [rows] a foot within this of the bottom stands on it…
constexpr int kFootBandDivisor = 30;         // …or within this part of the target's height (a lower foot arc)
constexpr int kOwnRowsAboveFoot = 4;         // [rows] the target's own brightness: its foot row and these above
constexpr int kFloorGapRows = 2;             // [rows] the floor from this far below the foot (the edge blurs)…
constexpr int kFloorEndRows = 5;             // …to before this far: close enough to be what it stands on
constexpr int kFloorQuantileDivisor = 4;     // the darker quarter below the foot must be floor-dark
}  // namespace

const char* lens_correction_name(LensCorrection c) {
  switch (c) {
    case LensCorrection::Image: return "image";
    case LensCorrection::Points: return "points";
    case LensCorrection::None: return "none";
  }
  return "?";
}

std::optional<LensCorrection> lens_correction(const std::string& name) {
  for (const LensCorrection c : {LensCorrection::Image, LensCorrection::Points, LensCorrection::None})
    if (name == lens_correction_name(c)) return c;
  return std::nullopt;
}

Perception::Perception(const ColourSet& colours, const CameraModel& camera, const PerceptionOptions& options)
    : lut_(colours, camera.response), camera_(camera), options_(options), part_options_(options.targets),
      min_value_(colours.min_value), lens_(camera.lens()) {
  const bool distorted = lens_.distorted();
  remap_ = distorted && options.lens == LensCorrection::Image;
  undistort_points_ = distorted && options.lens == LensCorrection::Points;
  if (remap_) {
    map_ = make_undistort_map(lens_);
    undistorted_.create(camera.height_px, camera.width_px, CV_8UC3);
  }
  for (int v = 0; v < 256; ++v)
    linear_[static_cast<std::size_t>(v)] = static_cast<std::uint8_t>(
        camera.response.linear() ? v : std::lround(255.0 * decode(camera.response, v / 255.0)));
  if (!camera.response.linear()) splitter_.set_linear_levels(linear_);
  part_options_.narrow_solidity = options.targets.part_narrow_solidity;
  part_options_.min_width_frac = options.targets.part_min_width_frac;
  segmenter_.reserve(camera.width_px, camera.height_px);
  shapes_.reserve(camera.height_px);
  const auto pixels = static_cast<std::size_t>(camera.width_px) * static_cast<std::size_t>(camera.height_px);
  targets_.reserve(pixels / static_cast<std::size_t>(std::max(options.targets.min_area, 1)) + 1);
  for (auto& v : by_class_) v.reserve(pixels / static_cast<std::size_t>(std::max(options.segment.min_area, 1)) + 1);
  target_runs_.reserve(pixels);
  splitter_.reserve(camera.width_px, camera.height_px);
  foot_row_.reserve(static_cast<std::size_t>(camera.width_px));
  candidates_.reserve(targets_.capacity());
}

bool Perception::split_and_evaluate(const cv::Mat& bgr, const Blob& b, int blob_index) {
  const auto runs = segmenter_.runs_of(b);
  const auto cuts = splitter_.cut(bgr, b, runs, camera_, options_.targets);
  if (cuts.size() <= 2) return false;  // no split point: nothing new to try
  bool any = false;
  for (std::size_t s = 0; s + 1 < cuts.size(); ++s) {
    if (cuts[s + 1] - cuts[s] < kMinPartColumns) continue;
    // The part as a blob of its own: runs clipped, row by row, to the pixel
    // columns between its two (upright) cuts.
    const std::size_t first = target_runs_.size();
    for (const Run& r : runs) {
      const int ra = std::max(r.x0, splitter_.column(cuts[s], r.y));
      const int re = std::min(r.x1, splitter_.column(cuts[s + 1], r.y));
      if (ra < re) target_runs_.push_back(Run{r.y, ra, re, r.bit});
    }
    keep_main_rows(first);
    Blob sub;
    sub.cls = b.cls;
    std::int64_t sx = 0, sy = 0;
    int y0 = b.y + b.h, y1 = b.y - 1, sx0 = b.x + b.w, sx1 = b.x;
    for (std::size_t k = first; k < target_runs_.size(); ++k) {
      const Run& r = target_runs_[k];
      const int len = r.x1 - r.x0;
      sub.area += len;
      sx += static_cast<std::int64_t>(len) * (r.x0 + r.x1 - 1) / 2;
      sy += static_cast<std::int64_t>(len) * r.y;
      y0 = std::min(y0, r.y);
      y1 = std::max(y1, r.y);
      sx0 = std::min(sx0, r.x0);
      sx1 = std::max(sx1, r.x1);
    }
    if (sub.area < options_.targets.min_area) {
      target_runs_.resize(first);
      continue;
    }
    sub.x = sx0;
    sub.w = sx1 - sx0;
    sub.y = y0;
    sub.h = y1 - y0 + 1;
    sub.cx = static_cast<double>(sx) / sub.area;
    sub.cy = static_cast<double>(sy) / sub.area;
    const bool behind = splitter_.behind_neighbour(s, options_.targets.behind_rows);
    if (judge(bgr, sub, {target_runs_.data() + first, target_runs_.size() - first}, blob_index, static_cast<int>(first),
              behind))
      any = true;
    else
      target_runs_.resize(first);
  }
  return any;
}

void Perception::keep_main_rows(std::size_t first) {
  // Blocks of consecutive rows; the one with the most pixels is the part's body.
  std::size_t best_begin = first, best_end = first, begin = first;
  long best_area = -1, area = 0;
  for (std::size_t k = first; k <= target_runs_.size(); ++k) {
    const bool block_ends = k == target_runs_.size() || (k > begin && target_runs_[k].y > target_runs_[k - 1].y + 1);
    if (block_ends) {
      if (area > best_area) {
        best_area = area;
        best_begin = begin;
        best_end = k;
      }
      begin = k;
      area = 0;
    }
    if (k < target_runs_.size()) area += target_runs_[k].x1 - target_runs_[k].x0;
  }
  if (best_begin > first) std::copy(target_runs_.begin() + static_cast<std::ptrdiff_t>(best_begin),
                                    target_runs_.begin() + static_cast<std::ptrdiff_t>(best_end),
                                    target_runs_.begin() + static_cast<std::ptrdiff_t>(first));
  target_runs_.resize(first + (best_end - best_begin));
}

bool Perception::judge(const cv::Mat& bgr, const Blob& b, std::span<const Run> runs, int blob_index, int runs_first,
                       bool behind_neighbour) {
  const MeasuredBox box = undistort_points_ ? undistorted_box(b, runs, lens_) : box_of(b);
  Shape shape;
  if (options_.targets.filter == ShapeFilter::Cylinder) shape = shapes_.analyse(b, runs, options_.targets.shape);
  Target t;
  BlobSurroundings around;
  if (options_.targets.filter == ShapeFilter::Cylinder) around.top_in_dark = top_in_dark(bgr, b, runs);
  around.behind_neighbour = behind_neighbour;
  bool ok = evaluate_target(b, shape, camera_, runs_first >= 0 ? part_options_ : options_.targets, t, around, &box);
  const char* verdict = t.rejected ? t.rejected : "accepted";
  if (ok && options_.targets.filter == ShapeFilter::Cylinder && !stands_on_floor(bgr, t, runs)) {
    ok = false;
    verdict = "brighter below its foot than a floor";
  }
  if (record_) {
    candidates_.push_back({blob_index, b.x, b.y, b.w, b.h, runs_first >= 0, verdict, candidate_runs_.size(), runs.size()});
    candidate_runs_.insert(candidate_runs_.end(), runs.begin(), runs.end());
  }
  if (!ok) return false;
  t.blob = blob_index;
  if (runs_first >= 0) {
    t.runs_first = runs_first;
    t.runs_count = static_cast<int>(runs.size());
  }
  targets_.push_back(t);
  return true;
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
  foot_row_.assign(static_cast<std::size_t>(x1 - x0), -1);
  for (const Run& r : runs) {
    if (r.y < bottom - foot_band) continue;  // only feet in the bottom band count
    for (int x = std::max(r.x0, x0); x < std::min(r.x1, x1); ++x) {
      int& f = foot_row_[static_cast<std::size_t>(x - x0)];
      f = std::max(f, r.y);
    }
  }
  const cv::Mat& cls = classes();
  const std::uint8_t bit = class_bit(t.kind);
  const std::uint8_t in_front_bits =
      class_bit(ColourClass::Criminal) | class_bit(ColourClass::Hostage) | class_bit(ColourClass::Door);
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
      if (!(cls.ptr<std::uint8_t>(y)[x] & in_front_bits)) {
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

std::span<const Target> Perception::process(const cv::Mat& frame) {
  if (frame.type() != CV_8UC3 || frame.cols != camera_.width_px || frame.rows != camera_.height_px)
    throw std::invalid_argument("Perception::process: expected a CV_8UC3 frame of the camera's size");
  if (remap_) undistort_frame(frame, map_, undistorted_);
  const cv::Mat& bgr = remap_ ? undistorted_ : frame;
  segmenter_.process(bgr, lut_, options_.segment);
  targets_.clear();
  target_runs_.clear();
  candidates_.clear();
  candidate_runs_.clear();
  for (auto& v : by_class_) v.clear();
  const auto blobs = segmenter_.blobs();
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    const Blob& b = blobs[i];
    by_class_[static_cast<std::size_t>(b.cls)].push_back(b);
    if (b.cls != ColourClass::Criminal && b.cls != ColourClass::Hostage) continue;
    if (b.area < options_.targets.min_area) continue;
    // Same-coloured targets side by side merge into one blob: try the parts
    // blob_split.h cuts it into; the whole blob counts only when no part does.
    // A blob running off both the top and the bottom shows no feet or tops to
    // cut at: it is judged whole.
    const bool full_height = b.y <= 0 && b.y + b.h >= camera_.height_px;
    if (options_.targets.filter == ShapeFilter::Cylinder && b.w >= kMinSplitWidthPx && !full_height &&
        split_and_evaluate(bgr, b, static_cast<int>(i)))
      continue;
    judge(bgr, b, segmenter_.runs_of(b), static_cast<int>(i), -1);
  }
  std::sort(targets_.begin(), targets_.end(), [](const Target& a, const Target& b) {
    return a.cx != b.cx ? a.cx < b.cx : a.cy < b.cy;
  });
  for (std::size_t i = 0; i < targets_.size(); ++i) targets_[i].number = static_cast<int>(i) + 1;
  return targets();
}

std::span<const Run> Perception::runs_of(const Target& t) const {
  if (t.runs_first < 0) return segmenter_.runs_of(segmenter_.blobs()[static_cast<std::size_t>(t.blob)]);
  return {target_runs_.data() + t.runs_first, static_cast<std::size_t>(t.runs_count)};
}

void Perception::map_like_frame(const cv::Mat& image, cv::Mat& out) const {
  if (!remap_) {
    image.copyTo(out);
    return;
  }
  undistort_frame(image, map_, out);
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
