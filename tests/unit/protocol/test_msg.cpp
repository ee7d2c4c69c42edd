// Every message type round-trips through pack -> frame -> decoder -> unpack;
// malformed payloads are rejected with the right status.
#include <gtest/gtest.h>

#include <cstring>

#include "msg_samples.h"

namespace {

bool same(const rp_msg_t& a, const rp_msg_t& b) {
  if (a.type != b.type) return false;
  const int n = rp_msg_payload_len(a.type);
  std::uint8_t pa[RP_MAX_PAYLOAD], pb[RP_MAX_PAYLOAD];
  rp_msg_pack(&a, pa);
  rp_msg_pack(&b, pb);
  return std::memcmp(pa, pb, static_cast<std::size_t>(n)) == 0;
}

// Parses a hand-made frame; returns the unpack status.
std::uint8_t unpack(rp_msg_t* m, std::uint8_t type, std::initializer_list<std::uint8_t> payload) {
  rp_frame_t f{};
  f.type = type;
  f.len = static_cast<std::uint8_t>(payload.size());
  std::size_t i = 0;
  for (std::uint8_t b : payload) f.payload[i++] = b;
  return rp_msg_unpack(&f, m);
}

}  // namespace

TEST(Messages, EveryTypeRoundTrips) {
  std::uint8_t seq = 250;
  int types_seen = 0;
  std::uint32_t seen_mask[8] = {};
  for (const rp_msg_t& m : robocop::test::sample_messages()) {
    std::uint8_t wire[RP_MAX_WIRE];
    const std::size_t n = rp_msg_encode(seq, &m, wire, sizeof wire);
    ASSERT_GT(n, 0u);
    rp_decoder_t d;
    rp_decoder_init(&d);
    rp_frame_t f{};
    int frames = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (rp_decoder_push(&d, wire[i], &f) == RP_DEC_FRAME) ++frames;
    }
    ASSERT_EQ(frames, 1) << "type " << int(m.type);
    EXPECT_EQ(f.seq, seq);
    rp_msg_t back{};
    ASSERT_EQ(rp_msg_unpack(&f, &back), RP_ST_OK) << "type " << int(m.type);
    EXPECT_TRUE(same(m, back)) << "type " << int(m.type);
    if (!(seen_mask[m.type / 32] & (1u << (m.type % 32)))) ++types_seen;
    seen_mask[m.type / 32] |= 1u << (m.type % 32);
    ++seq;
  }
  EXPECT_EQ(types_seen, 12);
}

TEST(Messages, SetWheelsFitsTwelveBytesOnTheWire) {
  rp_msg_t m{};
  m.type = RP_T_SET_WHEELS;
  m.u.set_wheels = {-1000, 1000};
  std::uint8_t wire[RP_MAX_WIRE];
  const std::size_t n = rp_msg_encode(0, &m, wire, sizeof wire);
  EXPECT_EQ(n, 11u);  // 3 header + 4 payload + 2 crc + 1 COBS + 1 delimiter
}

TEST(Messages, UnpackRejectsUnknownTypeAndWrongLength) {
  rp_msg_t m{};
  EXPECT_EQ(unpack(&m, 0x7F, {}), RP_ST_UNKNOWN_TYPE);
  EXPECT_EQ(unpack(&m, RP_T_SET_WHEELS, {0, 0, 0}), RP_ST_BAD_LENGTH);
  EXPECT_EQ(unpack(&m, RP_T_STOP, {0}), RP_ST_BAD_LENGTH);
  EXPECT_EQ(unpack(&m, RP_T_PING, {}), RP_ST_BAD_LENGTH);
}

TEST(Messages, UnpackRejectsOutOfRangeValues) {
  rp_msg_t m{};
  // left = 1001 (0x03E9) is one past full scale
  EXPECT_EQ(unpack(&m, RP_T_SET_WHEELS, {0xE9, 0x03, 0, 0}), RP_ST_BAD_VALUE);
  // right = -1001 (0xFC17)
  EXPECT_EQ(unpack(&m, RP_T_SET_WHEELS, {0, 0, 0x17, 0xFC}), RP_ST_BAD_VALUE);
  // exactly +-1000 is fine
  EXPECT_EQ(unpack(&m, RP_T_SET_WHEELS, {0xE8, 0x03, 0x18, 0xFC}), RP_ST_OK);
  EXPECT_EQ(m.u.set_wheels.left, 1000);
  EXPECT_EQ(m.u.set_wheels.right, -1000);
  // a 1024 sensor reading is not 10-bit
  EXPECT_EQ(unpack(&m, RP_T_SENSORS, {0, 0, 0, 0, 0x00, 0x04, 0, 0, 0, 0}),
            RP_ST_BAD_VALUE);
}
