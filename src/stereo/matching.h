// Which target in the right image is which in the left: targets of a
// rectified pair (rectified_rig.h), matched one-to-one.
//
// A left and a right target may be one cylinder only if all hold:
//  * the same class (criminal, hostage);
//  * the epipolar constraint: after rectification a point's rows agree, so
//    the boxes' top, bottom and centroid rows each differ by at most
//    row_tol_px + row_tol_frac × the box's height (boxes cut by the image's
//    top or bottom compare only the rows they show);
//  * a disparity (left centroid column − right's; when a box is cut by the
//    image's left or right border, that of the edges neither box has cut) in
//    (0, b·f / min_range_m]: zero or negative is at infinity or behind the
//    cameras;
//  * the sizes agree: heights within a ratio of 1 + size_tol (widths are not
//    compared: a side cut by the image border or an occluder narrows one);
//  * when the left target has a known-height distance (Target::distance_m),
//    the range the disparity gives agrees with it within a ratio of
//    1 + mono_tol: a cylinder seen by the left camera only is not matched to
//    a neighbour of its colour on the same rows at another distance.
// Among the pairs that pass, the best agreeing (smallest cost: the row
// difference in tolerances plus |ln| of the height and distance ratios) are
// taken first, each target at most once. A left target left without a
// partner is unmatched (seen by one camera only, or failing a test).
#pragma once

#include <span>
#include <vector>

#include "vision/colour_class.h"

namespace robocop::stereo {

struct MatchOptions {
  double row_tol_px = 3.0;    // [px] rows of one point agree to rectification's error and the pixel grid's rounding
  double row_tol_frac = 0.06; // of the box's height: a blob's top and bottom rows move with its segmentation
  double min_range_m = 0.15;  // [m] nearer than this the robot has run into it: the largest disparity searched
  double size_tol = 0.30;     // heights within a ratio of 1.3: partial occlusion and segmentation, not distance
  double mono_tol = 0.45;     // range vs known-height distance within 1.45: a target's height and floor
                              // distances may disagree by 30 % (TargetOptions::distance_tol) and the
                              // distance is one of them; a neighbour on the same rows is far more off
};

// A target of one rectified image.
struct RectifiedTarget {
  vision::ColourClass kind = vision::ColourClass::Criminal;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // box [px], continuous edges
  double cx = 0, cy = 0;                  // centroid [px]
  bool cut_top = false, cut_bottom = false;  // by the image's border
  bool cut_left = false, cut_right = false;
  double mono_distance_m = 0.0;           // forward to the axis by its known height; 0: none
};

struct Match {
  int left = -1, right = -1;
  double disparity_px = 0.0;  // of the centroids, or of the uncut edges
};

// One-to-one matches, sorted by left index. `baseline_focal_px_m`: b·f of the
// rectified rig (range = b·f / disparity).
std::vector<Match> match_targets(std::span<const RectifiedTarget> left, std::span<const RectifiedTarget> right,
                                 double baseline_focal_px_m, const MatchOptions& options);

}  // namespace robocop::stereo
