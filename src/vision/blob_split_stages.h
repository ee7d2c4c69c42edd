// The stages of BlobSplitter::cut (blob_split.h), each a function of a blob's
// column profiles: its first and last row in each upright column. They find
// the step cuts, the firm two-sided cuts and the occlusion-edge cuts (step 1),
// join parts that are one cylinder (step 2) and cut parts wider than one at a
// notch or by peeling off the nearest cylinder (step 3).
//
// Cuts are upright column indices counted from the profile's first column.
// The functions are pure but for the vectors they are given to fill (scratch
// vectors keep their capacity, so with reserved ones nothing allocates), and
// take the camera only for its geometry (camera_model.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "vision/camera_model.h"
#include "vision/targets.h"

namespace robocop::vision {

// Highest top row and lowest bottom row over a range of upright columns.
struct ColumnExtent {
  int top, bottom;
};

// A blob's column profiles. An empty column has top = y0 + rows and bottom =
// y0 − 1 (bottom < top).
struct ColumnProfiles {
  std::vector<int> top;                   // first blob row of each upright column [row]
  std::vector<int> bottom;                // last blob row of each upright column [row]
  std::vector<std::uint8_t> top_clipped;  // 1: the pixel above the column's top is clipped
  int y0 = 0;                             // the blob's first row [row]
  int rows = 0;                           // the blob's height [rows]
  double origin = 0.0;                    // upright column of bin 0 [px]

  std::size_t width() const { return top.size(); }
  bool filled(std::size_t k) const { return bottom[k] >= top[k]; }  // column k holds pixels
  // Over columns [from, to); {y0 + rows, y0 − 1} when none is filled.
  ColumnExtent extent(std::size_t from, std::size_t to) const;
};

// Scratch of step 3 (sized by BlobSplitter::reserve).
struct SplitScratch {
  std::vector<int> notch_left, notch_right;  // running maxima of the bottom profile
  std::vector<int> nearest_before;           // prefix counts of the nearest cylinder's columns
};

// Rows that vote on occlusion edges: row0, row0 + stride, … below row1.
struct EdgeBand {
  int row0, row1, stride;
};

// Step 1, steps: appends every column k whose bottom, or whose top where
// neither its nor column k − 1's is cut by the image's top or borders clipped
// pixels, differs from column k − 1's by more than `jump_px`.
void find_step_cuts(const ColumnProfiles& p, int jump_px, std::vector<std::size_t>& cuts);
// The step a cut needs in a blob of `rows` rows [px] (2 px or 2 % of them).
int step_jump_px(int rows);

// Step 1, firm cuts: into `firm` (sorted), every column k where three flat
// columns on each side show the top rising and the bottom dropping together
// by more than a cylinder's rim and foot arcs curve at the nearer side's
// floor distance (never joined again by step 2).
void find_firm_cuts(const ColumnProfiles& p, const CameraModel& camera, std::vector<std::size_t>& firm);

// The voting band of a blob's rows: its middle half, every stride-th row of it.
EdgeBand edge_band(int y0, int rows);
// Step 1, occlusion edges: appends every column k (inner columns, k − 1 and k
// sharing 4 voting rows or more) whose votes `votes[k]` (brightness steps
// counted in it), plus half its better neighbour's, reach `rows_frac` of
// their voting rows, is a local maximum and lies 3 columns or more past
// cuts.back() (compared unsigned).
void find_edge_cuts(const ColumnProfiles& p, std::span<const int> votes, const EdgeBand& band, double rows_frac,
                    std::vector<std::size_t>& cuts);

// The floor distance of columns [a, e) from their lowest foot, else (their
// foot cut by the image's bottom) from their highest top [m].
std::optional<double> part_distance(const ColumnProfiles& p, const CameraModel& camera, std::size_t a, std::size_t e);
// The box width of one cylinder whose near surface is `near_m` ahead and
// whose centre is the middle of columns [a, e) [px].
double cylinder_width_px(const ColumnProfiles& p, const CameraModel& camera, double near_m, std::size_t a,
                         std::size_t e);
// Step 2: removes every cut of `cuts` (first and last kept) not in `firm`
// whose two parts stand within same_distance_tol and together are no wider
// than a cylinder there (by width_tol, + size_slack_px).
void join_one_cylinder_parts(const ColumnProfiles& p, const CameraModel& camera, const TargetOptions& options,
                             std::span<const std::size_t> firm, std::vector<std::size_t>& cuts);

// Step 3, notch: the column of [a, e)'s middle three fifths whose bottom lies
// highest, by 2 rows or more, below the lowest bottoms on both its sides;
// 0 when none is (or `search` is false).
std::size_t deepest_notch(const ColumnProfiles& p, std::size_t a, std::size_t e, bool search, SplitScratch& scratch);
// Step 3, peel: the first column of the window of `span` columns in [a, e)
// holding most columns that reach within 3 % of the blob's height (2 rows or
// more) of the part's lowest bottom and, when its top is seen, highest top.
std::size_t nearest_window(const ColumnProfiles& p, std::size_t a, std::size_t e, std::size_t span,
                           SplitScratch& scratch);
// Step 3: while a part is wider than a cylinder at its floor distance (by
// split_width_tol, + size_slack_px), cuts it at its deepest notch or around
// its nearest window (at most 8 rounds).
void split_wide_parts(const ColumnProfiles& p, const CameraModel& camera, const TargetOptions& options,
                      SplitScratch& scratch, std::vector<std::size_t>& cuts);

}  // namespace robocop::vision
