// Targets: which criminal/hostage blobs are upright cylinders, and where they are.
//
// The tutorial finds a rectangle, then looks at its colour; here the colour
// comes first (blobs of the Criminal and Hostage classes) and each blob must
// then pass the shape filter:
//  * ShapeFilter::Any — every blob of at least `min_area` pixels is a target
//    (the tutorial's plain colour blobs, `--shape any`).
//  * ShapeFilter::Cylinder — the blob's outline must be a rectangle
//    (shapes.h) or, with its top and bottom in view, a pentagon as full as a
//    rectangle (a cylinder with one corner cut off by the headlight's edge or
//    an occluder); and it must be the size a 0.25 m × 0.10 m cylinder standing
//    on the floor would be: the distance implied by its bottom row (the floor
//    contact, camera_model.h) and the distance implied by its height in rows
//    must agree within `distance_tol`, and its width must not exceed the
//    expected width by more than `width_tol` (narrower is allowed: a target may
//    be partly hidden). Edges cut by the image border are not used as
//    evidence, but a blob cut by the top is still no taller than a cylinder
//    at its floor distance. Flat wall patches (wrong height for their floor
//    row), the red light (small, high) and slivers fail. Blobs cut by the side, narrower
//    than narrow_px, or narrower than strip_width_frac of a cylinder at their
//    distance skip the angle test (their corners mean little) and need only
//    narrow_solidity.
// A blob shorter than a cylinder at its floor distance whose top fades into
// darkness (BlobSurroundings) has lost its top, not its floor contact: it
// takes the floor distance and needs cut_min_height_frac of the height there.
// A blob whose foot is hidden behind something nearer (BlobSurroundings::
// foot_hidden: below it, down to where a cylinder with its top would stand,
// lies no floor and nothing of its colour) and whose floor and height
// distances therefore disagree takes its distance from its top row
// (DistanceSource::Top) when the distance its width gives agrees within
// hidden_foot_tol, and needs hidden_foot_min_height_frac of the height there.
// Distance: from the 0.25 m height when the whole height is seen, else from
// the floor contact, else from the width, else (cut at top and bottom, too
// near for either) the floor distance of the bottom row as an upper bound;
// reported to the cylinder's axis, horizontally along the camera's heading
// (the axis's forward depth: off to the side, range × cos(bearing)). Confidence in
// [0, 1]: how well the blob fits (solidity, right angles, agreement of the two
// distances); 1 for Any.
// Targets are numbered 1, 2, … from left to right, as the tutorial numbers
// its rectangles.
#pragma once

#include <vector>

#include "vision/blobs.h"
#include "vision/camera_model.h"
#include "vision/highlight_join.h"
#include "vision/shapes.h"

namespace robocop::vision {

enum class ShapeFilter { Cylinder, Any };
const char* shape_filter_name(ShapeFilter f);

// Bound: cut at both the top and the bottom, the target is nearer than the
// floor seen at the image's bottom row; distance_m is that upper bound.
// Top: the foot hidden behind something nearer, from the top row (checked
// against the width). New sources go last: vision-eval prints the number.
enum class DistanceSource { Height, Floor, Width, Bound, None, Top };
// "height", "floor", "width", "bound", "none", "top".
const char* distance_source_name(DistanceSource s);

struct TargetOptions {
  ShapeFilter filter = ShapeFilter::Cylinder;
  int min_area = 60;          // [px] (at 640×480; scale with the frame)
  double distance_tol = 0.30; // allowed |ln(d_height / d_floor)| is ln(1 + this)
  double width_tol = 0.25;    // width may exceed the expected one by this fraction (+ size_slack_px)
  double min_width_frac = 0.06; // and must reach this fraction of it (rejects slivers)…
  double part_min_width_frac = 0.15;  // …a split part (Perception) this fraction…
  double hidden_min_width_frac = 0.04;  // …and one behind its neighbour (BlobSurroundings) this
  int behind_rows = 2;                  // a neighbour reaching this much lower and higher hides a part
  int narrow_px = 20;           // narrower blobs (and side-cut ones) skip the angle test…
  double strip_width_frac = 0.5;  // …and so do strips narrower than this fraction of a cylinder there…
  double narrow_solidity = 0.55;  // …and need only this solidity;
  double part_narrow_solidity = 0.75;  // a narrow split part (Perception) this much: its cut sides are
                                       // the splitter's, not silhouettes, and a strip cut from a wide flat
                                       // patch has nothing else to show it is not a cylinder
  double floor_contrast = 0.50;  // Perception's floor test (perception.h)
  bool object_colour = true;     // a target's mean colour must be of its class (object_colour.h)
  double size_slack_px = 2.0;    // [px] added to every expected width and height a blob or part must not
                                 // exceed: the pixel grid rounds each of its two edges by up to 1 px
  // Merged-blob cuts (blob_split.h):
  double edge_step_frac = 0.15;  // occlusion edge: step > this × brightness + edge_step_levels…
  int edge_step_levels = 6;      // [8-bit levels] a floor for dim pixels, where the fraction alone lets noise vote…
  double edge_rows_frac = 0.5;   // …on at least this fraction of the rows
  double same_distance_tol = 0.06;  // neighbouring parts within this |ln(d1/d2)| that fit one cylinder are joined
  double split_width_tol = 0.0;     // a part wider than a cylinder by this (+ size_slack_px) is cut at a
                                    // notch or peeled
  double cut_min_height_frac = 0.15;  // side-cut: height ≥ this × expected at its floor distance
  // Top in the dark (Perception): the mean brightest channel of the blob's top
  // dark_top_rows rows below dark_top_fade × the colours' min_value, and on
  // the row dark_top_above_rows above its top, at least dark_top_above_frac
  // of its columns below dark_top_above × min_value (as dim as the top or
  // dimmer: no lit background for a silhouette).
  double dark_top_fade = 2.5;
  double dark_top_above = 2.0;
  int dark_top_rows = 3;              // [rows] a mean over a few rows, all of them the top's own
  int dark_top_above_rows = 2;        // [rows] skipping the row right above, which may hold the top's dim edge
  double dark_top_above_frac = 0.75;  // [of the blob's columns] most, not all: a few lit pixels are no lit background
  // Hidden foot (BlobSurroundings::foot_hidden, measured by Perception):
  bool hidden_foot = true;        // false: a blob whose distances disagree is rejected, whatever lies below it
  double hidden_foot_tol = 0.15;  // allowed |ln(d_top / d_width)| is ln(1 + this): the width of a 20 px cylinder
                                  // is known to a pixel (5 %), its top row to one (< 2 %); three pixels' worth
  double hidden_foot_min_height_frac = 0.3;  // [of the height at its top's distance] a shorter blob is too little of
                                             // a cylinder to trust its top (the task: 30-60 % hidden)
  double hidden_foot_min_frac = 0.1;   // [of that height] hidden rows below the blob for the foot to count as hidden:
                                       // fewer are the foot arc and the blurred edge
  int hidden_foot_below_rows = 2;      // [rows] the occluder reaches this far below the foot row the top gives: it
                                       // stands nearer, not on the foot's own floor line (a wall below a patch)
  double hidden_foot_occluded_frac = 0.9;  // of the pixels checked below, at least this many are no floor and not
                                           // the blob's colour (a few noise or edge pixels may be)
  HighlightOptions highlight;  // joining a glossy cylinder split by its highlight (highlight_join.h)
  ShapeOptions shape;
};

struct Target {
  ColourClass kind = ColourClass::Criminal;  // Criminal or Hostage
  int number = 0;                // 1-based, left to right
  int x = 0, y = 0, w = 0, h = 0;  // bounding box [px]
  double cx = 0.0, cy = 0.0;     // centroid [px]
  int area = 0;                  // [px]
  double confidence = 0.0;       // 0..1
  double distance_m = 0.0;       // camera to cylinder axis, horizontal, along the heading [m]; 0 if unknown
  DistanceSource distance_source = DistanceSource::None;
  double bearing_rad = 0.0;      // of the centroid, + = left
  int blob = -1;                 // index into Segmenter::blobs()
  int runs_first = -1, runs_count = 0;  // a split part's own runs (Perception::runs_of); -1: the whole blob
  Shape shape;
  const char* rejected = nullptr;  // why evaluate_target() said no (static string)
};

// What the frame around a blob shows that its outline does not (Perception
// measures it): its top fades into darkness — the blob's own top rows are dim
// and what lies above them is as dim — so the top seen may be where the light
// ends rather than the cylinder's.
struct BlobSurroundings {
  bool top_in_dark = false;
  // A split part whose neighbouring part reaches both lower and higher (by
  // TargetOptions::behind_rows): a cylinder behind a nearer one, of which
  // only a strip shows. With its height and floor distances agreeing it needs
  // only hidden_min_width_frac of a cylinder's width.
  bool behind_neighbour = false;
  // Its foot is hidden behind something nearer: in its middle columns, from
  // just below its bottom down to hidden_foot_below_rows past the row where
  // a cylinder whose top is its top would stand, lies neither the dark floor
  // nor its own colour (hidden_foot_occluded_frac of the pixels), and that
  // foot row lies hidden_foot_min_frac of the height below its bottom.
  bool foot_hidden = false;
};

// A blob's box and centroid as the ideal pinhole of the camera model sees
// them (the centroid in the blob's convention: pixel x's centre at x + 0.5).
// box_of() is the blob's own (an image without lens distortion, or one
// undistorted already); Perception's LensCorrection::Points undistorts the
// box's extreme points instead (perception.h).
struct MeasuredBox {
  double x = 0.0, y = 0.0, w = 0.0, h = 0.0;
  double cx = 0.0, cy = 0.0;
};
MeasuredBox box_of(const Blob& blob);

// Decides whether one blob is a target; fills `out` and returns true if so.
// Distances, bearing and the size tests come from `box` (box_of(blob) when
// null); the borders cutting the blob, its outline and the box reported in
// `out` are the blob's own.
bool evaluate_target(const Blob& blob, const Shape& shape, const CameraModel& camera,
                     const TargetOptions& options, Target& out, const BlobSurroundings& around = {},
                     const MeasuredBox* box = nullptr);

}  // namespace robocop::vision
