/* Framing of the robocop wire protocol (host <-> AVR), C99, no malloc.
 *
 * A frame on the wire is COBS(raw) followed by one 0x00 delimiter, where
 *   raw = seq:u8 | type:u8 | len:u8 | payload[len] | crc16:u16 little-endian
 * and crc16 is CRC-16/MCRF4XX over seq, type, len and payload.
 * COBS guarantees no 0x00 inside a frame, so a receiver that lost bytes
 * resynchronises at the next delimiter. The decoder is incremental (one byte
 * per call), keeps at most RP_MAX_ENCODED bytes of state and never reads or
 * writes outside its buffers whatever bytes it is fed; a frame is delivered
 * only if its COBS structure, its length field and its CRC all agree.
 * Frames of up to 16 bytes on the wire detect every 1- and 2-bit error
 * (checked exhaustively by tests/unit/protocol). */
#ifndef ROBOCOP_RP_FRAME_H
#define ROBOCOP_RP_FRAME_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define RP_HEADER_LEN 3u
#define RP_CRC_LEN 2u
#define RP_MAX_PAYLOAD 16u
#define RP_MAX_RAW (RP_HEADER_LEN + RP_MAX_PAYLOAD + RP_CRC_LEN)
/* COBS adds one code byte per started 254-byte block; raw frames are < 254. */
#define RP_MAX_ENCODED (RP_MAX_RAW + 1u)
/* Largest frame on the wire, delimiter included. */
#define RP_MAX_WIRE (RP_MAX_ENCODED + 1u)
#define RP_DELIMITER 0x00u

typedef struct {
  uint8_t seq;
  uint8_t type;
  uint8_t len;
  uint8_t payload[RP_MAX_PAYLOAD];
} rp_frame_t;

typedef enum {
  RP_DEC_NONE = 0,       /* byte consumed, no frame ended */
  RP_DEC_FRAME = 1,      /* a valid frame was written to *out */
  RP_DEC_ERR_CRC = 2,    /* well-formed frame whose CRC did not match */
  RP_DEC_ERR_FORMAT = 3, /* bad COBS structure or length field / too short */
  RP_DEC_ERR_OVERLONG = 4 /* more than RP_MAX_ENCODED bytes before a delimiter */
} rp_dec_result_t;

typedef struct {
  uint8_t buf[RP_MAX_ENCODED];
  uint8_t n;        /* bytes in buf */
  uint8_t overlong; /* 1: discarding until the next delimiter */
} rp_decoder_t;

void rp_decoder_init(rp_decoder_t *d);

/* Feeds one received byte. Returns RP_DEC_FRAME when `byte` was the delimiter
 * closing a valid frame (then *out holds it), an RP_DEC_ERR_* when it closed a
 * bad one (RP_DEC_ERR_OVERLONG is reported once, at the closing delimiter),
 * RP_DEC_NONE otherwise. Empty frames (two delimiters in a row) are ignored. */
rp_dec_result_t rp_decoder_push(rp_decoder_t *d, uint8_t byte, rp_frame_t *out);

/* Encodes a frame into out (capacity cap) and returns the number of bytes
 * written including the trailing delimiter, or 0 if len > RP_MAX_PAYLOAD or
 * cap is too small. */
size_t rp_frame_encode(uint8_t seq, uint8_t type, const uint8_t *payload, uint8_t len,
                       uint8_t *out, size_t cap);

/* COBS primitives, exposed for tests. rp_cobs_decode returns the decoded
 * length or -1 for an invalid encoding or when the result exceeds cap. */
size_t rp_cobs_encode(const uint8_t *in, size_t len, uint8_t *out, size_t cap);
int rp_cobs_decode(const uint8_t *in, size_t len, uint8_t *out, size_t cap);

#ifdef __cplusplus
}
#endif

#endif
