// The mission's tuned numbers, one struct with its defaults: speeds as wheel
// duties, distances in metres, times in seconds, angles in degrees where the
// name says _deg (radians otherwise). Every number the state machine
// (control/mission.h) decides with is here, with its reason; the defaults are
// the ones every caller (sim, eval, the real robot) runs with.
#pragma once

#include <cstdio>

namespace robocop::control {

struct MissionParams {
  // Driving.
  double cruise_duty = 0.85;          // line following, ~0.36 m/s with the default robot
  double turn_duty = 0.45;            // follower's full turn
  double scan_duty = 0.50;            // in-place turn while scanning (~2.6 rad/s)
  double turn_gain = 1.4;             // duty per radian when turning to a heading…
  double turn_max_duty = 0.60;        // …at most this…
  double turn_min_duty = 0.03;        // …and at least this (below it the motors' lag stalls the last degrees)
  double turn_done_radps = 0.1;       // a heading is reached only once turning slower than this [rad/s]
  double coast_duty_frac = 0.7;       // through a door where the line ends: this fraction of cruise_duty
  double coast_m = 0.35;              // straight on when the line ends, before searching

  // Start and search.
  double start_wait_s = 0.2;          // standing still before reading the sensors (the motors and filters settle)
  double search_timeout_s = 7.0;      // a search turn (2π at scan_duty takes ~2.5 s) gives up after this

  // Stations.
  double station_spacing_m = 0.8;     // travel between scan stations
  double first_station_m = 0.0;       // travel before the first one
  double peek_spacing_m = 0.2;        // while a criminal waits for a clear shot, look again this often
  double door_clearance_m = 0.0;      // no station until this far past a close door sighting (0: none)
  double door_near_m = 0.7;           // a door frame closer than this is "close"
  int door_min_area_px = 8;           // a door blob counts from this many pixels…
  int door_area_divisor = 3000;       // …or 1/this of the image, whichever is more (specks are not doors)
  int obstacle_min_views = 2;         // a once-hostage track is an obstacle (door follower) after this many views
  double settled_mps = 0.01;          // stopped for a station: slower than this [m/s]…
  double settled_radps = 0.05;        // …and turning slower than this [rad/s]
  double scan_short_deg = 2.0;        // a scan ends this short of a full turn (the turn coasts on)
  double realign_tolerance_deg = 1.5; // back on the station's heading within this…
  double realign_timeout_s = 4.0;     // …or after this long, then follow on

  // Engagement.
  double engage_range_m = 1.65;       // tracks farther than this are left for later stations
  double pending_keep_margin_m = 0.3; // a pending criminal is dropped beyond engage_range_m + this
  double turn_to_tolerance_deg = 2.5; // turned to a track by odometry within this…
  double turn_to_timeout_s = 3.0;     // …or after this long, then aim by the image
  double aim_gain = 2.5;              // duty per radian of bearing error, scaled by aim_gain_scale…
  double aim_gain_scale = 0.1;        // …(0.25 duty/rad in all: the box drifts slowly past the centre)
  double aim_max_duty = 0.12;         // aiming turns at most this…
  double aim_min_duty = 0.02;         // …and at least this until centred
  double aim_centre_frac = 0.12;      // centred: box centre within this fraction of its width of the gun's column…
  double aim_still_radps = 0.05;      // …while turning slower than this [rad/s]
  int aim_lost_frames = 12;           // frames in a row without the aimed criminal: give it up (for now)
  double aim_timeout_s = 4.0;
  double aim_match_bearing_deg = 9.0; // a detection is the aimed track within this of its expected bearing…
  double aim_match_distance_frac = 0.4;  // …and (when ranged) within this fraction of its distance
  int max_shots_per_target = 3;
  double verify_wait_s = 0.65;        // after a shot, before looking (cooldown is 0.5 s)
  int verify_frames = 4;

  // Faults.
  double frame_timeout_s = 0.5;
  int frozen_frames = 8;
  double line_lost_timeout_s = 3.0;

  // Tackle mode.
  bool tackle = false;                // knock criminals over instead of shooting
  double tackle_duty = 0.85;          // ~0.36 m/s, above the tackle speed
  double tackle_short_m = 0.05;       // the outward length is the criminal's distance less this (its radius)…
  double tackle_push_m = 0.03;        // …plus this, pushing through it
  double tackle_out_timeout_s = 4.0;  // out at most this long (blocked, or the criminal fell away)
  double tackle_back_duty = 0.5;      // backing up to the line
  double tackle_home_min_frac = 0.6;  // the line counts as home only after this fraction of the outward length
  double tackle_overshoot_m = 0.2;    // how far past the outward length it backs up looking for the line
  double tackle_back_timeout_s = 6.0; // back at most this long

  std::FILE* trace = nullptr;         // if set: one line per decision (state, choice, refusal), for debugging
};

}  // namespace robocop::control
