// CRC-16/MCRF4XX against its published check value and a hand-derived case.
#include <gtest/gtest.h>

#include <cstring>

#include "protocol/rp_crc16.h"

TEST(Crc16, CheckValue123456789) {
  const char* s = "123456789";
  EXPECT_EQ(rp_crc16(reinterpret_cast<const std::uint8_t*>(s), std::strlen(s)), 0x6F91);
}

TEST(Crc16, EmptyIsInit) { EXPECT_EQ(rp_crc16(nullptr, 0), 0xFFFF); }

// The byte-wise formula avr-libc documents as the C equivalent of its
// _crc_ccitt_update() assembly (util/crc16.h). The host implementation must
// agree with it for every (crc, byte) pair, so host and AVR compute the same CRC.
static std::uint16_t avr_libc_ccitt_update(std::uint16_t crc, std::uint8_t data) {
  data = static_cast<std::uint8_t>(data ^ (crc & 0xFF));
  data = static_cast<std::uint8_t>(data ^ (data << 4));
  return static_cast<std::uint16_t>((((std::uint16_t)data << 8) | (crc >> 8)) ^
                                    (std::uint8_t)(data >> 4) ^ ((std::uint16_t)data << 3));
}

TEST(Crc16, EqualsAvrLibcFormulaForAllInputs) {
  int mismatches = 0;
  for (std::uint32_t crc = 0; crc <= 0xFFFF; ++crc) {
    for (std::uint32_t b = 0; b <= 0xFF; ++b) {
      const auto c = static_cast<std::uint16_t>(crc);
      const auto d = static_cast<std::uint8_t>(b);
      if (rp_crc16_update(c, d) != avr_libc_ccitt_update(c, d)) ++mismatches;
    }
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(Crc16, IncrementalEqualsBlock) {
  const std::uint8_t d[] = {1, 2, 3, 0, 255, 128, 7};
  std::uint16_t c = RP_CRC16_INIT;
  for (std::uint8_t b : d) c = rp_crc16_update(c, b);
  EXPECT_EQ(c, rp_crc16(d, sizeof d));
}
