// What the mission tells an observer while it runs, for tick and event logs,
// recorded videos and a live view: its decisions as events (every state
// change, the criminal it engages, each trigger pull the interlock cleared,
// each refusal with its reason, a lost or abandoned target, a fault that
// halts it), each camera frame as it perceived it (the targets with their
// distances, the line mask, the target it aims at, its state), and each
// steer of its line follower (the lateral error).
//
// Notifications only: the mission calls the observer and never reads
// anything back, so a run with an observer decides exactly as one without.
// Spans and pointers in the notifications are valid during the call only.
// The observer is optional (MissionController::set_observer, none by
// default) and is called on the mission's own thread, inside step().
#pragma once

#include <span>
#include <string>

#include <opencv2/core.hpp>

#include "control/line_following.h"
#include "vision/targets.h"

namespace robocop::control {

enum class MissionEventKind { State, Engage, Fire, Tackle, Refused, LostSight, GaveUp, Neutralised, Abandoned, Halt };

// "state", "engage", "fire", "tackle", "refused", "lost_sight", "gave_up",
// "neutralised", "abandoned", "halt": the `kind` of the event log.
const char* to_string(MissionEventKind kind);

struct MissionEvent {
  MissionEventKind kind = MissionEventKind::State;
  double time_s = 0.0;
  const char* state = "";  // the mission's state at the event (State: the one entered; Fire: aim)
  int track = -1;          // the tracker's track the event is about, or -1
  std::string detail;      // a refusal's or a halt's reason, a shot's range, ...
};

// One camera frame as the mission perceived it.
struct MissionFrame {
  double time_s = 0.0;                        // the tick's time
  std::span<const vision::Target> targets;    // what vision found, left to right
  const cv::Mat* line_mask = nullptr;         // CV_8UC1, 255 = the line's colour
  const vision::Target* aimed = nullptr;      // in `targets`: the criminal engaged (aim, verify)
  const char* state = "";
};

class MissionObserver {
public:
  virtual ~MissionObserver() = default;
  virtual void on_event(const MissionEvent&) {}
  virtual void on_frame(const MissionFrame&) {}
  // Each tick the line follower steered (Follow and the coasting through doors).
  virtual void on_steer(double /*time_s*/, const Steer&) {}
};

}  // namespace robocop::control
