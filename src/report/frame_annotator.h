// One camera frame as a person should see it: what the robot's vision found
// and what its brain made of it, for the recorded video, the report's
// thumbnails and the live view.
//
// annotate_frame() returns a new image (the input is not changed): the frame,
// enlarged by a whole factor until it is at least kAnnotateMinWidth_px wide
// (a 320x240 frame is shown at 640x480, where labels are readable); the
// pixels vision took for the line tinted cyan; each target boxed, with a
// cross on its centroid and a label with its number, kind and distance on a
// dark ground, moved down where it would cover another (criminals red,
// hostages green, as vision's overlays); the gun's line of fire (the image's centre column:
// the gun is fixed along the heading) as a dashed yellow line, and the aim
// point — that column at the engaged criminal's centre row — as a yellow
// crosshair; and below the frame a panel with the mission state, a gauge of
// the line follower's lateral error, the number of criminals and hostages in
// view, and a status text (the simulator's time and score, or a real robot's
// frame rate). Only plain values go in, so a real robot's loop and the
// simulator draw the same picture.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/targets.h"

namespace robocop::report {

inline constexpr int kAnnotateMinWidth_px = 640;  // labels at the 0.45 font stay readable from here up
inline constexpr int kAnnotatePanel_px = 64;      // two lines of text and the line gauge under the frame

struct FrameOverlay {
  std::vector<vision::Target> targets;  // in the frame's pixels, with distance_m (0: unranged)
  int aimed = -1;                       // index into targets of the engaged criminal, or -1
  cv::Mat line_mask;                    // CV_8UC1 of the frame's size, 255 = line; empty: none
  bool has_line_error = false;          // the follower steered: line_error is meaningful
  bool line_seen = false;
  double line_error = 0.0;              // the follower's lateral error, in line_error_unit
  double line_full_scale = 1.0;         // the gauge's end, in the same unit
  std::string line_error_unit;
  std::string state;                    // the mission's state ("follow", "aim", ...)
  std::string status;                   // right of the panel: "t 12.3 s  score 240" or "29.8 fps"
};

// The annotated picture, kAnnotatePanel_px taller than the enlarged frame.
cv::Mat annotate_frame(const cv::Mat& bgr, const FrameOverlay& overlay);

// The enlargement annotate_frame() uses for a frame `width_px` wide (1, 2, ...).
int annotate_scale(int width_px);

}  // namespace robocop::report
