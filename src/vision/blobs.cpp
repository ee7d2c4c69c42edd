#include "vision/blobs.h"

#include <algorithm>
#include <stdexcept>

#include "vision/row_changes.h"

namespace robocop::vision {

void Segmenter::reserve(int width, int height) {
  width_ = width;
  height_ = height;
  const auto pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  // Worst case: every pixel its own run (alternating classes) and its own blob.
  runs_.reserve(pixels);
  parent_.reserve(pixels);
  blob_of_.reserve(pixels);
  acc_.reserve(pixels);
  blobs_.reserve(pixels);
  cursor_.reserve(pixels);
  sorted_runs_.reserve(pixels);
  changes_.assign(static_cast<std::size_t>(change_words_for(width)), 0);
  classes_.create(height, width, CV_8UC1);
}

int Segmenter::find(int i) {
  std::int32_t* p = parent_.data();
  while (p[i] != i) {
    p[i] = p[p[i]];  // path halving
    i = p[i];
  }
  return i;
}

bool Segmenter::isolated(int x, std::uint8_t bit, const std::uint8_t* above, const std::uint8_t* below) const {
  const int a = std::max(x - 1, 0), e = std::min(x + 1, width_ - 1);
  for (const std::uint8_t* r : {above, below})
    if (r != nullptr)
      for (int k = a; k <= e; ++k)
        if (r[k] == bit) return false;
  return true;
}

void Segmenter::add_row_runs(const std::uint8_t* row, int y, const std::uint8_t* above, const std::uint8_t* below) {
  const int begin = static_cast<int>(runs_.size());
  // Consecutive class changes bound the runs and the gaps between them.
  std::uint64_t* changes = changes_.data();
  class_changes(row, width_, changes);
  const int words = change_words_for(width_);
  int x0 = 0;
  std::uint8_t bit = 0;
  for (int k = 0; k < words; ++k) {
    for (std::uint64_t m = changes[k]; m != 0; m &= m - 1) {
      const int x = (k << 6) + __builtin_ctzll(m);
      if (bit != 0 && !(drop_isolated_ && x == x0 + 1 && isolated(x0, bit, above, below))) {
        parent_.push_back(static_cast<std::int32_t>(runs_.size()));
        runs_.push_back(Run{y, x0, x, bit});
      }
      bit = x < width_ ? row[x] : 0;
      x0 = x;
    }
  }
  const int end = static_cast<int>(runs_.size());
  // Join with the previous row's runs of the same class that touch 8-connectedly.
  int p = prev_begin_;
  for (int c = begin; c < end; ++c) {
    const Run& cur = runs_[static_cast<std::size_t>(c)];
    while (p < prev_end_ && runs_[static_cast<std::size_t>(p)].x1 < cur.x0) ++p;
    for (int q = p; q < prev_end_; ++q) {
      const Run& up = runs_[static_cast<std::size_t>(q)];
      if (up.x0 > cur.x1) break;
      if (up.bit != cur.bit) continue;
      const int a = find(q), b = find(c);
      if (a == b) continue;
      // The root is the set's first run in raster order.
      if (a < b) parent_[static_cast<std::size_t>(b)] = a;
      else parent_[static_cast<std::size_t>(a)] = b;
    }
  }
  prev_begin_ = begin;
  prev_end_ = end;
}

void Segmenter::finish(const SegmentOptions& options) {
  const int n = static_cast<int>(runs_.size());
  blob_of_.resize(static_cast<std::size_t>(n));
  acc_.clear();
  for (int i = 0; i < n; ++i) {
    const int root = find(i);
    const Run& r = runs_[static_cast<std::size_t>(i)];
    const std::int32_t len = r.x1 - r.x0;
    std::int32_t id;
    if (root == i) {
      id = static_cast<std::int32_t>(acc_.size());
      acc_.push_back(Acc{0, 0, 0, r.x0, r.y, r.x1 - 1, r.y, r.bit, -1});
    } else {
      id = blob_of_[static_cast<std::size_t>(root)];
    }
    blob_of_[static_cast<std::size_t>(i)] = id;
    Acc& a = acc_[static_cast<std::size_t>(id)];
    a.area += len;
    // Sum of x over [x0, x1) = len·(x0 + x1 − 1)/2, exact in integers.
    a.sum_x += static_cast<std::int64_t>(len) * (r.x0 + r.x1 - 1) / 2;
    a.sum_y += static_cast<std::int64_t>(len) * r.y;
    a.x0 = std::min(a.x0, r.x0);
    a.x1 = std::max(a.x1, r.x1 - 1);
    a.y1 = r.y;  // runs arrive in raster order
  }
  blobs_.clear();
  cursor_.clear();
  for (auto& a : acc_) {
    if (a.area < options.min_area) continue;
    a.keep = static_cast<std::int32_t>(blobs_.size());
    Blob b;
    b.cls = class_of_bit(a.bit);
    b.area = a.area;
    b.x = a.x0;
    b.y = a.y0;
    b.w = a.x1 - a.x0 + 1;
    b.h = a.y1 - a.y0 + 1;
    b.cx = static_cast<double>(a.sum_x) / a.area;
    b.cy = static_cast<double>(a.sum_y) / a.area;
    blobs_.push_back(b);  // first_run and run_count are filled in below
    cursor_.push_back(0);
  }
  // Count runs per kept blob, then place them (stable, so raster order holds).
  for (int i = 0; i < n; ++i) {
    const std::int32_t k = acc_[static_cast<std::size_t>(blob_of_[static_cast<std::size_t>(i)])].keep;
    if (k >= 0) ++blobs_[static_cast<std::size_t>(k)].run_count;
  }
  int offset = 0;
  for (std::size_t k = 0; k < blobs_.size(); ++k) {
    blobs_[k].first_run = offset;
    cursor_[k] = offset;
    offset += blobs_[k].run_count;
  }
  sorted_runs_.resize(static_cast<std::size_t>(offset));
  for (int i = 0; i < n; ++i) {
    const std::int32_t k = acc_[static_cast<std::size_t>(blob_of_[static_cast<std::size_t>(i)])].keep;
    if (k >= 0) sorted_runs_[static_cast<std::size_t>(cursor_[static_cast<std::size_t>(k)]++)] = runs_[static_cast<std::size_t>(i)];
  }
}

void Segmenter::open_classes() {
  opened_.create(height_, width_, CV_8UC1);
  eroded_.create(height_, width_, CV_8UC1);
  const int w = width_, h = height_;
  // Erosion: AND over the 3×3 neighbourhood (pixels outside the image ignored).
  // Horizontal pass into opened_ (as scratch), vertical pass into eroded_.
  auto horizontal = [w](const std::uint8_t* src, std::uint8_t* dst, bool is_and) {
    if (w == 1) {
      dst[0] = src[0];
      return;
    }
    if (is_and) {
      dst[0] = src[0] & src[1];
      for (int x = 1; x < w - 1; ++x) dst[x] = src[x - 1] & src[x] & src[x + 1];
      dst[w - 1] = src[w - 2] & src[w - 1];
    } else {
      dst[0] = src[0] | src[1];
      for (int x = 1; x < w - 1; ++x) dst[x] = src[x - 1] | src[x] | src[x + 1];
      dst[w - 1] = src[w - 2] | src[w - 1];
    }
  };
  auto vertical = [&](const cv::Mat& src, cv::Mat& dst, bool is_and) {
    for (int y = 0; y < h; ++y) {
      const std::uint8_t* a = src.ptr<std::uint8_t>(y > 0 ? y - 1 : y);
      const std::uint8_t* b = src.ptr<std::uint8_t>(y);
      const std::uint8_t* c = src.ptr<std::uint8_t>(y < h - 1 ? y + 1 : y);
      std::uint8_t* d = dst.ptr<std::uint8_t>(y);
      if (is_and)
        for (int x = 0; x < w; ++x) d[x] = a[x] & b[x] & c[x];
      else
        for (int x = 0; x < w; ++x) d[x] = a[x] | b[x] | c[x];
    }
  };
  for (int y = 0; y < h; ++y) horizontal(classes_.ptr<std::uint8_t>(y), opened_.ptr<std::uint8_t>(y), true);
  vertical(opened_, eroded_, true);
  for (int y = 0; y < h; ++y) horizontal(eroded_.ptr<std::uint8_t>(y), opened_.ptr<std::uint8_t>(y), false);
  vertical(opened_, eroded_, false);  // eroded_ now holds the dilation
  // The opening of each class lies inside that class: AND with the original
  // keeps one class bit per pixel.
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* c = classes_.ptr<std::uint8_t>(y);
    const std::uint8_t* d = eroded_.ptr<std::uint8_t>(y);
    std::uint8_t* o = opened_.ptr<std::uint8_t>(y);
    for (int x = 0; x < w; ++x) o[x] = c[x] & d[x];
  }
}

void Segmenter::label(const SegmentOptions& options) {
  runs_.clear();
  parent_.clear();
  prev_begin_ = prev_end_ = 0;
  options_open_ = options.open3x3;
  drop_isolated_ = options.min_area >= 2;
  if (options.open3x3) open_classes();
  const cv::Mat& image = options.open3x3 ? opened_ : classes_;
  for (int y = 0; y < height_; ++y)
    add_row_runs(image.ptr<std::uint8_t>(y), y, y > 0 ? image.ptr<std::uint8_t>(y - 1) : nullptr,
                 y + 1 < height_ ? image.ptr<std::uint8_t>(y + 1) : nullptr);
  finish(options);
}

void Segmenter::process(const cv::Mat& bgr, const ColourLut& lut, const SegmentOptions& options) {
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("Segmenter::process: expected a CV_8UC3 BGR image");
  if (bgr.cols != width_ || bgr.rows != height_) reserve(bgr.cols, bgr.rows);
  if (options.open3x3) {
    lut.classify_image(bgr, classes_);
    label(options);
    return;
  }
  // Fused pass: classify a row, then cut the row above it into runs (now that
  // its neighbours below are known) and join them with the runs of the row
  // above that.
  runs_.clear();
  parent_.clear();
  prev_begin_ = prev_end_ = 0;
  options_open_ = false;
  drop_isolated_ = options.min_area >= 2;
  bool above_any = false, pending_any = false;
  auto cut = [&](int y, const std::uint8_t* below) {
    const std::uint8_t* row = classes_.ptr<std::uint8_t>(y);
    if (pending_any) add_row_runs(row, y, above_any && y > 0 ? classes_.ptr<std::uint8_t>(y - 1) : nullptr, below);
    else prev_begin_ = prev_end_ = static_cast<int>(runs_.size());  // an empty row joins nothing
  };
  for (int y = 0; y < height_; ++y) {
    std::uint8_t* row = classes_.ptr<std::uint8_t>(y);
    const bool any = lut.classify_row(bgr.ptr<std::uint8_t>(y), row, width_);
    if (y > 0) {
      cut(y - 1, any ? row : nullptr);
      above_any = pending_any;
    }
    pending_any = any;
  }
  if (height_ > 0) cut(height_ - 1, nullptr);
  finish(options);
}

void Segmenter::process_classes(const cv::Mat& classes, const SegmentOptions& options) {
  if (classes.type() != CV_8UC1) throw std::invalid_argument("Segmenter::process_classes: expected CV_8UC1");
  if (classes.cols != width_ || classes.rows != height_) reserve(classes.cols, classes.rows);
  classes.copyTo(classes_);
  label(options);
}

}  // namespace robocop::vision
