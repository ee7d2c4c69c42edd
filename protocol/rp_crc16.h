/* CRC-16/MCRF4XX: poly 0x1021 reflected (0x8408), init 0xFFFF, no final XOR.
 *
 * This is exactly avr-libc's _crc_ccitt_update() started from 0xFFFF (and
 * MAVLink's X.25 CRC): "123456789" -> 0x6F91. On the AVR the avr-libc inline
 * assembly is used; on the host a bitwise reference implementation that the
 * unit tests check against the published check value. */
#ifndef ROBOCOP_RP_CRC16_H
#define ROBOCOP_RP_CRC16_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define RP_CRC16_INIT 0xFFFFu

uint16_t rp_crc16_update(uint16_t crc, uint8_t byte);
uint16_t rp_crc16(const uint8_t *data, size_t len);

#ifdef __cplusplus
}
#endif

#endif
