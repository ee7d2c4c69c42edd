// Door navigation without the line — the tutorial's alternative to line
// following: steer for the exit door by its colour.
//
// Each door opening is framed by two door-coloured strips on the wall (blue
// in the simulator, distinct from the grey walls), the wall's full height: a
// strip's distance is read from its foot's row and from its top's row, the
// nearer of the two (whatever stands in front hides an edge, and a hidden
// edge reads farther). In every frame — whatever
// the mission is doing, so a station's full turn maps the whole room — the
// follower pairs door blobs whose floor contacts lie at about the same
// distance and whose gap, converted to metres at that distance, is a door's
// width, and adds the pair to a map of doors in the odometry frame
// (control/door_map.h). The goal is the nearest mapped door it has not passed
// (the entrance behind the start counts as passed).
//
// It drives two legs: to a waypoint `approach_m` in front of the door's
// centre on the wall's normal, going round remembered hostages
// (LineInput::obstacles) by a detour point beside the first one within
// `clearance_m` of the straight leg; then along the normal
// through the centre to `through_extra_m` beyond it, steering onto that axis
// (pure pursuit, `lookahead_m`). Past it, the door is marked passed; in the new
// room it drives `explore_m` on and, if no door is mapped yet, turns in place
// a full turn looking; up to `search_rounds` times it then drives
// `reposition_m` farther along the heading it entered the room with and
// looks again. The mission takes no station (turn in place) on the
// second leg or near its start. On the first leg and while exploring, any
// criminal- or hostage-coloured blob in the current frame whose foot is
// closer than `avoid_distance_m` (or cut by the image's bottom edge) and
// which reaches into the robot's corridor overrides the steering: slow down
// or stop, and turn away from it. Every command then passes a governor
// (safe(), govern()) that refuses any motion bringing the footprint near a
// remembered hostage the frames do not contradict. A passage still going after
// `through_timeout_s` is retried from the approach, then given up. line_seen
// is false only when the search or the retries are exhausted: the mission
// then stops with "line lost".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/vec2.h"
#include "control/door_map.h"
#include "control/line_following.h"
#include "vision/camera_model.h"

namespace robocop::control {

struct DoorFollowParams {
  vision::CameraModel camera;
  DoorMapParams map;
  double wall_height_m = 0.30;       // the door-colour strips run the wall's full height
  int min_area_px = 30;              // door blobs smaller than this are ignored (at 320×240)
  double min_gap_m = 0.25;           // opening between the two strips…
  double max_gap_m = 0.80;           // …in metres at their distance
  double pair_log_tol = 0.35;        // |ln(d_left / d_right)| for one door
  double max_sighting_m = 3.0;       // farther pairs are too coarse to map
  double normal_max_distance_m = 1.1;  // the wall's direction only from sightings this close
  double approach_m = 0.45;          // waypoint in front of the door's centre
  double waypoint_tol_m = 0.06;      // reached
  double through_extra_m = 0.15;     // beyond the door: the robot's body is through
  double through_timeout_s = 8.0;    // a passage (about 2 s) this long is stuck: approach again…
  int through_retries = 2;           // …this many times, then give up
  double lookahead_m = 0.15;         // pure pursuit on the door's axis
  double turn_in_place_rad = 0.45;   // bearing beyond which it turns before driving
  double turn_gain = 1.6;            // Steer::turn per radian of bearing
  double clearance_m = 0.24;         // robot corner 0.141 + cylinder radius 0.05 + margin
  double explore_m = 0.3;            // into a room straight on before searching
  double search_turn = 0.5;
  int search_rounds = 2;             // repositions after a fruitless full turn…
  double reposition_m = 0.4;         // …each this far on, along the room's entry heading
  double no_station_within_m = 0.35;  // of the waypoint, on the first leg
  int obstacle_min_area_px = 30;
  double avoid_distance_m = 0.6;
  double stop_distance_m = 0.35;     // closer than this: turn in place
  double avoid_halfwidth_m = 0.15;   // robot half-width + margin (the blob's own width counts)
  double entrance_behind_m = 0.15;   // the entrance door's centre behind the start pose
  double cruise_mps = 0.36;          // the mission's forward speed at Steer::forward = 1
  double turn_rate_radps = 2.3;      // its turn rate at Steer::turn = 1
  double robot_half_m = 0.10;        // square footprint about the axle
  double obstacle_radius_m = 0.05;
  double contact_margin_m = 0.05;    // tracked positions are good to a few cm
  double safety_horizon_s = 0.4;
  double nearest_seen_floor_m = 0.30;   // beyond this, in the field of view, the frame overrides the map
  double obstacle_column_slack_px = 6.0;
  int phantom_frames = 3;
  double unstick_after_s = 2.0;      // held up by the map this long…
  double creep_check_m = 0.35;       // …with no hostage blob this near in the corridor (from the camera)…
  double creep = 0.28;               // …it creeps on (~0.10 m/s, below the 0.15 m/s tackle speed)
  double back_off_m = 0.15;          // else it backs off this far and plans again
  double turn_clearance_m = 0.25;    // no station with a hostage centre nearer the axle than this
  // Steering shapes.
  double min_turn = 0.15;            // turning in place: at least this Steer::turn (slower stalls)
  double approach_forward = 0.3;     // drive_to's forward: this…
  double approach_forward_per_m = 2.0;  // …plus this per metre to the target, up to the leg's cap
  double explore_forward = 0.6;      // the cap while exploring or repositioning in a room
  double enter_room_forward = 0.6;   // straight on just past a door
  double reposition_slack_m = 0.1;   // a reposition ends this far beyond reposition_m, reached or not
  double on_axis_slack_m = 0.02;     // on the door's axis: at most approach_m + this in front…
  double on_axis_lateral_m = 0.04;   // …and this far to the side: start the passage
  double same_door_m = 0.3;          // a later sighting this near the goal refines it during the passage
  double detour_extra_m = 0.06;      // a detour point lies clearance_m + this beside the obstacle
  double avoid_min_distance_m = 0.25;  // the avoidance corridor is sized at no nearer than this (the nearest floor row)
  double avoid_turn = 0.45;          // turning away from a blob in the corridor…
  double avoid_stop_turn = 0.6;      // …harder when nearer than stop_distance_m…
  double avoid_forward = 0.35;       // …at this forward otherwise
  double back_off_forward = 0.4;     // backing out of a dead end (Steer::forward, reversed)
  double min_turn_in_place = 0.1;    // blocked: turn in place only for at least this Steer::turn
  int safety_steps = 6;              // the safety check's samples over safety_horizon_s
  double closing_tol_m = 1e-4;       // nearer than now by more than this is "closing in"
  double corridor_min_distance_m = 0.2;  // the creep check's corridor sized at no nearer than this
  int hostage_area_divisor = 4;      // hostage blobs count from obstacle_min_area_px / this (far or partly hidden)
  double doubt_associate_m = 0.08;   // a doubt is about the obstacle within this
  double view_edge_margin_rad = 0.05;  // in view: this far inside the half field of view
  double support_far_factor = 1.3;   // a hostage blob whose foot is beyond this × the obstacle's distance…
  double support_far_slack_m = 0.1;  // …plus this is another hostage behind it, not support
};

class DoorFollower final : public LineFollower {
public:
  explicit DoorFollower(DoorFollowParams params) : p_(params), map_(params.map) {}
  Steer update(const LineInput& in) override;
  void observe(const LineInput& in) override;
  // After a station: the map and the leg are in the odometry frame, still valid.
  void reset() override {}
  std::string name() const override { return "door"; }
  const char* error_unit() const override { return "rad"; }  // the exit door's bearing
  bool station_allowed() const override { return station_ok_; }
  bool line_ends_at_doors() const override { return false; }

  enum class Mode { Explore, Search, Reposition, Approach, Through };
  Mode mode() const { return mode_; }
  const DoorMap& map() const { return map_; }

  // A door in the camera's frame (x forward, y left) [m].
  struct DoorSighting {
    Vec2 centre;
    Vec2 normal;   // unit, from the wall into the robot's side
    bool normal_valid = false;  // seen close enough for the jambs' depths to give the wall's direction
  };
  // The nearest door pair among one frame's door blobs, or false.
  bool find_door(std::span<const vision::Blob> blobs, DoorSighting& out) const;

private:
  std::optional<double> strip_distance(const vision::Blob& b) const;
  Steer avoid(Steer s, std::span<const vision::Blob> blobs) const;
  Steer drive_to(const robot::Pose& pose, Vec2 target, double speed_cap) const;
  Vec2 detour(Vec2 robot, Vec2 target, std::span<const Vec2> obstacles) const;
  Steer through(const robot::Pose& pose, double time_s);
  Steer plan(const LineInput& in, const robot::Pose& pose);
  // Whether driving `s` for safety_horizon_s keeps the footprint clear of
  // every obstacle it is closing in on; govern() falls back to turning in
  // place or stopping, and after unstick_after_s held up, to creeping on if
  // the newest frame shows the corridor clear, else to backing off.
  bool safe(const robot::Pose& pose, const Steer& s, std::span<const Vec2> obstacles) const;
  Steer govern(const robot::Pose& pose, Steer s, std::span<const Vec2> obstacles, double time_s);
  bool corridor_clear(std::span<const vision::Blob> blobs) const;
  void keep_believed_obstacles(const robot::Pose& pose, std::span<const Vec2> obstacles,
                               std::span<const vision::Blob> blobs);

  DoorFollowParams p_;
  DoorMap map_;
  Mode mode_ = Mode::Explore;
  bool started_ = false;
  bool station_ok_ = true;
  Vec2 explore_from_{0, 0}, reposition_to_{0, 0};
  double room_heading_ = 0.0;    // the heading it entered the room with
  int searches_ = 0;
  double search_turned_ = 0.0, search_last_heading_ = 0.0;
  MappedDoor door_{};            // the goal, frozen in orientation on the second leg
  double through_since_s_ = 0.0;
  int through_retries_ = 0;
  bool gave_up_ = false;
  struct Doubt {
    Vec2 position;
    int frames = 0;              // consecutive frames that saw the floor there and no hostage
  };
  std::vector<Doubt> doubts_, next_doubts_;  // next_: reused each frame, no allocation after warm-up
  bool clear_ahead_ = false;     // the newest frame's corridor has no hostage near
  double blocked_since_s_ = -1.0;
  bool backing_ = false;
  Vec2 backing_from_{0, 0};
  std::vector<Vec2> believed_;   // the tracked hostages the frames do not contradict
};

}  // namespace robocop::control
