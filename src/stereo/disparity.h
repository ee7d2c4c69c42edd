// Sub-pixel disparity of one matched target by block matching within its box.
//
// The left target's rectified box, widened by edge_margin_px on each side so
// that both silhouette edges against the background are in it, is compared
// with the right rectified image shifted by each whole disparity s in
// [d0 − search, d0 + search] (d0 the centroids' disparity, search =
// max(search_min_px, search_frac · d0)): the cost is the mean absolute
// difference of levels (every channel) over the columns both images have (a box cut by
// an image's border compares what it shows). The minimum is refined to a
// fraction of a pixel by the equiangular fit through it and its two
// neighbours (a mean absolute difference is V-shaped about its minimum: a
// parabola there pulls the result towards whole pixels). No minimum inside the range, or a minimum costlier than
// max_cost_levels (the two boxes do not show the same thing: an occluder in
// one view), is no disparity.
// At most max_rows rows are compared (StereoRanger takes them centred on the
// point it triangulates; a taller patch is sampled every few rows).
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace robocop::stereo {

struct DisparityOptions {
  int edge_margin_px = 2;        // [px] background on each side of the box: both edges take part
  int search_min_px = 3;         // [px] the centroids' disparity is off by a pixel or two (segmentation)…
  double search_frac = 0.15;     // …or by this fraction of it (a side cut by an occluder)
  double max_cost_levels = 24.0; // [8-bit levels] mean |difference| per channel at the best shift: noise and shading
                                 // differ by a few levels between the eyes, another object by tens
  int max_rows = 48;             // rows compared at most: enough to average the noise of 8-bit frames, few
                                 // enough that the disparity changes little over them (StereoRanger)
};

struct DisparityResult {
  bool found = false;
  const char* why = "";      // when not found (static string)
  double disparity_px = 0.0;
  double cost_levels = 0.0;  // at the best whole shift
};

class DisparityRefiner {
public:
  explicit DisparityRefiner(const DisparityOptions& options = {}) : options_(options) {}

  // `left` (8-bit, any channels) is the left rectified patch whose column 0 is rectified
  // column left_x; `right` the right rectified strip over the same rows whose
  // column 0 is right_x. Tries every shift in [s_lo, s_hi]; not found when
  // the minimum is at either end or costs more than max_cost_levels.
  DisparityResult refine(const cv::Mat& left, int left_x, const cv::Mat& right, int right_x, int s_lo,
                                        int s_hi);
  const DisparityOptions& options() const { return options_; }

private:
  // Mean |difference| at shift s over the rows sampled; infinity when the
  // images share fewer than half the patch's columns there.
  double cost(const cv::Mat& left, const cv::Mat& right, int offset, int row_step) const;

  DisparityOptions options_;
  std::vector<double> costs_;
};

}  // namespace robocop::stereo
