// The real robot's control loop, see run_loop.h.
#include "run/run_loop.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace robocop::run {

namespace {

std::string ms(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f ms", s * 1e3);
  return buf;
}

}  // namespace

double quantile(std::vector<double> samples, double p) {
  if (samples.empty()) return 0.0;
  std::sort(samples.begin(), samples.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(samples.size())));
  return samples[std::clamp<std::size_t>(rank, 1, samples.size()) - 1];
}

RunLoop::RunLoop(FrameFeed& feed, RobotChannel& robot, robot::Controller& controller, RunParams params, Log log)
    : feed_(feed), robot_(robot), controller_(controller), p_(params), log_(std::move(log)) {}

RunReport RunLoop::run() {
  start_s_ = steady_s();
  while (!ended_) tick();
  report_.duration_s = steady_s() - start_s_;
  report_.frames_captured = feed_.captured();
  report_.camera_start_steady_s = feed_.start_s();
  report_.frames_dropped = feed_.dropped();
  report_.latency_median_s = quantile(report_.latencies_s, 0.5);
  report_.latency_p99_s = quantile(report_.latencies_s, 0.99);
  report_.channel = robot_.stats();
  return report_;
}

void RunLoop::tick() {
  if (stop_requested_)
    if (std::string why = stop_requested_(); !why.empty()) return end(why);
  if (p_.seconds > 0.0 && steady_s() - start_s_ >= p_.seconds) return end("--seconds reached");
  double capture_s = 0.0;
  const FrameFeed::Result got = feed_.next(frame_, capture_s, p_.poll_s);
  const double now = steady_s();
  if (got == FrameFeed::Result::Ended) return end("camera: " + feed_.end_reason());
  if (got == FrameFeed::Result::Frame) {
    have_frame_ = true;
    frame_capture_s_ = capture_s;
  }
  if (!robot_.up() && !reconnected(now)) return;  // frames keep draining; the mission waits for the link
  if (got == FrameFeed::Result::Frame) {
    if (camera_stalled_) event("camera frames again after " + ms(now - stalled_since_s_));
    camera_stalled_ = false;
    return step(&frame_, true, capture_s);
  }
  const double since_s = have_frame_ ? now - frame_capture_s_ : now - start_s_;
  if (since_s > p_.frame_stall_s) return camera_stalled(now);
  // Waiting for a late frame: the wheels keep the last command, the failsafe stays fed.
  note_gap(now);
  robot_.keepalive();
}

bool RunLoop::reconnected(double now_s) {
  if (!link_was_down_) {
    link_was_down_ = true;
    contact_before_outage_s_ = robot_.last_contact_s();
  }
  if (!robot_.reconnect(now_s)) return false;
  link_was_down_ = false;
  // The robot stood still from the failsafe on: so does the mission.
  paused_s_ += std::max(0.0, steady_s() - contact_before_outage_s_ - p_.failsafe_s);
  return true;
}

void RunLoop::camera_stalled(double now_s) {
  if (!camera_stalled_) {
    camera_stalled_ = true;
    stalled_since_s_ = have_frame_ ? frame_capture_s_ : start_s_;
    ++report_.camera_stalls;
    event("no camera frame for " + ms(now_s - stalled_since_s_) + ": wheels stopped until frames come back");
  }
  // Stepped without a frame, the mission sees the frames age and halts on its own timeout.
  step(have_frame_ ? &frame_ : nullptr, false, 0.0);
}

void RunLoop::note_gap(double now_s) {
  const double gap = now_s - robot_.last_contact_s();
  if (gap <= p_.stall_warn_s) return;
  if (gap > p_.failsafe_s) paused_s_ += gap - p_.failsafe_s;  // the robot stood still: so does the mission
  ++report_.loop_stalls;
  report_.longest_stall_s = std::max(report_.longest_stall_s, gap);
  std::string what = "loop stalled: " + ms(gap) + " without a frame to the robot";
  if (gap >= p_.failsafe_s) {
    what += robot_.failsafe_active() ? "; the firmware's failsafe stopped the motors (it reports the failsafe on)"
                                     : "; past the firmware's failsafe delay, yet it does not report its failsafe";
  }
  event(what);
}

void RunLoop::step(const cv::Mat* frame, bool new_frame, double capture_s) {
  note_gap(steady_s());
  const std::optional<LineSensorReadings> sensors = robot_.read_sensors();
  if (!sensors) return;  // the link went down: reconnected on a later tick
  robot::Observation obs;
  obs.time_s = mission_time(steady_s());
  obs.new_frame = new_frame;
  obs.frame = frame;
  obs.frame_time_s = mission_time(frame_capture_s_);
  obs.line_sensors = *sensors;
  obs.last_command = last_sent_;
  robot::Command cmd = controller_.step(obs);
  ++report_.steps;
  if (new_frame) {
    ++report_.frames;
    report_.last_frame_steady_s = capture_s;
  }
  if (cmd.halt) {
    report_.halted = true;
    return end("mission halted: " + cmd.halt_reason);
  }
  if (camera_stalled_) cmd = robot::Command{};  // no frames: stopped, and never a shot
  note_gap(steady_s());  // a step that took too long
  if (!robot_.command(cmd, obs.time_s)) return;
  last_sent_ = cmd;
  const double sent_s = steady_s();
  StepRecord rec;
  rec.time_s = obs.time_s;
  rec.frame = frame;
  rec.sensors = *sensors;
  rec.command = cmd;
  if (new_frame) {
    rec.capture_steady_s = capture_s;
    rec.latency_s = sent_s - capture_s;
    report_.latencies_s.push_back(rec.latency_s);
  }
  if (hook_) hook_(rec);
  robot_.check(sent_s);
}

void RunLoop::end(const std::string& reason) {
  if (ended_) return;
  ended_ = true;
  report_.end_reason = reason;
  event("run ends: " + reason);
  report_.stop_sent = robot_.stop();
  event(report_.stop_sent ? "robot stopped (STOP acknowledged)"
                          : "STOP not acknowledged: the link is down; the firmware's failsafe holds the motors stopped");
}

void RunLoop::event(const std::string& what) {
  report_.events.push_back({steady_s(), what});
  if (log_) log_(what);
}

}  // namespace robocop::run
