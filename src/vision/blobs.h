// Blobs: 8-connected regions of one colour class, found from run lengths.
//
// Segmenter turns a frame into blobs of every class at once. For each row it
// classifies the pixels through a ColourLut into class bytes (colour_class.h),
// cuts the row into runs (maximal spans of one non-zero class byte) at its
// class changes (row_changes.h), and joins each run with the runs of the same
// class in the row above that touch it 8-connectedly (spans [a0,a1) and
// [b0,b1) touch when a0 <= b1 and b0 <= a1), using union-find over run indices (the root of a set is its first run in
// raster order, so blob ids come out in the raster order of each blob's first
// pixel). Per blob it sums, in closed form per run, the area, bounding box and
// the sums of x and y, giving the centroid — the tutorial's "middle mass".
//
// Guarantees, tested against cv::connectedComponentsWithStats(…, 8) on each
// class mask: the same set of blobs with identical areas, boxes and centroids.
// Noise removal: blobs smaller than `min_area` pixels are dropped (from 2 up,
// single pixels with no 8-neighbour of their class are never made runs at all,
// which is what keeps a noisy dark floor cheap; runs_found() and blobs_found()
// then leave them out), and an
// optional 3×3 opening (erode then dilate, pixels outside the image ignored —
// cv::morphologyEx(MORPH_OPEN) with its default border) is applied to the class
// image first, which then costs a second pass over the class bytes.
//
// Allocation: reserve(w, h) sizes every buffer for the worst case of a w×h frame
// (one run per pixel); process() then never allocates for frames of that size.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/colour_class.h"
#include "vision/colour_lut.h"

namespace robocop::vision {

// One run: pixels [x0, x1) of row y, all of class bit `bit`.
struct Run {
  std::int32_t y = 0;
  std::int32_t x0 = 0, x1 = 0;
  std::uint8_t bit = 0;
};

struct Blob {
  ColourClass cls = ColourClass::Criminal;
  int area = 0;                  // [px]
  int x = 0, y = 0, w = 0, h = 0;  // bounding box [px]: columns x..x+w-1, rows y..y+h-1
  double cx = 0.0, cy = 0.0;     // centroid (mean pixel coordinate) [px]
  int first_run = 0, run_count = 0;  // this blob's runs in Segmenter::runs(), raster order
};

struct SegmentOptions {
  int min_area = 1;      // drop blobs with fewer pixels
  bool open3x3 = false;  // 3×3 opening of the class image before labelling
};

class Segmenter {
public:
  // Sizes buffers for frames of w×h pixels (called by process() on a size change).
  void reserve(int width, int height);

  // Classifies a CV_8UC3 BGR frame and labels it. Throws std::invalid_argument
  // for another type (the CLI checks images before they get here).
  void process(const cv::Mat& bgr, const ColourLut& lut, const SegmentOptions& options);
  // Labels an existing CV_8UC1 image of class bytes (0 or one class bit).
  void process_classes(const cv::Mat& classes, const SegmentOptions& options);

  // Class bytes of the last frame (after the opening, when enabled).
  const cv::Mat& classes() const { return options_open_ ? opened_ : classes_; }
  // Blobs of every class, in raster order of their first pixel.
  std::span<const Blob> blobs() const { return {blobs_.data(), blobs_.size()}; }
  // Runs grouped by blob; Blob::first_run/run_count index this.
  std::span<const Run> runs() const { return {sorted_runs_.data(), sorted_runs_.size()}; }
  // Runs and blobs found in the last frame before `min_area` dropped any.
  std::size_t runs_found() const { return runs_.size(); }
  std::size_t blobs_found() const { return acc_.size(); }
  std::span<const Run> runs_of(const Blob& b) const {
    return {sorted_runs_.data() + b.first_run, static_cast<std::size_t>(b.run_count)};
  }

private:
  void label(const SegmentOptions& options);
  void open_classes();
  // Cuts row y into runs and joins them with the previous row's. `above` and
  // `below` are the neighbouring rows of class bytes (nullptr: none, or all 0);
  // with drop_isolated_, a one-pixel run with no pixel of its class among
  // them is no run — it could only ever be a blob of area 1.
  void add_row_runs(const std::uint8_t* row, int y, const std::uint8_t* above, const std::uint8_t* below);
  bool isolated(int x, std::uint8_t bit, const std::uint8_t* above, const std::uint8_t* below) const;
  void finish(const SegmentOptions& options);
  int find(int i);

  int width_ = 0, height_ = 0;
  bool options_open_ = false;
  bool drop_isolated_ = false;  // min_area >= 2: single pixels with no neighbour of their class are skipped
  cv::Mat classes_, opened_, eroded_;
  std::vector<Run> runs_;
  std::vector<std::int32_t> parent_;
  std::vector<std::int32_t> blob_of_;
  struct Acc {
    std::int64_t sum_x, sum_y;
    std::int32_t area, x0, y0, x1, y1;
    std::uint8_t bit;
    std::int32_t keep;  // index in blobs_, or -1
  };
  std::vector<Acc> acc_;
  std::vector<Blob> blobs_;
  std::vector<std::int32_t> cursor_;
  std::vector<Run> sorted_runs_;
  std::vector<std::uint64_t> changes_;  // class changes of the row being cut (row_changes.h)
  int prev_begin_ = 0, prev_end_ = 0;  // runs of the previous row
};

}  // namespace robocop::vision
