// libFuzzer: the host side of the wire protocol. Arbitrary bytes go through
// the incremental frame decoder and message parser; every delivered frame
// must have a consistent length and re-encode to a frame that decodes to the
// same content, and every accepted message must re-pack to the same payload.
// fuzz-links: robocop_protocol
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "protocol/rp_msg.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rp_decoder_t d;
  rp_decoder_init(&d);
  for (std::size_t i = 0; i <= size; ++i) {
    rp_frame_t f;
    const std::uint8_t byte = i < size ? data[i] : 0;  // a final delimiter closes the last frame
    if (rp_decoder_push(&d, byte, &f) != RP_DEC_FRAME) continue;
    if (f.len > RP_MAX_PAYLOAD) std::abort();
    std::uint8_t wire[RP_MAX_WIRE];
    const std::size_t n = rp_frame_encode(f.seq, f.type, f.payload, f.len, wire, sizeof wire);
    if (n == 0) std::abort();
    rp_decoder_t d2;
    rp_decoder_init(&d2);
    rp_frame_t g;
    int frames = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (rp_decoder_push(&d2, wire[k], &g) == RP_DEC_FRAME) ++frames;
    }
    if (frames != 1 || g.seq != f.seq || g.type != f.type || g.len != f.len ||
        std::memcmp(g.payload, f.payload, f.len) != 0) {
      std::abort();
    }
    rp_msg_t m;
    if (rp_msg_unpack(&f, &m) == RP_ST_OK) {
      std::uint8_t p[RP_MAX_PAYLOAD];
      const int len = rp_msg_pack(&m, p);
      if (len != f.len || std::memcmp(p, f.payload, f.len) != 0) std::abort();
    }
  }
  // COBS primitives on raw input too.
  std::uint8_t out[600];
  (void)rp_cobs_decode(data, size, out, sizeof out);
  return 0;
}
