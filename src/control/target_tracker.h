// Targets remembered in the odometry frame, across frames and turns.
//
// Each camera detection (kind, bearing, distance to the axis) becomes a floor
// point: camera position + distance along (heading + bearing). A detection
// joins the nearest track of its own kind within `associate_m`, else a track
// of the other kind within `confuse_m` (a misclassification: two cylinders
// cannot stand that close), else starts a new one; a
// track counts its criminal and hostage votes and the frames it was seen in.
// The mission marks tracks neutralised (fell) or abandoned.
#pragma once

#include <span>
#include <vector>

#include "common/vec2.h"
#include "robot/pose.h"
#include "vision/targets.h"

namespace robocop::control {

struct Track {
  Vec2 position_m;            // odometry frame: running mean, then exponential (min_weight)
  int criminal_votes = 0;
  int hostage_votes = 0;
  int views = 0;
  double last_seen_s = 0.0;
  bool neutralised = false;
  bool abandoned = false;     // could not be engaged safely (for now)
  int shots = 0;
  bool is_hostage() const { return hostage_votes > criminal_votes; }
};

struct TrackerParams {
  double associate_m = 0.15;
  double min_weight = 0.0;       // floor of a new detection's weight in the track position (0: plain running mean)
  double confuse_m = 0.06;       // < the 0.10 m diameter: closer than two cylinders can stand
  int min_views = 3;
  int criminal_ratio = 8;
  double max_distance_m = 2.6;   // ignore detections farther than this (distance is unreliable)
  double camera_forward_m = 0.08;
};

class TargetTracker {
public:
  explicit TargetTracker(TrackerParams params = {}) : params_(params) {}

  // Adds one frame's detections seen from `pose` (odometry) at `time_s`.
  void observe(const robot::Pose& pose, std::span<const vision::Target> targets, double time_s);

  // Confirmed criminal: seen as one at least min_views times and at least
  // `criminal_ratio` times as often as a hostage. (Safety does not rest on
  // this: the interlock checks every frame for hostage pixels near the line
  // of fire, and the aimed target must be a criminal in consecutive frames.)
  bool confirmed_criminal(const Track& t) const {
    return t.criminal_votes >= params_.min_views && t.criminal_votes >= params_.criminal_ratio * t.hostage_votes;
  }
  std::vector<Track>& tracks() { return tracks_; }
  const std::vector<Track>& tracks() const { return tracks_; }
  Vec2 world_point(const robot::Pose& pose, double bearing_rad, double distance_m) const;

private:
  TrackerParams params_;
  std::vector<Track> tracks_;
};

}  // namespace robocop::control
