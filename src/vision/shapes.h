// Shape of a blob: its outline as a convex polygon, simplified, and whether it
// is a rectangle — the tutorial's "four lines with near-right angles".
//
// The outline is the convex hull of the blob's pixel squares, built from its
// runs: per row the leftmost and rightmost pixel edges, hulled with Andrew's
// monotone chain (points already sorted by row). The hull is then simplified by
// repeatedly removing the vertex whose removal adds the least area
// (Visvalingam), while that area stays below `simplify_area` × hull area; the
// vertices left are the polygon's corners. A blob is a rectangle when the
// polygon has 4 corners, every interior angle is within `angle_tol_deg` of
// 90°, and the blob, each row filled between its extreme pixels, covers at
// least `min_solidity` of the polygon's area (so notched outlines such as an L
// are not rectangles even though their hull is; holes inside do not count).
// A perfect axis-aligned rectangle of pixels gives a 4-corner hull of exactly
// its area. Allocation-free: the analyser keeps its buffers between calls.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "vision/blobs.h"

namespace robocop::vision {

struct ShapeOptions {
  double simplify_area = 0.11;  // fraction of hull area a removed corner may add
  double angle_tol_deg = 45.0;
  double min_solidity = 0.85;   // row-filled blob area / polygon area…
  double max_solidity = 1.25;   // …and at most this: a disc's 4-corner polygon is a square inside it (π/2)
};

struct PointF {
  double x = 0.0, y = 0.0;
};

struct Shape {
  int corners = 0;            // vertices of the simplified polygon
  bool rectangle = false;
  double solidity = 0.0;      // filled_area / simplified polygon area
  double filled_area = 0.0;   // blob area with each row filled between its extremes [px]
  double max_angle_error_deg = 180.0;  // worst |angle − 90°| (4 corners only)
  double hull_area = 0.0;     // [px²]
  std::array<PointF, 4> quad{};  // the corners when corners == 4
};

class ShapeAnalyser {
public:
  // Sizes the buffers for blobs up to `max_height` rows, after which analyse()
  // never allocates for such blobs.
  void reserve(int max_height);
  Shape analyse(const Blob& blob, std::span<const Run> runs, const ShapeOptions& options);
  // The last analysed blob's hull and simplified polygon (for overlays/tests).
  std::span<const PointF> hull() const { return {hull_.data(), hull_.size()}; }
  std::span<const PointF> polygon() const { return {poly_.data(), poly_.size()}; }

private:
  // Leftmost and rightmost pixel edge of each blob row.
  void row_extremes(const Blob& blob, std::span<const Run> runs);
  // The outline's candidate points on the pixel-edge lattice, sorted by (y, x).
  void lattice_points(const Blob& blob);
  void convex_hull();
  // Removes vertices while one adds at most `budget` [px²].
  void simplify(double budget);
  double filled_area() const;
  // Angles and the rectangle test of a 4-corner polygon.
  void judge_quad(const ShapeOptions& options, Shape& shape) const;

  std::vector<int> left_, right_;
  std::vector<PointF> pts_, hull_, poly_;
};

double polygon_area(std::span<const PointF> poly);

}  // namespace robocop::vision
