// Protocol-speaking robot, see link_robot.h.
#include "io/link_robot.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/errors.h"

namespace robocop::io {
namespace {

const char* type_name(std::uint8_t t) {
  switch (t) {
    case RP_T_PING: return "PING";
    case RP_T_SET_WHEELS: return "SET_WHEELS";
    case RP_T_STOP: return "STOP";
    case RP_T_FIRE: return "FIRE";
    case RP_T_READ_SENSORS: return "READ_SENSORS";
    case RP_T_HEARTBEAT: return "HEARTBEAT";
    case RP_T_GET_STATUS: return "GET_STATUS";
    default: return "?";
  }
}

std::int16_t per_mille(double duty, const char* which) {
  if (!std::isfinite(duty) || duty < -1.0 || duty > 1.0) {
    throw InputError(std::string("set_wheels: ") + which + " duty " + std::to_string(duty) +
                     " is not a finite value in [-1, 1]");
  }
  return static_cast<std::int16_t>(std::lround(duty * RP_WHEEL_MAX));
}

rp_msg_t empty(std::uint8_t type) {
  rp_msg_t m{};
  m.type = type;
  return m;
}

}  // namespace

LinkRobot::LinkRobot(ByteLink& link, LinkConfig config) : link_(link), config_(config) {
  rp_decoder_init(&decoder_);
  // Start the sequence where the link clock says (ms), not at 0: a new host
  // session whose first command happened to repeat the seq and type of the
  // previous session's last frame would otherwise be taken for a retry.
  // Under simavr the clock starts at 0, so runs stay deterministic.
  next_seq_ = static_cast<std::uint8_t>(static_cast<long long>(std::floor(link_.now_s() * 1000.0)) & 0xFF);
  if (config_.max_attempts < 1) throw InputError("LinkConfig.max_attempts must be >= 1");
  if (!(config_.reply_timeout_s > 0.0)) throw InputError("LinkConfig.reply_timeout_s must be > 0");
}

rp_msg_t LinkRobot::transact(const rp_msg_t& request, std::initializer_list<std::uint8_t> reply_types) {
  const std::uint8_t seq = next_seq_++;
  std::array<std::uint8_t, RP_MAX_WIRE> frame{};
  const std::size_t n = rp_msg_encode(seq, &request, frame.data(), frame.size());
  if (n == 0) throw std::logic_error("LinkRobot: cannot encode message type " + std::to_string(request.type));
  ++stats_.requests;
  std::array<std::uint8_t, 64> buf{};
  for (int attempt = 0; attempt < config_.max_attempts; ++attempt) {
    if (attempt > 0) ++stats_.retries;
    link_.write(std::span<const std::uint8_t>(frame.data(), n));
    last_sent_s_ = link_.now_s();
    const double deadline = last_sent_s_ + config_.reply_timeout_s;
    for (double now = last_sent_s_; now < deadline; now = link_.now_s()) {
      const std::size_t got = link_.read(buf, deadline - now);
      for (std::size_t i = 0; i < got; ++i) {
        rp_frame_t f;
        const rp_dec_result_t r = rp_decoder_push(&decoder_, buf[i], &f);
        if (r == RP_DEC_NONE) continue;
        if (r != RP_DEC_FRAME) {
          ++stats_.bad_frames;
          continue;
        }
        rp_msg_t reply;
        if (rp_msg_unpack(&f, &reply) != RP_ST_OK || f.seq != seq) {
          ++stats_.stale_replies;
          continue;
        }
        if (reply.type == RP_T_NACK) {
          ++stats_.failures;
          rp_decoder_init(&decoder_);
          throw LinkError(std::string("robot rejected ") + type_name(request.type) + " (seq " +
                          std::to_string(seq) + "): status " + std::to_string(reply.u.ack.status));
        }
        if (std::find(reply_types.begin(), reply_types.end(), reply.type) == reply_types.end()) {
          ++stats_.stale_replies;
          continue;
        }
        if (reply.type == RP_T_ACK && reply.u.ack.status == RP_ST_DUPLICATE) ++stats_.duplicates;
        return reply;
      }
    }
  }
  ++stats_.failures;
  throw LinkError(std::string("no answer to ") + type_name(request.type) + " (seq " + std::to_string(seq) +
                  ") after " + std::to_string(config_.max_attempts) + " attempts of " +
                  std::to_string(config_.reply_timeout_s) + " s");
}

void LinkRobot::command(const rp_msg_t& request) { transact(request, {RP_T_ACK}); }

void LinkRobot::set_wheels(double left, double right) {
  rp_msg_t m = empty(RP_T_SET_WHEELS);
  m.u.set_wheels.left = per_mille(left, "left");
  m.u.set_wheels.right = per_mille(right, "right");
  command(m);
}

void LinkRobot::stop() { command(empty(RP_T_STOP)); }
void LinkRobot::fire() { command(empty(RP_T_FIRE)); }

void LinkRobot::heartbeat() {
  ++stats_.heartbeats;
  command(empty(RP_T_HEARTBEAT));
}

void LinkRobot::keepalive() {
  if (link_.now_s() - last_sent_s_ >= config_.heartbeat_period_s) heartbeat();
}

LineSensorReadings LinkRobot::read_line_sensors() {
  const rp_msg_t r = transact(empty(RP_T_READ_SENSORS), {RP_T_SENSORS});
  LineSensorReadings out{};
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = r.u.sensors.value[i];
  return out;
}

double LinkRobot::ping() {
  rp_msg_t m = empty(RP_T_PING);
  const std::uint16_t nonce = next_nonce_++;
  m.u.ping.nonce = nonce;
  const double t0 = link_.now_s();
  const rp_msg_t r = transact(m, {RP_T_PONG});
  if (r.u.ping.nonce != nonce) {
    throw LinkError("PONG nonce " + std::to_string(r.u.ping.nonce) + " does not match PING nonce " +
                    std::to_string(nonce));
  }
  return link_.now_s() - t0;
}

rp_status_t LinkRobot::status() { return transact(empty(RP_T_GET_STATUS), {RP_T_STATUS}).u.status; }

}  // namespace robocop::io
