// Exhaustive error detection: every 1-bit and every 2-bit error in every
// sample frame of at most 16 bytes on the wire (delimiter included) must make
// the decoder deliver no frame at all. The corrupted bytes are followed by an
// extra delimiter so that a frame whose own delimiter was hit still ends.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <vector>

#include "msg_samples.h"

namespace {

int frames_decoded(const std::vector<std::uint8_t>& wire) {
  rp_decoder_t d;
  rp_decoder_init(&d);
  rp_frame_t f;
  int n = 0;
  for (std::uint8_t b : wire) n += rp_decoder_push(&d, b, &f) == RP_DEC_FRAME;
  n += rp_decoder_push(&d, 0, &f) == RP_DEC_FRAME;
  return n;
}

std::vector<std::vector<std::uint8_t>> sample_wires(std::size_t max_len) {
  std::vector<std::vector<std::uint8_t>> out;
  std::uint8_t seq = 0;
  for (const rp_msg_t& m : robocop::test::sample_messages()) {
    std::vector<std::uint8_t> w(RP_MAX_WIRE);
    w.resize(rp_msg_encode(seq, &m, w.data(), w.size()));
    seq = static_cast<std::uint8_t>(seq + 41);
    if (w.size() <= max_len) out.push_back(w);
  }
  return out;
}

}  // namespace

TEST(BitErrors, EverySingleBitErrorRejected) {
  const auto wires = sample_wires(16);
  ASSERT_GE(wires.size(), 25u);
  long tried = 0, accepted = 0;
  for (const auto& w : wires) {
    ASSERT_EQ(frames_decoded(w), 1);
    for (std::size_t bit = 0; bit < w.size() * 8; ++bit) {
      auto c = w;
      c[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
      ++tried;
      accepted += frames_decoded(c);
    }
  }
  EXPECT_EQ(accepted, 0) << "of " << tried << " corrupted frames";
}

TEST(BitErrors, EveryDoubleBitErrorRejected) {
  const auto wires = sample_wires(16);
  long tried = 0, accepted = 0;
  for (const auto& w : wires) {
    const std::size_t bits = w.size() * 8;
    for (std::size_t a = 0; a < bits; ++a) {
      for (std::size_t b = a + 1; b < bits; ++b) {
        auto c = w;
        c[a / 8] ^= static_cast<std::uint8_t>(1u << (a % 8));
        c[b / 8] ^= static_cast<std::uint8_t>(1u << (b % 8));
        ++tried;
        const int n = frames_decoded(c);
        accepted += n;
        if (n) ADD_FAILURE() << "bits " << a << "," << b << " accepted, frame size " << w.size();
        if (accepted > 5) return;
      }
    }
  }
  EXPECT_EQ(accepted, 0) << "of " << tried << " corrupted frames";
  RecordProperty("double_bit_patterns", static_cast<int>(tried));
}

// Frames longer than 16 bytes (SENSORS is 17) are not covered by the
// guarantee; measure them too so a regression is visible.
TEST(BitErrors, LongerFramesSingleBitErrorsRejected) {
  const auto wires = sample_wires(RP_MAX_WIRE);
  long accepted = 0;
  for (const auto& w : wires) {
    for (std::size_t bit = 0; bit < w.size() * 8; ++bit) {
      auto c = w;
      c[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
      accepted += frames_decoded(c);
    }
  }
  EXPECT_EQ(accepted, 0);
}

// Random raw frames of every payload length that keeps the frame within 16
// wire bytes (payload 0..9), with random seq, type and payload bytes (a
// quarter of them zero, to exercise COBS), under every 2-bit error.
TEST(BitErrors, RandomFramesEveryDoubleBitErrorRejected) {
  std::mt19937 rng(20240611);
  long tried = 0, accepted = 0;
  for (std::uint8_t len = 0; len + 7u <= 16u; ++len) {
    for (int k = 0; k < 40; ++k) {
      std::uint8_t p[RP_MAX_PAYLOAD];
      for (std::uint8_t i = 0; i < len; ++i) {
        p[i] = static_cast<std::uint8_t>(rng() % 4 == 0 ? 0 : rng() % 256);
      }
      std::vector<std::uint8_t> w(RP_MAX_WIRE);
      w.resize(rp_frame_encode(static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()), p,
                               len, w.data(), w.size()));
      ASSERT_EQ(w.size(), len + 7u);
      const std::size_t bits = w.size() * 8;
      for (std::size_t a = 0; a < bits; ++a) {
        for (std::size_t b = a; b < bits; ++b) {  // a == b: the single-bit error
          auto c = w;
          c[a / 8] ^= static_cast<std::uint8_t>(1u << (a % 8));
          if (b != a) c[b / 8] ^= static_cast<std::uint8_t>(1u << (b % 8));
          ++tried;
          accepted += frames_decoded(c);
        }
      }
    }
  }
  EXPECT_EQ(accepted, 0) << "of " << tried << " corrupted frames";
  std::printf("random frames: %ld 1/2-bit error patterns tried, %ld accepted\n", tried, accepted);
}
