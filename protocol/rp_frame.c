/* Framing: COBS + delimiter + header + CRC-16/MCRF4XX, see rp_frame.h. */
#include "rp_frame.h"

#include "rp_crc16.h"

size_t rp_cobs_encode(const uint8_t *in, size_t len, uint8_t *out, size_t cap) {
  size_t o = 1;    /* next output position */
  size_t code_at = 0; /* where the current block's code byte goes */
  uint8_t code = 1;
  size_t i;
  if (cap == 0) return 0;
  for (i = 0; i < len; ++i) {
    if (in[i] == 0) {
      out[code_at] = code;
      code_at = o++;
      code = 1;
      if (o > cap) return 0;
    } else {
      if (o >= cap) return 0;
      out[o++] = in[i];
      ++code;
      if (code == 0xFF) {
        out[code_at] = code;
        code_at = o++;
        code = 1;
        if (o > cap) return 0;
      }
    }
  }
  out[code_at] = code;
  return o;
}

int rp_cobs_decode(const uint8_t *in, size_t len, uint8_t *out, size_t cap) {
  size_t i = 0;
  size_t o = 0;
  while (i < len) {
    uint8_t code = in[i++];
    uint8_t k;
    if (code == 0) return -1;
    if ((size_t)(code - 1) > len - i) return -1;
    for (k = 1; k < code; ++k) {
      if (in[i] == 0 || o >= cap) return -1;
      out[o++] = in[i++];
    }
    if (code != 0xFF && i < len) {
      if (o >= cap) return -1;
      out[o++] = 0;
    }
  }
  return (int)o;
}

void rp_decoder_init(rp_decoder_t *d) {
  d->n = 0;
  d->overlong = 0;
}

static rp_dec_result_t finish(rp_decoder_t *d, rp_frame_t *out) {
  uint8_t raw[RP_MAX_RAW];
  int n = rp_cobs_decode(d->buf, d->n, raw, sizeof raw);
  uint16_t crc;
  uint8_t i;
  d->n = 0;
  if (n < (int)(RP_HEADER_LEN + RP_CRC_LEN)) return RP_DEC_ERR_FORMAT;
  if (raw[2] > RP_MAX_PAYLOAD || (int)raw[2] != n - (int)(RP_HEADER_LEN + RP_CRC_LEN)) {
    return RP_DEC_ERR_FORMAT;
  }
  crc = rp_crc16(raw, (size_t)(n - (int)RP_CRC_LEN));
  if ((uint8_t)(crc & 0xFFu) != raw[n - 2] || (uint8_t)(crc >> 8) != raw[n - 1]) {
    return RP_DEC_ERR_CRC;
  }
  out->seq = raw[0];
  out->type = raw[1];
  out->len = raw[2];
  for (i = 0; i < out->len; ++i) out->payload[i] = raw[RP_HEADER_LEN + i];
  return RP_DEC_FRAME;
}

rp_dec_result_t rp_decoder_push(rp_decoder_t *d, uint8_t byte, rp_frame_t *out) {
  if (byte == RP_DELIMITER) {
    if (d->overlong) {
      d->overlong = 0;
      d->n = 0;
      return RP_DEC_ERR_OVERLONG;
    }
    if (d->n == 0) return RP_DEC_NONE;
    return finish(d, out);
  }
  if (d->overlong) return RP_DEC_NONE;
  if (d->n >= RP_MAX_ENCODED) {
    d->overlong = 1;
    d->n = 0;
    return RP_DEC_NONE;
  }
  d->buf[d->n++] = byte;
  return RP_DEC_NONE;
}

size_t rp_frame_encode(uint8_t seq, uint8_t type, const uint8_t *payload, uint8_t len,
                       uint8_t *out, size_t cap) {
  uint8_t raw[RP_MAX_RAW];
  uint16_t crc;
  size_t n;
  uint8_t i;
  if (len > RP_MAX_PAYLOAD) return 0;
  raw[0] = seq;
  raw[1] = type;
  raw[2] = len;
  for (i = 0; i < len; ++i) raw[RP_HEADER_LEN + i] = payload[i];
  crc = rp_crc16(raw, (size_t)(RP_HEADER_LEN + len));
  raw[RP_HEADER_LEN + len] = (uint8_t)(crc & 0xFFu);
  raw[RP_HEADER_LEN + len + 1u] = (uint8_t)(crc >> 8);
  if (cap < 1) return 0;
  n = rp_cobs_encode(raw, (size_t)(RP_HEADER_LEN + RP_CRC_LEN + len), out, cap - 1);
  if (n == 0) return 0;
  out[n] = RP_DELIMITER;
  return n + 1;
}
