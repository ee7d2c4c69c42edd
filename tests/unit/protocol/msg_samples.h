// Sample messages of every type, shared by the protocol tests.
#pragma once

#include <vector>

#include "protocol/rp_msg.h"

namespace robocop::test {

inline rp_msg_t msg_of(std::uint8_t type) {
  rp_msg_t m{};
  m.type = type;
  return m;
}

inline std::vector<rp_msg_t> sample_messages() {
  std::vector<rp_msg_t> v;
  for (std::uint16_t nonce : {std::uint16_t{0}, std::uint16_t{1}, std::uint16_t{0x1234}, std::uint16_t{0xFFFF}}) {
    for (std::uint8_t t : {RP_T_PING, RP_T_PONG}) {
      rp_msg_t m = msg_of(t);
      m.u.ping.nonce = nonce;
      v.push_back(m);
    }
  }
  const std::int16_t wheels[][2] = {{0, 0}, {1000, -1000}, {-1000, 1000}, {1, -1}, {256, 512}, {-257, 999}};
  for (const auto& w : wheels) {
    rp_msg_t m = msg_of(RP_T_SET_WHEELS);
    m.u.set_wheels.left = w[0];
    m.u.set_wheels.right = w[1];
    v.push_back(m);
  }
  for (std::uint8_t t : {RP_T_STOP, RP_T_FIRE, RP_T_READ_SENSORS, RP_T_HEARTBEAT, RP_T_GET_STATUS}) {
    v.push_back(msg_of(t));
  }
  for (std::uint8_t t : {RP_T_ACK, RP_T_NACK}) {
    for (std::uint8_t st : {RP_ST_OK, RP_ST_DUPLICATE, RP_ST_BAD_VALUE}) {
      rp_msg_t m = msg_of(t);
      m.u.ack.seq = static_cast<std::uint8_t>(st * 77);
      m.u.ack.status = st;
      v.push_back(m);
    }
  }
  const std::uint16_t sens[][5] = {{0, 0, 0, 0, 0}, {1023, 1023, 1023, 1023, 1023}, {1, 256, 512, 768, 1000}};
  for (const auto& s : sens) {
    rp_msg_t m = msg_of(RP_T_SENSORS);
    for (int i = 0; i < 5; ++i) m.u.sensors.value[i] = s[i];
    v.push_back(m);
  }
  {
    rp_msg_t m = msg_of(RP_T_STATUS);
    m.u.status = rp_status_t{RP_FAULT_FAILSAFE | RP_FAULT_RX_OVERRUN, 65535, 2, 300, 4};
    v.push_back(m);
    v.push_back(msg_of(RP_T_STATUS));
  }
  return v;
}

}  // namespace robocop::test
