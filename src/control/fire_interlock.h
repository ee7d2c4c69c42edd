// The fire interlock: the only path from the mission's wish to fire to the
// trigger. The mission asks; the interlock looks at the newest frame and says
// yes only if every condition holds, and otherwise names the one that failed.
//
// A shot is allowed only when:
//  1. the frame is fresh (captured within `max_frame_age_s`);
//  2. the aimed target is classified criminal, with confidence at least
//     `min_confidence`, and was the aimed criminal in at least
//     `min_confirmations` consecutive frames (no hostage vote in between);
//  3. its distance is within [min_range_m, max_range_m] — close enough that
//     the gun's 3-sigma dispersion cone stays inside the cylinder;
//  4. the gun's axis (the image column of the robot's heading) falls within
//     the central `centre_tolerance` of the criminal's box, which is not cut by
//     the image border;
//  5. no hostage-coloured pixels at all — a blob of at least
//     `hostage_min_area` px, whether or not it passed the cylinder test — lie
//     within `band_factor` criminal box widths — at least a whole cylinder's
//     width at its distance: a criminal partly hidden by a hostage in front
//     shows a sliver (6 px of 20 in one 500-arena sweep), and a band sized on
//     it missed the hostage beside it — of the gun's axis: a hostage in
//     front, beside or touching the criminal blocks the shot — unless the
//     frame proves it stands wholly behind the criminal (below).
//
// Behind is safe because the projectile stops at the first standing cylinder
// (sim/shooter.h) and condition 3 keeps the whole dispersion cone inside the
// criminal: a hostage whose axis is farther along the line of fire than the
// criminal's cannot be reached (the arena generator counts such a shot as
// clear, shot_planning.h). The frame proves it from the silhouettes' rows
// alone: a farther cylinder's top sits lower and its floor contact higher.
// A hostage blob counts as behind only if both its top and its bottom are
// inside the image, the distances they imply agree within
// `silhouette_agreement` (a whole cylinder, not a fragment or a merge), and
// even read `edge_slack_px` nearer on each edge it stands `behind_margin_m`
// beyond the criminal read `edge_slack_px` farther on each edge (the
// criminal's bottom must be inside the image, its top may be cut). And the
// criminal must be whole — its box at least `min_visible_width` of a whole
// cylinder's width at its distance — or the cone may pass beside it.
// A tackle is allowed when 1, 2 hold and no hostage blob lies within the band
// the robot's body sweeps on its way to the criminal.
//
// A verdict names its reason as an InterlockReason; to_string() gives the
// fixed text that `--trace` prints and MissionController::refusals() counts.
#pragma once

#include <span>

#include "vision/blobs.h"
#include "vision/camera_model.h"
#include "vision/targets.h"

namespace robocop::control {

struct InterlockParams {
  double max_frame_age_s = 0.1;
  double min_confidence = 0.3;
  int min_confirmations = 4;
  double min_range_m = 0.30;
  double max_range_m = 1.6;
  double centre_tolerance = 0.15;  // fraction of the box width either side of its centre
  double band_factor = 0.60;       // half-width of the no-hostage band, in criminal box widths
  double min_visible_width = 0.70; // for the behind rule: of a whole cylinder's width at the target's distance
  int hostage_min_area = 4;        // [px]
  double robot_width_m = 0.20;
  bool allow_hostage_behind = true;     // false: any hostage blob in the band blocks
  double behind_margin_m = 0.10;        // hostage's near surface at least this beyond the criminal's
  double edge_slack_px = 1.5;           // each silhouette edge may be off by this much
  double silhouette_agreement = 0.15;   // top and bottom distances within this ratio of each other
  double tackle_min_distance_m = 0.05;  // the body's band is sized at no nearer than this (no division by ~0)
};

struct InterlockInput {
  double frame_age_s = 1e9;
  const vision::Target* aim = nullptr;   // the criminal the mission aims at, in this frame
  int confirmations = 0;
  std::span<const vision::Blob> hostage_blobs;  // every hostage-class blob of this frame
  const vision::CameraModel* camera = nullptr;
};

// Why the interlock said no (or Clear when it said yes).
enum class InterlockReason {
  NoRequest,            // no verdict yet
  Clear,
  NoTarget,
  FrameTooOld,
  NotCriminal,
  NotConfident,
  NotConfirmed,
  TooCloseOrUnknown,    // a shot's distance below min_range_m, or unknown
  OutOfRange,
  CutByBorder,
  GunOffTarget,
  HostageInLineOfFire,
  DistanceUnknown,      // a tackle's
  HostageInTacklePath,
};

// The reason's fixed text ("clear", "hostage near the line of fire", ...).
const char* to_string(InterlockReason r);

struct InterlockVerdict {
  bool allowed = false;
  InterlockReason reason = InterlockReason::NoRequest;  // why not (or Clear)
};

InterlockVerdict check_shot(const InterlockParams& p, const InterlockInput& in);
InterlockVerdict check_tackle(const InterlockParams& p, const InterlockInput& in);

}  // namespace robocop::control
