// The robot's brain: room to room along the line in the dark, criminals down,
// hostages safe — from camera frames, line sensors and its own odometry only.
//
// A state machine (docs/mission.md has the diagram):
//
//   Start ──line seen──▶ Follow ──every station_spacing_m──────────────────▶ Settle ─▶ Scan (one full turn)
//     │                   ▲  │                                                            │
//     │ no line           │  └─line lost too long─▶ Halted                                ▼
//     ▼                   │                                                   ┌──────▶ Choose ──none left──▶ Realign ─▶ Follow
//   Search ─none─▶ Halted │                                                   │          │ confirmed criminal in range, smallest turn
//                         │                                                   │          ▼
//                         └──────────────────────── Realign ◀─────────────────┤       TurnTo ─▶ Aim (visual servo, confirm)
//                                                                              │          │ interlock says clear
//                                                                              │          ▼
//                                                                              └─ Verify ◀─ Fire   (or TackleOut ─▶ TackleBack)
//
// While following, and during scans, every frame's targets feed a tracker in
// the odometry frame (target_tracker.h). At a station the robot turns once in
// place to see the whole room, then engages each confirmed criminal within
// range: turns to it by odometry, centres it in the image (the gun is fixed
// along the heading, so the image centre column is the line of fire), asks the
// fire interlock (fire_interlock.h) — the only code that can set Command::fire
// — fires, and checks over several frames that the criminal fell (re-fires at
// most max_shots_per_target times). Then it turns back to the heading it had on
// the line, and follows on. Of the criminals in reach it engages first the one
// needing the smallest turn, so a station's engagements sweep round. Stations
// are taken anywhere on the line (door_clearance_m = 0): a generated line keeps
// 0.17 m from the walls beyond its door legs and runs through the middle of
// each 0.45 m door, while the robot's corners are 0.141 m from its axle; for
// arenas with tighter lines or doors, door_clearance_m > 0 skips stations for
// that much travel after a door frame was seen close. A criminal the interlock refused because of a
// hostage is kept pending: every peek_spacing_m the robot stops, turns to it
// and asks again from the new viewpoint, until it is down or out of reach.
//
// The robot must be put down on the line: it starts when its line sensors see
// it, or after turning in place until they do. Faults end the run with the
// wheels stopped and the reason in Command::halt_reason: no line at the start
// (a whole search turn without the sensors seeing it), the line
// lost for longer than line_lost_timeout_s, camera frames that stop arriving
// (older than frame_timeout_s) or freeze (frozen_frames identical frames).
// It never fires without a fresh, confirmed, interlock-cleared frame.
//
// Code: step() checks the frames, perceives and dispatches to one method per
// state (mission.cpp: start, search, follow, settle, scan, realign;
// mission_engage.cpp: choose, turn-to, aim, verify, tackle-out, tackle-back);
// frame checks and perception are in mission_perception.cpp. Each state
// method returns the wheel command; only aim's interlock-cleared path sets
// the fire flag that step() puts on the command. An optional observer
// (mission_observer.h) is told of every decision and frame; it never changes one.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "robot/controller.h"
#include "control/fire_interlock.h"
#include "control/line_following.h"
#include "control/mission_observer.h"
#include "control/mission_params.h"
#include "control/odometry.h"
#include "control/target_tracker.h"
#include "vision/perception.h"

namespace robocop::control {

using robot::Command;
using robot::Controller;
using robot::Observation;

class MissionController final : public Controller {
public:
  MissionController(const vision::ColourSet& colours, const vision::CameraModel& camera,
                    const robot::RobotDescription& robot, std::unique_ptr<LineFollower> follower,
                    MissionParams params = {}, InterlockParams interlock = {});

  Command step(const Observation& obs) override;
  std::string name() const override { return "mission"; }

  enum class State { Start, Search, Follow, Settle, Scan, Choose, TurnTo, Aim, Verify, TackleOut, TackleBack, Realign, Halted };
  static const char* state_name(State s);

  State state() const { return state_; }
  const TargetTracker& tracker() const { return tracker_; }
  const Odometry& odometry() const { return odometry_; }
  int shots_requested() const { return shots_; }
  int shots_refused() const { return refused_; }
  InterlockReason last_interlock_reason() const { return last_reason_; }
  // How often the interlock refused, by reason.
  const std::map<std::string, int>& refusals() const { return refusals_; }
  // Every state change, for tests and logs: (time, new state).
  const std::vector<std::pair<double, State>>& transitions() const { return transitions_; }
  const LineFollower& follower() const { return *follower_; }
  // Tells `observer` (nullptr: none) of every event, frame and steer from now
  // on (mission_observer.h); it must outlive the controller or be unset.
  void set_observer(MissionObserver* observer) { observer_ = observer; }

private:
  Command drive(double left, double right) const;
  Command halt(const std::string& why);
  void enter(State s);
  void notify(MissionEventKind kind, int track = -1, std::string detail = {}) const;
  void notify_frame(std::span<const vision::Target> targets) const;
  // One tick of the present state; `fire` is set only by aim's cleared shot.
  Command step_state(const Observation& obs, double in_state_s, bool& fire);

  // The states (mission.cpp).
  Command step_start(double in_state_s, const Observation& obs);
  Command step_search(double in_state_s, const Observation& obs);
  Command step_follow(const Observation& obs);
  Command step_settle();
  Command step_scan();
  Command step_realign(double in_state_s);
  bool station_due();
  void begin_station();
  void follow_from_here();
  Command follow_line(const Observation& obs);
  Command turn_towards(double heading_rad, double tolerance_rad, bool& done) const;

  // The engagement states (mission_engage.cpp).
  Command step_choose();
  Command step_turn_to(double in_state_s);
  Command step_aim(const Observation& obs, double in_state_s, bool& fire);
  Command step_verify(double in_state_s);
  Command step_tackle_out(double in_state_s);
  Command step_tackle_back(double in_state_s, const Observation& obs);
  Command lose_sight();
  Command aim_command(double bearing_err_rad, bool centred) const;
  Command ask_interlock(const Observation& obs, const vision::Target& aim, Track& t, bool& fire);
  Command refused(InterlockReason reason);
  void start_aim();
  void start_verify();
  Track& engaged();
  const vision::Target* find_aimed(int track) const;
  int choose_track() const;
  void prune_pending();
  void trace_tracks() const;
  void trace_choice() const;

  // Frames and perception (mission_perception.cpp).
  bool check_frames(const Observation& obs, std::string& fault);
  void perceive(const Observation& obs);
  void note_close_doors();
  LineInput line_input(const Observation& obs) const;

  vision::Perception perception_;
  vision::CameraModel camera_;
  robot::RobotDescription robot_;
  std::unique_ptr<LineFollower> follower_;
  MissionParams p_;
  InterlockParams interlock_;
  Odometry odometry_;
  TargetTracker tracker_;

  State state_ = State::Start;
  double now_s_ = 0.0, state_since_s_ = 0.0;
  std::vector<std::pair<double, State>> transitions_;
  cv::Mat line_mask_;
  std::vector<Vec2> obstacles_;       // tracked hostages (for the door follower)
  bool new_perception_ = false;
  double frame_time_s_ = -1.0;
  std::uint64_t last_hash_ = 0;
  int same_hash_ = 0;
  bool have_frame_ = false;
  double line_lost_since_s_ = -1.0;
  double coast_from_m_ = 0.0;
  double last_station_m_ = -1e9;      // none yet: the first comes at first_station_m
  double last_door_near_m_ = -1e9;
  double station_heading_ = 0.0;
  double station_time_s_ = 0.0;
  double scan_turned_ = 0.0, scan_last_heading_ = 0.0;
  std::vector<int> tried_here_;        // tracks engaged at this station
  std::vector<int> pending_;           // criminals a hostage kept us from shooting, still in reach
  bool peek_ = false;                  // this station only looks at pending_
  double last_scan_m_ = -1e9;
  int track_ = -1;                     // track being engaged
  int confirmations_ = 0;
  int lost_frames_ = 0;
  int verify_seen_ = 0, verify_absent_ = 0;
  double tackle_start_m_ = 0.0, tackle_length_m_ = 0.0;
  double search_turned_ = 0.0;
  int shots_ = 0, refused_ = 0;
  InterlockReason last_reason_ = InterlockReason::NoRequest;
  std::map<std::string, int> refusals_;
  std::string halt_reason_;
  MissionObserver* observer_ = nullptr;
};

}  // namespace robocop::control
