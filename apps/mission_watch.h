// What a recording and a live view take from the mission, in any world (the
// simulator's session, a real robot's run): a control::MissionObserver that
// turns the mission's events into the event log's (report::Event: kinds,
// texts, which get a camera thumbnail), keeps what it perceived in the
// newest frame for the annotated picture (report::FrameOverlay: targets,
// the one aimed at, the line mask, the follower's error), and feeds the
// report's series (line error, targets per frame).
//
// Per tick, the loop takes the events (take_events()), draws a new frame
// with frame_overlay() and calls end_tick(). Watching changes no decision:
// the mission only calls the observer. A null mission (another controller)
// gives no events and empty overlays.
#pragma once

#include <string>
#include <vector>

#include "control/mission.h"
#include "report/frame_annotator.h"
#include "report/run_series.h"
#include "report/series.h"

namespace robocop::cli {

// The mission's event as the event log and the report show it.
report::Event mission_event(const control::MissionEvent& e);

class MissionWatch final : public control::MissionObserver {
public:
  // Observes `mission` (may be null) until destroyed; its first event is the state it is in at `time_s`.
  MissionWatch(control::MissionController* mission, report::RunSeries& series, double time_s);
  ~MissionWatch() override;
  MissionWatch(const MissionWatch&) = delete;
  MissionWatch& operator=(const MissionWatch&) = delete;

  // The events since the last call, in order.
  std::vector<report::Event> take_events();
  // The newest frame as the mission perceived it, with `state` and `status`
  // for the panel; what it saw is forgotten afterwards (it belongs to that frame).
  report::FrameOverlay frame_overlay(const std::string& state, const std::string& status);
  // After each tick: the line-error plot breaks where the follower did not steer.
  void end_tick(double time_s);

  bool steered() const { return steered_; }          // this tick
  double line_error() const { return line_error_; }  // this tick's, in the follower's own unit

  void on_event(const control::MissionEvent& e) override;
  void on_frame(const control::MissionFrame& f) override;
  void on_steer(double time_s, const control::Steer& s) override;

private:
  control::MissionController* mission_;
  report::RunSeries& series_;
  std::vector<report::Event> events_;
  report::FrameOverlay overlay_;
  bool steered_ = false;
  double line_error_ = 0.0;
};

}  // namespace robocop::cli
