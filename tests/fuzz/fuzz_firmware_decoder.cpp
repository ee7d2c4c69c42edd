// libFuzzer: the firmware's protocol handler (firmware/fw_link.c) compiled
// for the host. Arbitrary bytes, with the first byte of each 8 advancing a
// fake millisecond clock, go through fw_link_rx/fw_link_poll; the hooks check
// that every executed wheel command is in range and every reply the firmware
// sends is one valid frame.
// fuzz-links: robocop_fw_link_host
#include <cstddef>
#include <cstdint>
#include <cstdlib>

extern "C" {
#include "fw_link.h"
}

namespace {
int replies_in_flight = 0;
}

extern "C" {
void fw_hw_set_wheels(int16_t l, int16_t r) {
  if (l < -RP_WHEEL_MAX || l > RP_WHEEL_MAX || r < -RP_WHEEL_MAX || r > RP_WHEEL_MAX) std::abort();
}
void fw_hw_fire(void) {}
void fw_hw_read_sensors(uint16_t out[RP_SENSOR_COUNT]) {
  for (unsigned i = 0; i < RP_SENSOR_COUNT; ++i) out[i] = static_cast<uint16_t>(i * 200);
}
uint16_t fw_hw_rx_overruns(void) { return 3; }
void fw_hw_send(const uint8_t* p, uint8_t n) {
  rp_decoder_t d;
  rp_decoder_init(&d);
  rp_frame_t f;
  int frames = 0;
  for (uint8_t i = 0; i < n; ++i) {
    const rp_dec_result_t r = rp_decoder_push(&d, p[i], &f);
    if (r == RP_DEC_FRAME) ++frames;
    if (r != RP_DEC_FRAME && r != RP_DEC_NONE) std::abort();
  }
  if (frames != 1 || p[n - 1] != 0) std::abort();
  ++replies_in_flight;
}
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fw_link_t link;
  std::uint16_t now = 0;
  fw_link_init(&link, now);
  for (std::size_t i = 0; i < size; ++i) {
    if (i % 8 == 0) now = static_cast<std::uint16_t>(now + (data[i] & 0x3F));
    fw_link_rx(&link, data[i], now);
    fw_link_poll(&link, now);
  }
  replies_in_flight = 0;
  return 0;
}
