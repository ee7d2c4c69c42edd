#include "vision/perception.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "vision/highlight_join.h"
#include "vision/lens_correction.h"
#include "vision/object_colour.h"

namespace robocop::vision {

namespace {
constexpr int kMinSplitWidthPx = 6;          // [px] a narrower blob holds no two cylinders' parts: judged whole
constexpr std::size_t kMinPartColumns = 2;   // [upright columns] a narrower part is not tried
constexpr int kNoJoin = -1;                  // join_: a blob judged on its own…
constexpr int kJoinedRight = -2;             // …the right one of a joined pair…
constexpr int kJoinedDone = -3;              // …or one of a pair that made a target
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
  for (int v = 0; v < 256; ++v) {
    const double lin = camera.response.linear() ? v : 255.0 * decode(camera.response, v / 255.0);
    linear_f_[static_cast<std::size_t>(v)] = static_cast<float>(lin);
    linear_[static_cast<std::size_t>(v)] = static_cast<std::uint8_t>(std::lround(lin));
  }
  object_colour_.emplace(colours, linear_f_);
  linear_camera_ = camera.response.linear();
  if (!linear_camera_) splitter_.set_linear_levels(linear_);
  part_options_.narrow_solidity = options.targets.part_narrow_solidity;
  part_options_.min_width_frac = options.targets.part_min_width_frac;
  segmenter_.reserve(camera.width_px, camera.height_px);
  shapes_.reserve(camera.height_px);
  const auto pixels = static_cast<std::size_t>(camera.width_px) * static_cast<std::size_t>(camera.height_px);
  targets_.reserve(pixels / static_cast<std::size_t>(std::max(options.targets.min_area, 1)) + 1);
  for (auto& v : by_class_) v.reserve(pixels / static_cast<std::size_t>(std::max(options.segment.min_area, 1)) + 1);
  target_runs_.reserve(pixels);
  joined_runs_.reserve(pixels / 2 + 1);  // two blobs' runs: at most one in two pixels of a row
  filled_runs_.reserve(pixels / 2 + 1);
  join_.reserve(by_class_[0].capacity());
  target_blobs_.reserve(by_class_[0].capacity());
  splitter_.reserve(camera.width_px, camera.height_px);
  foot_row_.reserve(static_cast<std::size_t>(camera.width_px));
  candidates_.reserve(targets_.capacity());
}

bool Perception::split_and_evaluate(const cv::Mat& bgr, const Blob& b, std::span<const Run> runs, int blob_index) {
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
    const std::span<const Run> own{target_runs_.data() + first, target_runs_.size() - first};
    const Blob sub = blob_of_runs(b.cls, own);
    if (sub.area < options_.targets.min_area) {
      target_runs_.resize(first);
      continue;
    }
    const bool behind = splitter_.behind_neighbour(s, options_.targets.behind_rows);
    if (judge(bgr, sub, own, blob_index, static_cast<int>(first), true, behind))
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
                       bool part, bool behind_neighbour) {
  const MeasuredBox box = undistort_points_ ? undistorted_box(b, runs, lens_) : box_of(b);
  Shape shape;
  if (options_.targets.filter == ShapeFilter::Cylinder) shape = shapes_.analyse(b, runs, options_.targets.shape);
  Target t;
  BlobSurroundings around;
  if (options_.targets.filter == ShapeFilter::Cylinder) around.top_in_dark = top_in_dark(bgr, b, runs);
  around.behind_neighbour = behind_neighbour;
  const TargetOptions& to = part ? part_options_ : options_.targets;
  bool ok = evaluate_target(b, shape, camera_, to, t, around, &box);
  // Rejected, perhaps for a foot hidden behind something nearer: judged
  // again, with that known, from its top (targets.h).
  if (!ok && options_.targets.filter == ShapeFilter::Cylinder && options_.targets.hidden_foot &&
      foot_hidden(bgr, b, runs, box)) {
    around.foot_hidden = true;
    ok = evaluate_target(b, shape, camera_, to, t, around, &box);
  }
  const char* verdict = t.rejected ? t.rejected : "accepted";
  // A hidden foot stands on no floor in view: foot_hidden() checked what hides it.
  if (ok && options_.targets.filter == ShapeFilter::Cylinder && t.distance_source != DistanceSource::Top &&
      !stands_on_floor(bgr, t, runs)) {
    ok = false;
    verdict = "brighter below its foot than a floor";
  }
  if (ok && options_.targets.object_colour &&
      !object_colour_->ok(bgr, b.cls, b.x, b.y, b.w, b.h, b.area)) {
    ok = false;
    verdict = "mean colour outside its class's band";
  }
  if (record_) {
    candidates_.push_back({blob_index, b.x, b.y, b.w, b.h, part, verdict, candidate_runs_.size(), runs.size()});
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

void Perception::find_highlight_joins(const cv::Mat& bgr) {
  const auto blobs = segmenter_.blobs();
  join_.assign(blobs.size(), kNoJoin);
  if (options_.targets.filter != ShapeFilter::Cylinder || !options_.targets.highlight.join) return;
  target_blobs_.clear();
  for (std::size_t i = 0; i < blobs.size(); ++i)
    if (blobs[i].cls == ColourClass::Criminal || blobs[i].cls == ColourClass::Hostage)
      target_blobs_.push_back(static_cast<int>(i));
  const TargetOptions& o = options_.targets;
  auto right_edge = [&blobs](int k) { return blobs[static_cast<std::size_t>(k)].x + blobs[static_cast<std::size_t>(k)].w; };
  for (const int i : target_blobs_) {
    if (join_[static_cast<std::size_t>(i)] != kNoJoin) continue;
    const Blob& left = blobs[static_cast<std::size_t>(i)];
    int best = -1;  // the widest pair the highlight joins: blobs inside its gap (its core's specks) go with it
    for (const int k : target_blobs_) {
      const Blob& right = blobs[static_cast<std::size_t>(k)];
      if (k == i || join_[static_cast<std::size_t>(k)] != kNoJoin || right.cls != left.cls || right.x <= left.x ||
          (best >= 0 && right_edge(k) <= right_edge(best)))
        continue;
      if (split_by_highlight(bgr, classes(), left, segmenter_.runs_of(left), right, segmenter_.runs_of(right), camera_,
                             o.highlight, o.width_tol, o.size_slack_px, linear_or_null()))
        best = k;
    }
    if (best < 0) continue;
    join_[static_cast<std::size_t>(i)] = best;
    join_[static_cast<std::size_t>(best)] = kJoinedRight;
  }
}

void Perception::mark_inside(const Blob& joined) {
  for (const int k : target_blobs_) {
    const Blob& b = segmenter_.blobs()[static_cast<std::size_t>(k)];
    if (b.cls == joined.cls && join_[static_cast<std::size_t>(k)] == kNoJoin && b.x >= joined.x && b.y >= joined.y &&
        b.x + b.w <= joined.x + joined.w && b.y + b.h <= joined.y + joined.h)
      join_[static_cast<std::size_t>(k)] = kJoinedDone;
  }
}

bool Perception::evaluate_highlighted(const cv::Mat& bgr, const Blob& b, std::span<const Run> runs, int blob_index,
                                      bool joined) {
  const TargetOptions& o = options_.targets;
  const auto limit =
      highlight_gap_limit(camera_, b.x, b.x + b.w, b.y, b.y + b.h, o.highlight, o.width_tol, o.size_slack_px);
  filled_runs_.clear();
  int filled = 0;
  if (limit) filled = append_filled_runs(bgr, classes(), runs, *limit, o.highlight, filled_runs_, linear_or_null());
  else filled_runs_.assign(runs.begin(), runs.end());
  if (!joined && filled == 0) return false;
  const Blob f = blob_of_runs(b.cls, filled_runs_);
  const bool full_height = f.y <= 0 && f.y + f.h >= camera_.height_px;
  if (f.w >= kMinSplitWidthPx && !full_height && split_and_evaluate(bgr, f, filled_runs_, blob_index)) return true;
  // Whole: its runs kept with the parts' (runs_of()).
  const std::size_t first = target_runs_.size();
  target_runs_.insert(target_runs_.end(), filled_runs_.begin(), filled_runs_.end());
  if (judge(bgr, f, {target_runs_.data() + first, filled_runs_.size()}, blob_index, static_cast<int>(first), false))
    return true;
  target_runs_.resize(first);
  return false;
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
  // A glossy cylinder split in two by its highlight is judged as one; when
  // no target comes of the pair, each is judged on its own.
  find_highlight_joins(bgr);
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    const int right = join_[i];
    if (right < 0) continue;
    joined_runs_.clear();
    append_joined_runs(segmenter_.runs_of(blobs[i]), segmenter_.runs_of(blobs[static_cast<std::size_t>(right)]),
                       joined_runs_);
    const Blob joined = blob_of_runs(blobs[i].cls, joined_runs_);
    const bool done = evaluate_highlighted(bgr, joined, joined_runs_, static_cast<int>(i), true);
    join_[i] = join_[static_cast<std::size_t>(right)] = done ? kJoinedDone : kNoJoin;
    if (done) mark_inside(joined);
  }
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    const Blob& b = blobs[i];
    by_class_[static_cast<std::size_t>(b.cls)].push_back(b);
    if (b.cls != ColourClass::Criminal && b.cls != ColourClass::Hostage) continue;
    if (b.area < options_.targets.min_area || join_[i] == kJoinedDone) continue;
    // Same-coloured targets side by side merge into one blob: try the parts
    // blob_split.h cuts it into; the whole blob counts only when no part does.
    // A blob running off both the top and the bottom shows no feet or tops to
    // cut at: it is judged whole.
    // One whose highlight left holes (its core of the blob's colour) is
    // judged with them filled, when that makes a target.
    const bool cylinder = options_.targets.filter == ShapeFilter::Cylinder;
    if (cylinder && options_.targets.highlight.join &&
        evaluate_highlighted(bgr, b, segmenter_.runs_of(b), static_cast<int>(i), false))
      continue;
    const bool full_height = b.y <= 0 && b.y + b.h >= camera_.height_px;
    if (cylinder && b.w >= kMinSplitWidthPx && !full_height &&
        split_and_evaluate(bgr, b, segmenter_.runs_of(b), static_cast<int>(i)))
      continue;
    judge(bgr, b, segmenter_.runs_of(b), static_cast<int>(i), -1, false);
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
