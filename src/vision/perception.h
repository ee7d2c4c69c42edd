// vision::Perception — one object that turns a BGR frame into targets and the
// line/door blobs, reusable frame after frame without allocating.
//
// Construct once with the colours (a ColourSet, compiled here into a
// ColourLut) and the camera model; then call process(bgr) per frame:
//
//   vision::Perception perception(vision::default_colours(), camera);
//   for (;;) {
//     auto targets = perception.process(frame);      // span, valid until the next process()
//     for (const vision::Target& t : targets)        // kind, box, centroid, area,
//       aim(t.bearing_rad, t.distance_m);            // confidence, distance_m, bearing_rad
//     auto line = perception.blobs_of(vision::ColourClass::Line);  // for a line follower
//     const cv::Mat& classes = perception.classes(); // per-pixel class bits (CV_8UC1)
//   }
//
// Pipeline per frame: classify (LUT, AVX2 when available) fused with run
// extraction and union-find labelling (blobs.h), then for each criminal or
// hostage blob its outline (shapes.h) and the target decision (targets.h).
// Every target-coloured blob is first cut where it may be several cylinders
// (blob_split.h); each part is tried as a target (its Target::blob is the
// parent blob; its box and runs_of() cover only the part), and the whole blob
// counts only when no part does. A part whose neighbouring part reaches both
// lower and higher stands behind it (BlobSurroundings::behind_neighbour). A
// blob running off both the top and the bottom of the image (a cylinder right
// in front) has no feet or tops to cut at and is judged whole.
// Glossy highlights (highlight_join.h): first, two blobs of one target colour
// that are one cylinder split by its highlight are joined and judged as one
// (split or whole); a blob no wider than one cylinder whose highlight left
// holes along its blended edges is judged with them filled. Either, when no
// target comes of it, is judged as it was found.
// Hidden foot: a blob rejected (its distances disagree) whose foot is hidden
// behind something nearer (foot_hidden(), BlobSurroundings::foot_hidden) is
// judged again from its top (DistanceSource::Top), and skips the floor test.
// Floor test: just below a cylinder's foot lies the dark floor, below a
// painted wall patch the lighter wall. Straight below the target's own foot
// (the lowest pixel of each middle column that reaches its bottom band, not
// the middle of its box, which for a leaning strip may lie over an occluder),
// the darker quarter of what lies there (target- and door-coloured pixels,
// something standing in front, left out; the white line may cross part of it)
// must stay under floor_contrast × the target's own brightest channel just
// above the foot.
// Dark-top test (BlobSurroundings, targets.h): a blob whose top 3 rows are
// dim (mean brightest channel under dark_top_fade × min_value) with 3/4 of the
// row 2 above it as dim (under dark_top_above × min_value) may have its top
// lost in the dark.
// Lens distortion (the camera model's `distortion`, robot/lens.h), undone as
// PerceptionOptions::lens says:
//  * Image (the default): each frame is first undistorted through a map made
//    once in the constructor (each pixel from the frame's nearest: no blended
//    colours; lens_correction.h); everything after — classes, blobs, targets
//    and their boxes, the line mask — is of the undistorted image, which has
//    the camera model's own intrinsics (undistorted() shows it).
//  * Points: the frame is used as it is; each blob's box's extreme points and
//    centroid are undistorted (MeasuredBox, targets.h) for its distances,
//    bearing and size tests, while its outline, the splitter and the floor
//    tests see the distorted pixels. Boxes stay in the frame's pixels.
//  * None: the distortion is ignored (to measure what it costs).
// bench_perception measures both (BM_LensImage, BM_LensPoints) and
// docs/camera_calibration.md ("Lens correction") their accuracy. Without
// distortion every mode is the pipeline without a lens, bit for bit.
// Guarantees: after the first frame of a given size, process() performs no heap
// allocation (tested with a counting operator new, also while undistorting);
// results depend only on the frame and the construction arguments. Input must be CV_8UC3 with the size in
// the camera model — anything else throws std::invalid_argument (check images
// at the edge with vision::check_bgr_image(), image_io.h).
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/blob_split.h"
#include "vision/blobs.h"
#include "vision/camera_model.h"
#include "vision/colour_lut.h"
#include "vision/colour_model.h"
#include "vision/object_colour.h"
#include "vision/shapes.h"
#include "vision/targets.h"

namespace robocop::vision {

enum class LensCorrection { Image, Points, None };
const char* lens_correction_name(LensCorrection c);
// "image", "points", "none"; nullopt for anything else.
std::optional<LensCorrection> lens_correction(const std::string& name);

struct PerceptionOptions {
  SegmentOptions segment{8, false};  // min_area [px], 3×3 opening
  TargetOptions targets;
  LensCorrection lens = LensCorrection::Image;  // how the camera model's distortion is undone
};

class Perception {
public:
  Perception(const ColourSet& colours, const CameraModel& camera, const PerceptionOptions& options = {});

  // Processes one frame; the returned span stays valid until the next call.
  std::span<const Target> process(const cv::Mat& bgr);

  std::span<const Target> targets() const { return {targets_.data(), targets_.size()}; }
  // Blobs (after min_area) of every class, raster order, and of one class.
  std::span<const Blob> blobs() const { return segmenter_.blobs(); }
  std::span<const Blob> blobs_of(ColourClass c) const {
    const auto& v = by_class_[static_cast<std::size_t>(c)];
    return {v.data(), v.size()};
  }
  // Per-pixel class bits of the last frame (CV_8UC1; 0 or class_bit()).
  const cv::Mat& classes() const { return segmenter_.classes(); }
  // 255 where the last frame's pixel is of class `c`, else 0 (allocates `out` once).
  void mask(ColourClass c, cv::Mat& out) const;

  // The pixels of a target of the last frame: its blob's runs, or for a part
  // of a split blob the part's own runs.
  std::span<const Run> runs_of(const Target& t) const;

  const Segmenter& segmenter() const { return segmenter_; }
  const ColourLut& lut() const { return lut_; }
  const CameraModel& camera() const { return camera_; }
  // The last frame undistorted (LensCorrection::Image with a distorting
  // lens; the image the targets' boxes refer to), else nullptr.
  const cv::Mat* undistorted() const { return remap_ ? &undistorted_ : nullptr; }
  // An image of the frame's pixels (a label image, …) mapped as the frame is
  // when undistorted, taking each pixel's nearest (no new values); a copy
  // when the frame is not undistorted.
  void map_like_frame(const cv::Mat& image, cv::Mat& out) const;
  const PerceptionOptions& options() const { return options_; }

  // Every blob or blob part judged in the last frame and the verdict, for
  // diagnostics (`vision-eval --explain`); only recorded while enabled.
  struct Candidate {
    int blob = -1;              // index into blobs()
    int x = 0, y = 0, w = 0, h = 0;
    bool part = false;          // a split part rather than the whole blob
    const char* verdict = "";   // "accepted" or why not (static string)
    std::size_t runs_first = 0, runs_count = 0;  // its pixels: candidate_runs()
  };
  void record_candidates(bool on) { record_ = on; }
  std::span<const Candidate> candidates() const { return {candidates_.data(), candidates_.size()}; }
  std::span<const Run> candidate_runs(const Candidate& c) const { return {candidate_runs_.data() + c.runs_first, c.runs_count}; }

private:
  // Cuts a blob (or two joined across a highlight) into parts and judges
  // each; whether any was accepted.
  bool split_and_evaluate(const cv::Mat& bgr, const Blob& b, std::span<const Run> runs, int blob_index);
  // Keeps, of the part runs from target_runs_[first] on, only its body: the
  // block of consecutive rows with the most pixels. Rows cut off from it by an
  // empty row are stray edge pixels of a neighbouring cylinder inside the cut.
  void keep_main_rows(std::size_t first);
  // Pairs of blobs that are one cylinder split by a highlight
  // (highlight_join.h) into join_ (the left one holds the right one's index).
  void find_highlight_joins(const cv::Mat& bgr);
  // Marks the blobs of its colour inside a joined pair's box (specks of its
  // highlight's core) as judged with it.
  void mark_inside(const Blob& joined);
  // Judges a blob (`joined`: two joined across a highlight) with the holes
  // its highlight leaves filled, split or whole; whether any target came of
  // it. A blob on its own with no such hole is left to the usual path (false).
  bool evaluate_highlighted(const cv::Mat& bgr, const Blob& b, std::span<const Run> runs, int blob_index, bool joined);
  // Judges one blob (or part, or joined pair) as a target; appends it when
  // accepted. `runs_first`: where its runs start in target_runs_ (-1: the
  // whole blob's own runs). `part`: a split part (part_options_ in force).
  // `behind_neighbour`: BlobSurroundings::behind_neighbour of a part.
  bool judge(const cv::Mat& bgr, const Blob& b, std::span<const Run> runs, int blob_index, int runs_first, bool part,
             bool behind_neighbour = false);
  // Measurements of the frame around a blob (perception_surroundings.cpp):
  // the floor test, BlobSurroundings::top_in_dark and ::foot_hidden.
  bool stands_on_floor(const cv::Mat& bgr, const Target& t, std::span<const Run> runs);
  bool top_in_dark(const cv::Mat& bgr, const Blob& b, std::span<const Run> runs) const;
  bool foot_hidden(const cv::Mat& bgr, const Blob& b, std::span<const Run> runs, const MeasuredBox& box);
  // Each column's lowest pixel over [x0, x1) into foot_row_ (-1: none), of
  // the runs from row `from_row` on.
  void lowest_rows(std::span<const Run> runs, int x0, int x1, int from_row);

  ColourLut lut_;
  std::array<std::uint8_t, 256> linear_{};  // raw level -> linear level (the camera's response undone)
  std::array<float, 256> linear_f_{};       // the same, unrounded (object_colour.h's means)
  std::optional<ObjectColour> object_colour_;  // whether a target's object is of its class (object_colour.h)
  bool linear_camera_ = true;
  const std::array<std::uint8_t, 256>* linear_or_null() const { return linear_camera_ ? nullptr : &linear_; }
  CameraModel camera_;
  PerceptionOptions options_;
  TargetOptions part_options_;  // for split parts: part_narrow_solidity and part_min_width_frac in force
  double min_value_;            // the colours' darkest classified level (top_in_dark())
  Segmenter segmenter_;
  ShapeAnalyser shapes_;
  std::vector<Target> targets_;
  std::array<std::vector<Blob>, kNumClasses> by_class_;
  BlobSplitter splitter_;
  std::vector<int> foot_row_;     // stands_on_floor(): lowest row of each column
  std::vector<Run> target_runs_;  // the runs of split parts and joined pairs, accepted or being judged
  std::vector<int> join_;         // per blob: the right one's index for a left one, else a kJoin… mark
  std::vector<int> target_blobs_; // find_highlight_joins(): the indices of the target-coloured blobs
  std::vector<Run> joined_runs_;  // the runs of the joined pair being judged…
  std::vector<Run> filled_runs_;  // …and of the blob or pair with its highlight's holes filled
  bool record_ = false;
  std::vector<Candidate> candidates_;
  std::vector<Run> candidate_runs_;
  // LensCorrection::Image: for each undistorted pixel the frame's nearest
  // (lens_correction.h), and the undistorted frame.
  bool remap_ = false;
  std::vector<std::int32_t> map_;
  cv::Mat undistorted_;
  // LensCorrection::Points with a distorting lens.
  bool undistort_points_ = false;
  robot::Lens lens_;
};

}  // namespace robocop::vision
