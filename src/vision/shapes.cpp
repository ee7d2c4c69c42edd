#include "vision/shapes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace robocop::vision {

namespace {

constexpr double kRightAngleDeg = 90.0;  // [deg] a rectangle's corners

double cross(const PointF& o, const PointF& a, const PointF& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

double triangle_area(const PointF& a, const PointF& b, const PointF& c) { return std::abs(cross(a, b, c)) / 2.0; }

}  // namespace

double polygon_area(std::span<const PointF> p) {
  double s = 0.0;
  for (std::size_t i = 0, n = p.size(); i < n; ++i) {
    const PointF& a = p[i];
    const PointF& b = p[(i + 1) % n];
    s += a.x * b.y - b.x * a.y;
  }
  return std::abs(s) / 2.0;
}

void ShapeAnalyser::reserve(int max_height) {
  const auto rows = static_cast<std::size_t>(std::max(max_height, 1));
  left_.reserve(rows);
  right_.reserve(rows);
  pts_.reserve(2 * rows + 2);
  hull_.reserve(2 * rows + 4);
  poly_.reserve(2 * rows + 4);
}

void ShapeAnalyser::row_extremes(const Blob& blob, std::span<const Run> runs) {
  const auto rows = static_cast<std::size_t>(blob.h);
  left_.assign(rows, blob.x + blob.w);
  right_.assign(rows, blob.x);
  for (const Run& r : runs) {
    const auto k = static_cast<std::size_t>(r.y - blob.y);
    left_[k] = std::min(left_[k], r.x0);
    right_[k] = std::max(right_[k], r.x1);
  }
}

void ShapeAnalyser::lattice_points(const Blob& blob) {
  // Points on the pixel-edge lattice, sorted by (y, x): at each row boundary
  // yy the extreme pixel edges of the rows above and below it.
  const std::size_t rows = left_.size();
  pts_.clear();
  for (std::size_t yy = 0; yy <= rows; ++yy) {
    int lo = blob.x + blob.w + 1, hi = blob.x - 1;
    if (yy > 0) {
      lo = std::min(lo, left_[yy - 1]);
      hi = std::max(hi, right_[yy - 1]);
    }
    if (yy < rows) {
      lo = std::min(lo, left_[yy]);
      hi = std::max(hi, right_[yy]);
    }
    const double y = blob.y + static_cast<double>(yy);
    pts_.push_back({static_cast<double>(lo), y});
    pts_.push_back({static_cast<double>(hi), y});
  }
}

void ShapeAnalyser::convex_hull() {
  // Andrew's monotone chain with y as the major key.
  hull_.clear();
  for (const auto& p : pts_) {
    while (hull_.size() >= 2 && cross(hull_[hull_.size() - 2], hull_.back(), p) <= 0) hull_.pop_back();
    hull_.push_back(p);
  }
  const std::size_t lower = hull_.size() + 1;
  for (std::size_t i = pts_.size() - 1; i-- > 0;) {
    const auto& p = pts_[i];
    while (hull_.size() >= lower && cross(hull_[hull_.size() - 2], hull_.back(), p) <= 0) hull_.pop_back();
    hull_.push_back(p);
  }
  hull_.pop_back();
}

void ShapeAnalyser::simplify(double budget) {
  // Visvalingam: drop the vertex whose removal adds the least area while that
  // stays within the budget.
  poly_.assign(hull_.begin(), hull_.end());
  while (poly_.size() > 3) {
    const std::size_t n = poly_.size();
    std::size_t best = 0;
    double best_cost = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < n; ++i) {
      const double c = triangle_area(poly_[(i + n - 1) % n], poly_[i], poly_[(i + 1) % n]);
      if (c < best_cost) {
        best_cost = c;
        best = i;
      }
    }
    if (best_cost > budget) break;
    poly_.erase(poly_.begin() + static_cast<std::ptrdiff_t>(best));
  }
}

double ShapeAnalyser::filled_area() const {
  // Each row filled between its extreme pixels: holes inside (clipped
  // highlights, noise) do not matter, notches at the outline do.
  double filled = 0.0;
  for (std::size_t k = 0; k < left_.size(); ++k)
    if (right_[k] > left_[k]) filled += right_[k] - left_[k];
  return filled;
}

void ShapeAnalyser::judge_quad(const ShapeOptions& options, Shape& shape) const {
  double worst = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const PointF& a = poly_[(i + 3) % 4];
    const PointF& b = poly_[i];
    const PointF& c = poly_[(i + 1) % 4];
    const double ux = a.x - b.x, uy = a.y - b.y, vx = c.x - b.x, vy = c.y - b.y;
    const double ang = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180.0 / std::numbers::pi;
    worst = std::max(worst, std::abs(ang - kRightAngleDeg));
    shape.quad[i] = b;
  }
  shape.max_angle_error_deg = worst;
  shape.rectangle = worst <= options.angle_tol_deg && shape.solidity >= options.min_solidity &&
                    shape.solidity <= options.max_solidity;
}

Shape ShapeAnalyser::analyse(const Blob& blob, std::span<const Run> runs, const ShapeOptions& options) {
  Shape shape;
  if (left_.capacity() < static_cast<std::size_t>(blob.h)) reserve(blob.h);
  row_extremes(blob, runs);
  lattice_points(blob);
  convex_hull();
  shape.hull_area = polygon_area(hull_);
  simplify(options.simplify_area * shape.hull_area);
  shape.corners = static_cast<int>(poly_.size());
  const double poly_area = polygon_area(poly_);
  shape.filled_area = filled_area();
  shape.solidity = poly_area > 0.0 ? shape.filled_area / poly_area : 0.0;
  if (shape.corners == 4) judge_quad(options, shape);
  return shape;
}

}  // namespace robocop::vision
