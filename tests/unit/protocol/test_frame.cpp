// COBS and frame decoder: round trips, resynchronisation, bounds.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "protocol/rp_frame.h"

namespace {

std::vector<std::uint8_t> encode(std::uint8_t seq, std::uint8_t type,
                                 const std::vector<std::uint8_t>& payload) {
  std::vector<std::uint8_t> out(RP_MAX_WIRE);
  const std::size_t n = rp_frame_encode(seq, type, payload.data(),
                                        static_cast<std::uint8_t>(payload.size()), out.data(), out.size());
  out.resize(n);
  return out;
}

struct Feed {
  std::vector<rp_frame_t> frames;
  int crc = 0, format = 0, overlong = 0;
};

Feed feed(rp_decoder_t& d, const std::vector<std::uint8_t>& bytes) {
  Feed f;
  for (std::uint8_t b : bytes) {
    rp_frame_t fr{};
    switch (rp_decoder_push(&d, b, &fr)) {
      case RP_DEC_FRAME: f.frames.push_back(fr); break;
      case RP_DEC_ERR_CRC: ++f.crc; break;
      case RP_DEC_ERR_FORMAT: ++f.format; break;
      case RP_DEC_ERR_OVERLONG: ++f.overlong; break;
      case RP_DEC_NONE: break;
    }
  }
  return f;
}

}  // namespace

TEST(Cobs, RoundTripsPatternsWithZeros) {
  std::mt19937 rng(7);
  for (int len = 0; len <= 300; ++len) {
    std::vector<std::uint8_t> in(static_cast<std::size_t>(len));
    for (auto& b : in) b = static_cast<std::uint8_t>(rng() % 4 == 0 ? 0 : rng() % 256);
    std::vector<std::uint8_t> enc(static_cast<std::size_t>(len) + len / 254 + 2);
    const std::size_t n = rp_cobs_encode(in.data(), in.size(), enc.data(), enc.size());
    ASSERT_GT(n, 0u) << "len " << len;
    for (std::size_t i = 0; i < n; ++i) ASSERT_NE(enc[i], 0) << "zero in encoding, len " << len;
    std::vector<std::uint8_t> dec(in.size() + 1);
    const int m = rp_cobs_decode(enc.data(), n, dec.data(), dec.size());
    ASSERT_EQ(m, len);
    dec.resize(static_cast<std::size_t>(m));
    EXPECT_EQ(dec, in);
  }
}

TEST(Cobs, EncodeRefusesSmallBuffer) {
  const std::uint8_t in[4] = {1, 0, 2, 3};
  std::uint8_t out[4];
  EXPECT_EQ(rp_cobs_encode(in, 4, out, 4), 0u);  // needs 5
  std::uint8_t out5[5];
  EXPECT_EQ(rp_cobs_encode(in, 4, out5, 5), 5u);
}

TEST(Frame, RoundTripAllLengths) {
  for (std::uint8_t len = 0; len <= RP_MAX_PAYLOAD; ++len) {
    std::vector<std::uint8_t> p(len);
    for (std::uint8_t i = 0; i < len; ++i) p[i] = static_cast<std::uint8_t>(i * 37);  // includes 0
    const auto wire = encode(static_cast<std::uint8_t>(200 + len), 0x42, p);
    ASSERT_EQ(wire.size(), RP_HEADER_LEN + RP_CRC_LEN + len + 2u);
    rp_decoder_t d;
    rp_decoder_init(&d);
    const Feed f = feed(d, wire);
    ASSERT_EQ(f.frames.size(), 1u);
    EXPECT_EQ(f.frames[0].seq, 200 + len);
    EXPECT_EQ(f.frames[0].type, 0x42);
    ASSERT_EQ(f.frames[0].len, len);
    EXPECT_EQ(std::vector<std::uint8_t>(f.frames[0].payload, f.frames[0].payload + len), p);
  }
}

TEST(Frame, EncodeRejectsTooLongPayload) {
  std::uint8_t p[RP_MAX_PAYLOAD + 1] = {};
  std::uint8_t out[64];
  EXPECT_EQ(rp_frame_encode(0, 1, p, RP_MAX_PAYLOAD + 1, out, sizeof out), 0u);
}

TEST(Decoder, ResyncsAfterGarbageAndIgnoresEmptyFrames) {
  std::vector<std::uint8_t> bytes = {0x13, 0x99, 0x42, 0x00, 0x00, 0x00};
  const auto a = encode(1, 0x10, {1, 2, 3, 4});
  const auto b = encode(2, 0x11, {});
  bytes.insert(bytes.end(), a.begin(), a.end());
  bytes.push_back(0x00);
  bytes.insert(bytes.end(), b.begin(), b.end());
  rp_decoder_t d;
  rp_decoder_init(&d);
  const Feed f = feed(d, bytes);
  ASSERT_EQ(f.frames.size(), 2u);
  EXPECT_EQ(f.frames[0].seq, 1);
  EXPECT_EQ(f.frames[1].seq, 2);
  EXPECT_EQ(f.crc + f.format, 1);  // the garbage prefix
}

TEST(Decoder, OverlongInputReportedOnceThenRecovers) {
  std::vector<std::uint8_t> bytes(200, 0x55);
  bytes.push_back(0x00);
  const auto a = encode(9, 0x12, {});
  bytes.insert(bytes.end(), a.begin(), a.end());
  rp_decoder_t d;
  rp_decoder_init(&d);
  const Feed f = feed(d, bytes);
  EXPECT_EQ(f.overlong, 1);
  ASSERT_EQ(f.frames.size(), 1u);
  EXPECT_EQ(f.frames[0].seq, 9);
}

TEST(Decoder, TruncatedFrameRejected) {
  auto a = encode(3, 0x10, {1, 2, 3, 4});
  for (std::size_t cut = 1; cut + 1 < a.size(); ++cut) {
    std::vector<std::uint8_t> t(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(cut));
    t.push_back(0x00);
    rp_decoder_t d;
    rp_decoder_init(&d);
    EXPECT_TRUE(feed(d, t).frames.empty()) << "cut at " << cut;
  }
}
