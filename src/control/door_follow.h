// Door navigation without the line — the tutorial's alternative to line
// following: steer for the exit door by its colour.
//
// Each door opening is framed by two door-coloured strips on the wall (blue
// in the simulator, distinct from the grey walls). Each frame, the follower
// pairs door blobs whose floor contacts lie at about the same distance and
// whose gap, converted to metres at that distance, is a door's width. From the
// two inner jambs' floor points it knows the door's centre and, once within
// `normal_max_distance_m` (farther, the depths are too coarse), the wall's
// normal in the robot's frame; it drives in three legs so that it passes
// square to the wall: to a waypoint `approach_m` in front of the door's
// centre, a turn in place to face the centre, then straight through for that
// distance plus `through_extra_m`. Between sightings the door is carried along
// by dead reckoning of the follower's own steering. In a new room (and at the
// start) it first drives `explore_m` straight on, looking; then it turns
// in place, left up to `search_sweep_rad` and then right, until a door pair
// comes into view (the entrance, behind it, lies beyond the sweep). Any
// criminal- or hostage-coloured blob whose foot is closer than
// `avoid_distance_m` (or cut by the image's bottom edge) and which reaches
// into the robot's corridor (`avoid_halfwidth_m` either side of its path)
// overrides the steering: slow down or stop, and turn away from it. line_seen is false only when a whole
// search found no door: the mission then stops with "line lost".
#pragma once

#include <string>

#include "common/vec2.h"
#include "control/line_following.h"
#include "vision/camera_model.h"

namespace robocop::control {

struct DoorFollowParams {
  vision::CameraModel camera;
  int min_area_px = 30;              // door blobs smaller than this are ignored (at 320×240)
  double min_gap_m = 0.25;           // opening between the two strips…
  double max_gap_m = 0.80;           // …in metres at their distance
  double pair_log_tol = 0.35;        // |ln(d_left / d_right)| for one door
  double approach_m = 0.55;          // waypoint in front of the door's centre
  double normal_max_distance_m = 1.1;  // the wall's direction only from sightings this close
  double waypoint_tol_m = 0.08;      // reached
  double face_tol_rad = 0.04;        // facing the door's centre
  double through_extra_m = 0.40;     // beyond the door
  double cruise_mps = 0.36;          // the mission's forward speed at Steer::forward = 1
  double turn_rate_radps = 2.3;      // its turn rate at Steer::turn = 1
  double turn_gain = 1.6;            // Steer::turn per radian of bearing
  double explore_m = 0.5;            // into a room (and at the start) straight on before searching
  double search_turn = 0.5;
  double search_sweep_rad = 2.0;     // ±115° from the heading at the door
  int obstacle_min_area_px = 30;
  double avoid_distance_m = 0.8;
  double stop_distance_m = 0.45;     // closer than this: turn in place
  double avoid_halfwidth_m = 0.17;   // robot half-width + margin (the blob's own width counts)
  double dropout_s = 0.7;            // keep the last steer when the pair flickers out this long
};

class DoorFollower final : public LineFollower {
public:
  explicit DoorFollower(DoorFollowParams params) : p_(params) {}
  Steer update(const LineInput& in) override;
  // After the mission turned the robot away and back in place (a station):
  // the door, carried in the robot's frame, is still where it was.
  void reset() override {
    last_time_s_ = -1.0;
    last_ = {};
  }
  std::string name() const override { return "door"; }

  enum class Mode { Explore, Approach, Face, Through, Search };
  Mode mode() const { return mode_; }

  // A door in the robot's frame (x forward from the camera, y left) [m].
  struct DoorSighting {
    Vec2 centre;
    Vec2 normal;   // unit, from the wall into the robot's side
    bool normal_valid = false;  // seen close enough for the jambs' depths to give the wall's direction
  };
  // The nearest door pair among one frame's door blobs, or false.
  bool find_door(std::span<const vision::Blob> blobs, DoorSighting& out) const;

private:
  Steer avoid(Steer s, std::span<const vision::Blob> blobs) const;
  void dead_reckon(double dt);

  DoorFollowParams p_;
  Mode mode_ = Mode::Explore;
  double explore_until_s_ = -1.0;
  double last_time_s_ = -1.0;
  double last_pair_s_ = -1e9;
  Steer last_{};
  double through_until_s_ = 0.0;
  bool have_door_ = false;
  bool have_normal_ = false;
  DoorSighting door_{};         // robot frame, carried along between sightings
  double search_angle_ = 0.0;   // estimated, from the commanded turn
  int search_dir_ = 1;
};

}  // namespace robocop::control
