// A colour model compiled into a lookup table for the per-pixel hot path.
//
// The table has one byte (a one-hot class bit or 0) per cell of BGR quantised
// to 6 bits a channel (2^18 cells, 256 KiB). Each cell holds
// classify_reference() evaluated at the cell's representative colour, through
// the camera's response
// (each channel v -> (v & ~3) | 2), so lookup(b,g,r) equals
// classify_reference(rep(b), rep(g), rep(r)) exactly; tests check every one of
// the 2^24 colours against that and measure how often it differs from the
// unquantised model.
//
// classify_row() is the vectorised pass (AVX2 when the CPU has it: a block of
// 32 pixels whose bytes are all below dark_below() is written as 0 without
// lookups; the rest go through 8-wide gathers — a finer skip, per group of 8,
// mispredicts on a noisy dim floor and costs more than the gathers it saves);
// classify_row_scalar() is the plain loop it is tested against. Neither
// allocates.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/colour_model.h"

namespace robocop::vision {

class ColourLut {
public:
  static constexpr int kBits = 6;
  static constexpr int kCells = 1 << (3 * kBits);

  ColourLut() = default;
  explicit ColourLut(const ColourSet& set, const Response& response = kLinearResponse) { build(set, response); }

  // Each cell: classify_reference(set, rep(b), rep(g), rep(r), response) — the
  // camera's response undone inside the table, so it costs nothing per pixel.
  void build(const ColourSet& set, const Response& response = kLinearResponse);

  static constexpr int index(int b, int g, int r) {
    return ((b >> 2) << 12) | ((g >> 2) << 6) | (r >> 2);
  }
  static constexpr int representative(int v) { return (v & ~3) | 2; }

  std::uint8_t lookup(int b, int g, int r) const { return table_[static_cast<std::size_t>(index(b, g, r))]; }

  // Classifies n packed BGR pixels into n class bytes; returns whether any
  // pixel got a class (so callers can skip empty rows).
  bool classify_row(const std::uint8_t* bgr, std::uint8_t* out, int n) const;
  bool classify_row_scalar(const std::uint8_t* bgr, std::uint8_t* out, int n) const;

  // Whole image (CV_8UC3) into `out` (CV_8UC1, reallocated only on size change).
  void classify_image(const cv::Mat& bgr, cv::Mat& out) const;

  // Every pixel whose B, G and R are all below this is class 0.
  int dark_below() const { return dark_below_; }
  bool empty() const { return table_.empty(); }

private:
  std::vector<std::uint8_t> table_;  // kCells entries + 4 bytes of padding for gathers
  int dark_below_ = 0;
  bool avx2_ = false;
};

}  // namespace robocop::vision
