// Glossy highlights: when two blobs of one target colour are one cylinder.
//
// A glossy plastic cylinder lit by the robot's headlight, which sits at the
// camera, shows a bright, desaturated vertical stripe near its middle — a few
// pixels to about two fifths of its width, near-white, possibly clipped at 255
// in one to three channels. Those pixels are of no target colour, so the one
// cylinder comes out as two blobs of its colour side by side at one
// distance. Two such blobs, the left one's pixels ending left of the right
// one's on every row they share, are one cylinder split by a highlight when
//  * their rows agree: tops and bottoms within row_tol_px, or row_tol_frac of
//    the taller one's height (one silhouette, not two at different distances);
//  * on gap_rows_frac of their common rows the gap between them is at most
//    max_gap_frac of a cylinder's width (+ the pixel grid's slack), holds no
//    pixel of the other target colour or the door's (specks of their own
//    colour may lie in a highlight's tinted edge), and its mean colour is brighter
//    (mean of B, G and R) than `brighter` × the dimmer of the two sides
//    (side_px of each one's own pixels next to the gap: the diffuse colour)
//    and either less saturated ((max − min) / max) than max_saturation_ratio × the
//    more saturated side, or the dimmer side's colour with white light added
//    (in linear levels its dimmest channel rose by at least 1/white_step_den of
//    what its brightest did; a broad highlight keeps the paint's tint): a
//    highlight, not the dark floor or wall between two cylinders, and not
//    another target in between;
//  * their union is no wider than one cylinder at their distance (the nearer
//    of the distances its floor contact and its top give; by width_tol +
//    size_slack_px, as any target): two cylinders side by side, even touching,
//    are twice that wide.
// append_joined_runs() then gives the one cylinder's pixels: both blobs'
// runs, each common row's gap filled (the highlight is the cylinder's).
// A highlight whose core is of the blob's colour (tinted, or clipped in one
// channel only) leaves one blob instead, with holes along the core's blended
// edges: thin columns nearly empty, which the splitter (blob_split.h) would
// cut at. append_filled_runs() fills the holes of a blob no wider than one
// cylinder that show a highlight as above (a gap between two runs of a row,
// brighter than the dimmer side and less saturated than the more saturated:
// one side may be the core).
// The functions are pure and allocate nothing but what the output vector
// needs.
#pragma once

#include <array>
#include <cstdint>

#include <optional>
#include <span>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/blobs.h"
#include "vision/camera_model.h"

namespace robocop::vision {

using LinearLevels = std::array<std::uint8_t, 256>;

struct HighlightOptions {
  bool join = true;             // false: every blob is judged on its own (as before highlights were joined)
  double max_gap_frac = 0.50;   // [of a cylinder's width] a Blinn-Phong lobe of exponent 30 keeps 10 % of its peak
                                // to +-23 deg off the normal, 0.39 of the width; on a dark paint even that adds
                                // more than the diffuse colour, and the blended edges a pixel each side (0.30 left
                                // glossy cylinders in two on seed 7: 79 duplicates, 68 at 0.50, the same at 0.60)
  int row_tol_px = 3;           // [px] tops and bottoms agree within this: the pixel grid and noise at each end…
  double row_tol_frac = 0.04;   // …or this fraction of the taller blob's height (the foot arc beside an
                                // off-centre highlight)
  double brighter = 1.2;        // the gap's mean level over the dimmer side's: a highlight is 2-4 times the
                                // diffuse colour, the dark floor a tenth of it
  double max_saturation_ratio = 0.6;  // the gap's saturation over the more saturated side's: near-white is under
                                      // 0.2 of a red's, a pixel blended half with red about 0.5
  double white_step_den = 2.0;  // white added: the dimmest channel rises by at least 1/this of the brightest's
                                // rise (1 for pure white light; paint scaled by more light moves it by the
                                // paint's min/max, a fifth or less for the target paints)
  double gap_rows_frac = 0.8;   // of the common rows at least this many show the highlight: its ends may fade
  int side_px = 2;              // [px] of each side's own pixels next to the gap give its level and saturation
};

// Whether blobs `left` and `right` (one class, `left`'s box starting left of
// `right`'s) are one cylinder split by a highlight (above). `linear`: the
// camera's raw level -> linear level table (none: the levels are linear); the
// gap's colour is judged on linear levels, where a highlight adds white light
// (every channel about equally) to the paint's. `classes` is the
// class image of `bgr` (Segmenter::classes()); width_tol and size_slack_px
// are TargetOptions'.
bool split_by_highlight(const cv::Mat& bgr, const cv::Mat& classes, const Blob& left, std::span<const Run> left_runs,
                        const Blob& right, std::span<const Run> right_runs, const CameraModel& camera,
                        const HighlightOptions& options, double width_tol, double size_slack_px,
                        const LinearLevels* linear = nullptr);

// The widest gap [px] a highlight may leave in a blob (or pair) spanning
// columns [x0, x1) and rows [top, bottom_edge) when that fits one cylinder
// at its distance (the nearer of the floor's and the top's), else nullopt.
std::optional<double> highlight_gap_limit(const CameraModel& camera, int x0, int x1, int top, int bottom_edge,
                                          const HighlightOptions& options, double width_tol, double size_slack_px);

// Appends `runs` (raster order) to `out`, each gap of at most max_gap_px
// between two runs of a row that shows a highlight filled; returns how many
// were.
int append_filled_runs(const cv::Mat& bgr, const cv::Mat& classes, std::span<const Run> runs, double max_gap_px,
                       const HighlightOptions& options, std::vector<Run>& out, const LinearLevels* linear = nullptr);

// Appends to `out` the runs of the two blobs joined, raster order: on every
// row both hold, left's last run and right's first become one run across the
// gap between them.
void append_joined_runs(std::span<const Run> left, std::span<const Run> right, std::vector<Run>& out);

// The blob that `runs` (raster order, one class) make: class, area, box and
// centroid; first_run and run_count are 0 (the runs are not the segmenter's).
Blob blob_of_runs(ColourClass cls, std::span<const Run> runs);

}  // namespace robocop::vision
