// The robot over its link, and the dry run, see robot_channel.h.
#include "run/robot_channel.h"

#include <algorithm>
#include <cstdio>

#include "common/errors.h"
#include "run/frame_feed.h"

namespace robocop::run {

namespace {

constexpr double kConnectPingTimeout_s = 0.1;  // one ping's reply window while connecting

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", s);
  return buf;
}

io::LinkConfig with_connect_timeout(io::LinkConfig c) {
  c.reply_timeout_s = std::max(c.reply_timeout_s, kConnectPingTimeout_s);
  c.max_attempts = 1;
  return c;
}

}  // namespace

LinkChannel::LinkChannel(const std::string& port, int baud, Log log, double connect_timeout_s, io::LinkConfig link,
                         ReconnectParams reconnect)
    : port_(port, baud), robot_(port_, link), log_(std::move(log)), params_(reconnect) {
  // Connecting: pings with a longer reply window than the run's, until the
  // firmware answers or connect_timeout_s has passed.
  io::LinkRobot probe(port_, with_connect_timeout(link));
  const double deadline = steady_s() + connect_timeout_s;
  bool answered = false;
  while (!answered && steady_s() < deadline) {
    try {
      probe.ping();
      answered = true;
    } catch (const std::runtime_error&) {
    }
  }
  if (!answered) {
    throw InputError("serial port '" + port + "' at " + std::to_string(baud) + " bit/s: no robot firmware answered within " +
                     seconds(connect_timeout_s) + " (wrong port or baud rate, firmware not flashed, robot off?)");
  }
  try {
    robot_.stop();
  } catch (const std::runtime_error& e) {
    throw InputError("serial port '" + port + "': the robot answered a ping but not STOP: " + e.what());
  }
  baseline_status();
}

std::uint64_t LinkChannel::frames_sent() const { return robot_.stats().requests + robot_.stats().retries; }

void LinkChannel::baseline_status() {
  try {
    frames_ok_ = robot_.status().frames_ok;
    frames_sent_at_ = frames_sent();
  } catch (const std::runtime_error&) {
    frames_sent_at_ = frames_sent();  // compared next time from what the firmware says then
  }
  next_status_s_ = steady_s() + params_.status_period_s;
}

template <class F>
bool LinkChannel::guarded(const char* what, F&& call) {
  if (!up_) return false;
  try {
    call();
    return true;
  } catch (const InputError&) {
    throw;  // a bad value is a bug above, not a link fault
  } catch (const io::LinkError& e) {
    ++stats_.link_failures;
    lost(std::string(what) + ": " + e.what());
  } catch (const std::runtime_error& e) {
    lost(std::string(what) + ": " + e.what());
  }
  return false;
}

void LinkChannel::lost(const std::string& why) {
  up_ = false;
  ++stats_.link_drops;
  down_since_s_ = steady_s();
  backoff_s_ = params_.first_backoff_s;
  next_attempt_s_ = down_since_s_ + backoff_s_;
  attempts_ = 0;
  log_("link lost (" + why + "); the firmware's failsafe stops the motors within 0.3 s; reconnecting to " +
       port_.path());
}

bool LinkChannel::reconnect(double now_s) {
  if (up_) return true;
  if (now_s < next_attempt_s_) return false;
  ++attempts_;
  try {
    robot_.stop();
  } catch (const std::runtime_error&) {
    backoff_s_ = std::min(2.0 * backoff_s_, params_.max_backoff_s);
    next_attempt_s_ = steady_s() + backoff_s_;
    return false;
  }
  up_ = true;
  ++stats_.reconnects;
  log_("link back after " + seconds(steady_s() - down_since_s_) + " (" + std::to_string(attempts_) +
       " attempts); robot stopped, resuming");
  baseline_status();
  return true;
}

void LinkChannel::check(double now_s) {
  if (!up_ || now_s < next_status_s_) return;
  next_status_s_ = now_s + params_.status_period_s;
  rp_status_t st{};
  if (!guarded("GET_STATUS", [&] { st = robot_.status(); })) return;
  const auto advanced = static_cast<std::uint16_t>(st.frames_ok - frames_ok_);
  const std::uint64_t sent = frames_sent() - frames_sent_at_;
  if (advanced > sent) {
    ++stats_.firmware_resets;
    log_("firmware restarted (its frame counter went from " + std::to_string(frames_ok_) + " to " +
         std::to_string(st.frames_ok) + " while " + std::to_string(sent) + " frames were sent); resynchronised");
  }
  frames_ok_ = st.frames_ok;
  frames_sent_at_ = frames_sent();
}

bool LinkChannel::keepalive() { return guarded("HEARTBEAT", [&] { robot_.keepalive(); }); }

bool LinkChannel::failsafe_active() {
  rp_status_t st{};
  if (!guarded("GET_STATUS", [&] { st = robot_.status(); })) return false;
  const bool on = (st.faults & RP_FAULT_FAILSAFE) != 0;
  if (on) stats_.failsafe_seen = true;
  return on;
}

std::optional<LineSensorReadings> LinkChannel::read_sensors() {
  LineSensorReadings s{};
  if (!guarded("READ_SENSORS", [&] { s = robot_.read_line_sensors(); })) return std::nullopt;
  return s;
}

bool LinkChannel::command(const robot::Command& cmd, double) {
  if (!guarded("SET_WHEELS", [&] { robot_.set_wheels(cmd.left, cmd.right); })) return false;
  ++stats_.commands;
  if (!cmd.fire) return true;
  if (!guarded("FIRE", [&] { robot_.fire(); })) return false;
  ++stats_.shots;
  return true;
}

bool LinkChannel::stop() {
  if (!guarded("STOP", [&] { robot_.stop(); })) return false;
  ++stats_.commands;
  return true;
}

ChannelStats LinkChannel::stats() const {
  ChannelStats s = stats_;
  s.retries = robot_.stats().retries;
  return s;
}

double DryChannel::last_contact_s() const { return steady_s(); }  // nothing is sent: never silent

bool DryChannel::command(const robot::Command& cmd, double t_s) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "t=%8.3f s  would command: left %+.3f right %+.3f%s", t_s, cmd.left, cmd.right,
                cmd.fire ? "  FIRE" : "");
  print_(buf);
  ++stats_.commands;
  if (cmd.fire) ++stats_.shots;
  return true;
}

bool DryChannel::stop() {
  print_("would command: STOP");
  ++stats_.commands;
  return true;
}

}  // namespace robocop::run
