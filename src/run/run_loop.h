// The mission on a real robot: camera frames in, commands out over the link,
// at the camera's rate, with the real path's faults handled.
//
// Each new frame is one controller step: the line sensors are read over the
// link, the Observation is stamped from steady_clock at the edge (its times
// relative to the run's start on the mission clock, below), the controller
// answers, and the wheel command (and a shot) goes out. Capture-to-command
// latency is measured for every frame: from the frame's capture stamp to the
// firmware's acknowledgement of the command it led to (to the decision in a
// dry run). Faults:
//  - the camera ends (a video file's end, a camera unplugged, a stream that
//    closed): the robot is stopped at once and the run ends;
//  - no new frame for RunParams::frame_stall_s: the wheels are stopped at
//    once and held stopped; the controller keeps being stepped without a
//    frame, so the mission's own frame timeout ends the run, unless frames
//    come back first. A frozen camera (the same picture again and again) is
//    the mission's to see: it halts, and a halt stops the robot and ends the
//    run. Nothing is fired after a camera fault: a halted mission never
//    fires, and a stalled step's command is replaced by a stop;
//  - the link fails: the channel goes down (the firmware's failsafe stops
//    the motors); the loop keeps draining frames, reconnects with backoff
//    (robot_channel.h) and resumes the mission where it was;
//  - the loop itself stalls (a step, the machine, a stopped process): more
//    than RunParams::stall_warn_s without a frame to the robot is reported
//    when it resumes (before its next frame), with what the firmware says
//    about its failsafe. While the loop waits for a late frame (up to
//    frame_stall_s) the wheels keep the last command and heartbeats keep the
//    failsafe fed;
//  - stop_when()'s reason (Ctrl-C, SIGTERM, the live view's q) or --seconds: a stop is sent and the
//    run ends; the caller closes the port.
// The mission clock is steady_clock since the start, less the time the
// robot stood still because of a fault beyond the failsafe's delay (link
// down, loop stalled): the controller resumes as if it had paused.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "robot/controller.h"
#include "run/frame_feed.h"
#include "run/robot_channel.h"

namespace robocop::run {

struct RunParams {
  double seconds = 0.0;          // end after this long (0: until the mission ends or a stop is requested)
  double frame_stall_s = 0.2;    // wheels stopped after this long without a frame: 6 periods at 30 Hz,
                                 // and below the firmware's 0.3 s failsafe so the run, not the failsafe, stops
  double stall_warn_s = 0.2;     // a gap between commands longer than this is a stalled loop
  double failsafe_s = 0.3;       // the firmware stops the motors this long after its last valid frame
  double poll_s = 0.05;          // longest wait for a frame before looking at faults and the stop request
};

// One controller step, for a recorder or a live view (the frame is only
// valid during the call: copy it to keep it).
struct StepRecord {
  double time_s = 0.0;             // mission clock
  double capture_steady_s = 0.0;   // the frame's steady_clock stamp (0: no new frame)
  const cv::Mat* frame = nullptr;
  LineSensorReadings sensors{};
  robot::Command command;          // as sent (a stop when the run overrode the controller)
  double latency_s = -1.0;         // capture to acknowledged command (-1: none)
};

struct RunEvent {
  double steady_s = 0.0;
  std::string what;
};

struct RunReport {
  std::string end_reason;
  double duration_s = 0.0;         // wall time of the loop
  std::uint64_t frames = 0;        // frames the controller stepped on
  std::uint64_t frames_captured = 0;
  double camera_start_steady_s = 0.0;  // FrameFeed::start_s(): a file's frame n was due then + n / fps
  double last_frame_steady_s = 0.0;    // capture stamp of the last frame stepped on
  std::uint64_t frames_dropped = 0;
  std::uint64_t steps = 0;
  std::vector<double> latencies_s; // capture to command, one per stepped frame
  double latency_median_s = 0.0;
  double latency_p99_s = 0.0;
  int camera_stalls = 0;
  int loop_stalls = 0;
  double longest_stall_s = 0.0;
  bool halted = false;             // the controller halted
  bool stop_sent = false;          // the last thing sent was a stop that the robot acknowledged
  ChannelStats channel;
  std::vector<RunEvent> events;
};

// The p-quantile (0 < p <= 1) by nearest rank: the smallest sample with at
// least a fraction p of the samples at or below it; 0 when there are none.
double quantile(std::vector<double> samples, double p);

class RunLoop {
public:
  RunLoop(FrameFeed& feed, RobotChannel& robot, robot::Controller& controller, RunParams params, Log log);

  void on_step(std::function<void(const StepRecord&)> hook) { hook_ = std::move(hook); }
  // Asked before each tick: a non-empty answer ends the run with that reason
  // (a stop is sent), e.g. "stop requested (signal)".
  void stop_when(std::function<std::string()> reason) { stop_requested_ = std::move(reason); }

  RunReport run();

private:
  void tick();
  void step(const cv::Mat* frame, bool new_frame, double capture_s);
  bool reconnected(double now_s);
  void note_gap(double now_s);
  void camera_stalled(double now_s);
  void end(const std::string& reason);
  void event(const std::string& what);
  double mission_time(double steady) const { return steady - start_s_ - paused_s_; }

  FrameFeed& feed_;
  RobotChannel& robot_;
  robot::Controller& controller_;
  RunParams p_;
  Log log_;
  std::function<void(const StepRecord&)> hook_;
  std::function<std::string()> stop_requested_;
  RunReport report_;
  cv::Mat frame_;
  bool have_frame_ = false;
  double frame_capture_s_ = 0.0;
  double start_s_ = 0.0, paused_s_ = 0.0;
  double contact_before_outage_s_ = 0.0;
  bool camera_stalled_ = false;
  double stalled_since_s_ = 0.0;
  bool link_was_down_ = false;
  bool ended_ = false;
  robot::Command last_sent_;
};

}  // namespace robocop::run
