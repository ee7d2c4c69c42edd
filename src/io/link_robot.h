// io::Robot over the robocop wire protocol on any ByteLink.
//
// Every call is one request frame with a fresh sequence number (starting
// from the link clock's milliseconds, mod 256), answered by
// the firmware with the same seq. If no valid answer arrives within
// reply_timeout_s (on the link's clock) the identical frame is sent again,
// up to max_attempts in all; the firmware acknowledges a repeated command
// without executing it twice (RP_ST_DUPLICATE), so a retried fire() shoots
// once. Answers with another seq (late answers to an abandoned request) and
// frames failing CRC are discarded and counted. When every attempt fails, or
// the firmware NACKs, the call throws LinkError (a std::runtime_error); the
// link stays usable and the next call starts afresh.
// keepalive() sends a HEARTBEAT when nothing was sent for heartbeat_period_s,
// so that the firmware's 300 ms failsafe is fed while the caller is idle;
// call it from the control loop. Wheel duties must be finite and in [-1, 1]
// (InputError otherwise) and are sent in per mille, rounded to nearest.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>

#include "io/byte_link.h"
#include "io/robot.h"
#include "protocol/rp_msg.h"

namespace robocop::io {

class LinkError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct LinkConfig {
  double reply_timeout_s = 0.03;
  int max_attempts = 4;
  double heartbeat_period_s = 0.1;
};

struct LinkStats {
  std::uint64_t requests = 0;
  std::uint64_t retries = 0;        // frames sent again after a timeout
  std::uint64_t failures = 0;       // requests that threw LinkError
  std::uint64_t duplicates = 0;     // ACKs with RP_ST_DUPLICATE
  std::uint64_t bad_frames = 0;     // received frames failing CRC/format
  std::uint64_t stale_replies = 0;  // valid replies for another seq or of the wrong type
  std::uint64_t heartbeats = 0;
};

class LinkRobot final : public Robot {
public:
  explicit LinkRobot(ByteLink& link, LinkConfig config = {});

  void set_wheels(double left, double right) override;
  void stop() override;
  void fire() override;
  LineSensorReadings read_line_sensors() override;

  // Round trip with a nonce; returns the round-trip time [s] on the link clock.
  double ping();
  rp_status_t status();
  void heartbeat();
  // Sends a heartbeat if nothing was sent for heartbeat_period_s.
  void keepalive();

  const LinkStats& stats() const { return stats_; }
  // When the last frame was written (link clock): the firmware's failsafe
  // counts from about then.
  double last_sent_s() const { return last_sent_s_; }
  const LinkConfig& config() const { return config_; }

private:
  rp_msg_t transact(const rp_msg_t& request, std::initializer_list<std::uint8_t> reply_types);
  void command(const rp_msg_t& request);

  ByteLink& link_;
  LinkConfig config_;
  LinkStats stats_;
  rp_decoder_t decoder_;
  std::uint8_t next_seq_ = 0;
  std::uint16_t next_nonce_ = 1;
  double last_sent_s_ = -1e9;
};

}  // namespace robocop::io
