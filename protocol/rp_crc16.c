/* CRC-16/MCRF4XX, see rp_crc16.h. */
#include "rp_crc16.h"

#ifdef __AVR__
#include <util/crc16.h>
#endif

uint16_t rp_crc16_update(uint16_t crc, uint8_t byte) {
#ifdef __AVR__
  return _crc_ccitt_update(crc, byte);
#else
  uint8_t bit;
  crc = (uint16_t)(crc ^ byte);
  for (bit = 0; bit < 8; ++bit) {
    if (crc & 1u) {
      crc = (uint16_t)((crc >> 1) ^ 0x8408u);
    } else {
      crc = (uint16_t)(crc >> 1);
    }
  }
  return crc;
#endif
}

uint16_t rp_crc16(const uint8_t *data, size_t len) {
  uint16_t crc = RP_CRC16_INIT;
  size_t i;
  for (i = 0; i < len; ++i) crc = rp_crc16_update(crc, data[i]);
  return crc;
}
