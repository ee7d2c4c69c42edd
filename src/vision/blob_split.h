// Where to cut a blob that may be several same-coloured cylinders merged in
// view (side by side, or one partly hidden behind a nearer one).
//
// Columns are upright columns (camera_model.h): a tilted camera sees verticals
// lean, so the pixels are binned by the vertical they lie on, measured along
// the blob's bottom row; a cylinder's sides and the occlusion boundary between
// two cylinders then fall between bins. From the blob's column profiles (first
// and last row in each upright column):
//  1. cut where the bottom (floor contact) or the uncut top steps between
//     neighbouring columns by more than 2 px or 2 % of the blob's height — of
//     two cylinders at different distances the nearer reaches both higher and
//     lower; a top bordering clipped pixels, a near cylinder's middle washed
//     out by the headlight, is no silhouette and does not cut — or where the
//     brightness steps along most of the rows (an occlusion edge, the
//     tutorial's edge test across columns only); and, firmly, where the top
//     rises and the bottom drops together between two flat stretches by more
//     than a cylinder's own rim and foot arcs curve at that distance, however
//     few rows (a pair at nearly one distance);
//  2. join neighbouring parts again when they stand at the same distance
//     (TargetOptions::same_distance_tol) and together fit one cylinder there,
//     unless the cut between them is firm: a step in one cylinder's outline is
//     not a boundary;
//  3. cut a part wider than a cylinder (by split_width_tol, + 2 px) at the
//     deepest notch between two foot arcs or, with none, peel the nearest
//     cylinder off at its own width: nothing of its colour stands in front of
//     it, so it shows whole, in the window where the blob reaches both its
//     lowest foot and its highest top; repeat while parts stay too wide.
// The result is the sorted cuts in upright columns counted from the blob's
// leftmost one, starting with 0 and ending with the blob's upright width (two
// entries: no cut); column(cut, row) is the first pixel column at that row
// right of a cut. Allocation-free after reserve() for frames up to that size;
// the span is valid until the next cut().
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/blob_split_stages.h"
#include "vision/blobs.h"
#include "vision/camera_model.h"
#include "vision/targets.h"

namespace robocop::vision {

class BlobSplitter {
public:
  void reserve(int width_px, int height_px);
  // The camera's raw level -> linear level table (256 entries), which the
  // occlusion-edge steps are judged on; none: the levels are linear.
  void set_linear_levels(const std::array<std::uint8_t, 256>& table) {
    linear_ = table;
    linearise_ = true;
  }
  std::span<const std::size_t> cut(const cv::Mat& bgr, const Blob& blob, std::span<const Run> runs,
                                   const CameraModel& camera, const TargetOptions& options);
  // First pixel column of row `row` (within the last cut blob) at or right of
  // cut `at`: the blob's first column for 0, one past its last for the last cut.
  int column(std::size_t at, int row) const;
  // Whether part `part` (between cuts part and part + 1) of the last cut blob
  // stands behind a neighbouring part: one that reaches at least `margin`
  // rows both lower and higher. The neighbours are the nearest two columns or
  // more on either side (a cut may leave a one-column part between).
  bool behind_neighbour(std::size_t part, int margin) const;
  // The last cut blob's column profiles.
  const ColumnProfiles& profiles() const { return profile_; }

private:
  std::array<std::uint8_t, 256> linear_{};  // a copy: the splitter may move with its owner
  bool linearise_ = false;
  // The blob's row scales and its upright columns' origin and count.
  void bin_columns(const Blob& b, std::span<const Run> runs, const CameraModel& camera);
  // Bins a run covers: those whose centre its upright span holds (at least one).
  std::pair<std::size_t, std::size_t> bins_of(const Run& r) const;
  // The first and last row of the blob in each upright column.
  void build_profiles(std::span<const Run> runs);
  // Marks the columns whose top borders a clipped pixel.
  void mark_clipped_tops(const cv::Mat& bgr);
  // Brightness steps along the voting rows, counted per upright column.
  void count_edge_votes(const cv::Mat& bgr, std::span<const Run> runs, const EdgeBand& band,
                        const TargetOptions& options);
  // Step 1's cuts, sorted and unique, from 0 to the profile's width.
  void find_cuts(const cv::Mat& bgr, std::span<const Run> runs, const CameraModel& camera,
                 const TargetOptions& options);
  double upright(double x, int row) const;

  double cx_ = 0.0;                  // principal column
  double ref_row_ = 0.0;             // the blob's bottom row's centre, where upright columns are measured
  double vanishing_ = 0.0;           // the verticals' vanishing row
  int blob_x0_ = 0, blob_x1_ = 0, blob_y_ = 0;
  std::vector<double> row_scale_;    // lean_scale() of each blob row to its bottom row
  std::vector<double> row_inverse_;  // and its reciprocal
  ColumnProfiles profile_;
  std::vector<std::size_t> cuts_;
  std::vector<std::size_t> firm_cuts_;  // two-sided steps (sorted): never joined again
  std::vector<int> edge_votes_;
  SplitScratch scratch_;
};

}  // namespace robocop::vision
