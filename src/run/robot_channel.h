// What the run loop drives: the robot over its serial link, with the link's
// faults handled, or nothing at all (--dry-run).
//
// LinkChannel speaks the wire protocol (io::LinkRobot) over an io::SerialPort.
// Any call whose link fails (LinkError after the retries, an unplugged
// port) marks the channel down and returns false / nullopt; nothing else is
// sent until reconnect() brings it back: attempts (a STOP, which also leaves
// the robot stopped) are spaced by a backoff that starts at
// ReconnectParams::first_backoff_s and doubles up to max_backoff_s, and
// SerialPort reopens the device by its path on each attempt, so a USB
// adapter that comes back (or a pty path re-pointed) resumes the run. While
// the link is down the firmware's own failsafe holds the motors stopped.
// check() asks the firmware for its status every status_period_s: a valid
// frame counter that advanced by more than the frames sent since the last
// look (mod 2^16) means the firmware restarted (a reset or brown-out):
// counted, reported, and the next command drives again (a restarted
// firmware holds the motors stopped until it gets one). A reset within the
// first few frames of a session, while the counter is still below the
// frames sent, is not told apart. Every event goes to the log callback.
//
// DryChannel sends nothing: its sensors are fixed readings and each command
// is written to a line printer, so `run --dry-run` shows what it would do.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "common/line_sensors.h"
#include "io/link_robot.h"
#include "io/serial_port.h"
#include "robot/controller.h"

namespace robocop::run {

using Log = std::function<void(const std::string&)>;

struct ChannelStats {
  std::uint64_t commands = 0;        // wheel commands acknowledged
  std::uint64_t shots = 0;           // FIRE commands acknowledged
  std::uint64_t retries = 0;         // frames sent again (io::LinkStats)
  std::uint64_t link_failures = 0;   // calls that failed after every retry
  int link_drops = 0;                // times the link went down
  int reconnects = 0;                // times it came back
  int firmware_resets = 0;           // restarts seen in the firmware's frame counter
  bool failsafe_seen = false;        // the firmware reported its failsafe after a stall
};

class RobotChannel {
public:
  virtual ~RobotChannel() = default;
  virtual bool up() const = 0;
  // The five line sensors; nullopt when the link failed (the channel is down).
  virtual std::optional<LineSensorReadings> read_sensors() = 0;
  // Wheel duties, then one shot if cmd.fire; false when the link failed.
  virtual bool command(const robot::Command& cmd, double t_s) = 0;
  virtual bool stop() = 0;
  // While down: one attempt when the backoff allows; true once up again.
  virtual bool reconnect(double now_s) = 0;
  // Health checks between commands (firmware resets).
  virtual void check(double now_s) = 0;
  // A heartbeat if nothing was sent for the link's heartbeat period, so the
  // firmware's failsafe stays fed while the loop waits; false if the link failed.
  virtual bool keepalive() = 0;
  // steady_clock time of the last frame sent to the robot: the firmware's
  // failsafe counts from about then.
  virtual double last_contact_s() const = 0;
  // After a stall: does the firmware report its failsafe (motors stopped)?
  virtual bool failsafe_active() = 0;
  virtual ChannelStats stats() const = 0;
};

struct ReconnectParams {
  double first_backoff_s = 0.05;  // the first retry comes quickly (a glitch)…
  double max_backoff_s = 1.0;     // …then doubling up to this (an unplugged cable)
  double status_period_s = 1.0;   // firmware health check interval
};

class LinkChannel final : public RobotChannel {
public:
  // Opens the port (InputError: missing, busy, not a terminal) and checks
  // that a robot firmware answers within connect_timeout_s (InputError
  // naming the port and baud otherwise), leaving it stopped.
  LinkChannel(const std::string& port, int baud, Log log, double connect_timeout_s = 2.0,
              io::LinkConfig link = {}, ReconnectParams reconnect = {});

  bool up() const override { return up_; }
  std::optional<LineSensorReadings> read_sensors() override;
  bool command(const robot::Command& cmd, double t_s) override;
  bool stop() override;
  bool reconnect(double now_s) override;
  void check(double now_s) override;
  bool keepalive() override;
  double last_contact_s() const override { return robot_.last_sent_s(); }
  bool failsafe_active() override;
  ChannelStats stats() const override;

private:
  template <class F>
  bool guarded(const char* what, F&& call);
  void lost(const std::string& why);
  void baseline_status();
  std::uint64_t frames_sent() const;

  io::SerialPort port_;
  io::LinkRobot robot_;
  Log log_;
  ReconnectParams params_;
  ChannelStats stats_;
  bool up_ = true;
  double down_since_s_ = 0.0, next_attempt_s_ = 0.0, backoff_s_ = 0.0;
  int attempts_ = 0;
  double next_status_s_ = 0.0;
  std::uint16_t frames_ok_ = 0;        // the firmware's counter at the last look
  std::uint64_t frames_sent_at_ = 0;   // frames we had sent then
};

class DryChannel final : public RobotChannel {
public:
  DryChannel(LineSensorReadings sensors, Log print) : sensors_(sensors), print_(std::move(print)) {}

  bool up() const override { return true; }
  std::optional<LineSensorReadings> read_sensors() override { return sensors_; }
  bool command(const robot::Command& cmd, double t_s) override;
  bool stop() override;
  bool reconnect(double) override { return true; }
  void check(double) override {}
  bool keepalive() override { return true; }
  double last_contact_s() const override;
  bool failsafe_active() override { return false; }
  ChannelStats stats() const override { return stats_; }

private:
  LineSensorReadings sensors_;
  Log print_;
  ChannelStats stats_;
};

}  // namespace robocop::run
