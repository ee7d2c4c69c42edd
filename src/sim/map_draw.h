// The top-down map of an arena, optionally with what a run left behind.
//
// draw_map() paints, north up, at `px_per_m` pixels per metre: a header with
// the arena's name, lighting and a legend; the dark room floors with room
// numbers; the walls (grey) and door frames (the door colour, blue) with their
// openings left open; the white line at its true width; criminals (red discs)
// and hostages (green discs) at their true diameter, each labelled with its
// flat index (run_record.h); wall distractors as coloured marks just inside
// their wall (red light: a red dot in a yellow ring); the start pose as a
// yellow arrow; and a footer with a 1 m scale bar and the overlay's caption.
//
// An overlay adds the trajectory (a polyline coloured from blue at the start
// to yellow at the end), every shot from muzzle to where it stopped (hit: solid
// orange; miss: dashed grey), target outcomes (shot: a white X over the disc;
// tackled: a white ring with a bar; a hostage shot or tackled: a thick magenta
// ring as well) and wall collisions (orange crosses).
//
// Geometry is exact to the pixel grid: map_layout() gives the transform and
// the image size, which depends only on the arena's bounding box and the
// scale, so tests and callers can find any world point in the picture. The
// interior of every disc, wall and door frame is painted in its plain colour
// (the kMap* constants); anti-aliasing touches only edges.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/arena.h"
#include "sim/arena_geometry.h"
#include "sim/run_record.h"

namespace robocop::sim {

struct MapOverlay {
  std::vector<Pose> trajectory;
  std::vector<ShotRecord> shots;
  std::vector<TargetState> target_states;  // flat order; may be empty
  std::vector<Vec2> collisions_m;
  std::string caption;                     // e.g. the score; drawn in the footer
};

// Plain colours of the map (BGR).
inline const cv::Scalar kMapOutside{18, 18, 18};
inline const cv::Scalar kMapFloor{48, 44, 40};
inline const cv::Scalar kMapLine{255, 255, 255};
inline const cv::Scalar kMapWall{150, 150, 150};
inline const cv::Scalar kMapDoorFrame{200, 110, 30};
inline const cv::Scalar kMapCriminal{40, 40, 220};
inline const cv::Scalar kMapHostage{60, 190, 60};

struct MapLayout {
  double px_per_m = 250.0;
  double min_x_m = 0.0;   // world x at the left edge of the drawing area
  double max_y_m = 0.0;   // world y at its top edge
  int header_px = 0;      // title and legend band above the drawing area
  int footer_px = 0;      // scale bar and caption band below it
  cv::Size size;          // the whole image

  // Pixel coordinates (sub-pixel) of world point p.
  cv::Point2d to_px(Vec2 p) const {
    return {(p.x - min_x_m) * px_per_m, header_px + (max_y_m - p.y) * px_per_m};
  }
};

inline constexpr double kMapMargin_m = 0.30;  // drawn around the rooms' bounding box
inline constexpr int kMapHeader_px = 64;
inline constexpr int kMapFooter_px = 44;
inline constexpr int kMapMinWidth_px = 720;   // room for the legend
inline constexpr int kMapMaxSide_px = 16384;  // larger pictures are refused, not attempted

// Layout for `arena` at `px_per_m`: the drawing area is the rooms' bounding box
// plus kMapMargin_m on every side; the image is at least kMapMinWidth_px wide
// (extra width goes to the right). Throws std::invalid_argument if px_per_m is
// outside [20, 1000], the arena has no rooms, or the image would be larger
// than kMapMaxSide_px on a side (a valid 8-room arena can span 80 m).
MapLayout map_layout(const Arena& arena, double px_per_m = 250.0);

// The map as a CV_8UC3 BGR image of map_layout(arena, px_per_m).size.
cv::Mat draw_map(const Arena& arena, const MapOverlay* overlay = nullptr, double px_per_m = 250.0);

}  // namespace robocop::sim
