/* Messages of the robocop wire protocol, C99, shared by firmware and host.
 *
 * Every message is one frame (rp_frame.h) whose type byte is an RP_T_* value
 * and whose payload is the packed little-endian layout below (see
 * docs/protocol.md). The packed structs document the layouts; their sizes are
 * checked at compile time, and rp_msg_pack/rp_msg_unpack convert field by
 * field, so host byte order does not matter. rp_msg_unpack rejects unknown
 * types, wrong lengths and out-of-range values (wheel command outside
 * [-1000, 1000] per mille, sensor reading above 1023). */
#ifndef ROBOCOP_RP_MSG_H
#define ROBOCOP_RP_MSG_H

#include <stddef.h>
#include <stdint.h>

#include "rp_frame.h"

#ifdef __cplusplus
extern "C" {
#endif

enum {
  /* host -> robot */
  RP_T_PING = 0x01,        /* rp_ping_t; answered by PONG with the same nonce */
  RP_T_SET_WHEELS = 0x10,  /* rp_set_wheels_t; answered by ACK */
  RP_T_STOP = 0x11,        /* empty; answered by ACK */
  RP_T_FIRE = 0x12,        /* empty; answered by ACK; one shooter pulse */
  RP_T_READ_SENSORS = 0x13,/* empty; answered by SENSORS */
  RP_T_HEARTBEAT = 0x14,   /* empty; keeps the failsafe fed; answered by ACK */
  RP_T_GET_STATUS = 0x15,  /* empty; answered by STATUS */
  /* robot -> host (seq = seq of the request answered) */
  RP_T_PONG = 0x81,        /* rp_ping_t */
  RP_T_ACK = 0x82,         /* rp_ack_t */
  RP_T_NACK = 0x83,        /* rp_ack_t */
  RP_T_SENSORS = 0x84,     /* rp_sensors_t */
  RP_T_STATUS = 0x85       /* rp_status_t */
};

/* ack/nack status codes */
enum {
  RP_ST_OK = 0,
  RP_ST_DUPLICATE = 1,    /* same seq as the last executed command: acked, not re-executed */
  RP_ST_BAD_LENGTH = 2,
  RP_ST_BAD_VALUE = 3,
  RP_ST_UNKNOWN_TYPE = 4
};

/* fault flags in rp_status_t.faults */
enum {
  RP_FAULT_FAILSAFE = 0x01,   /* motors stopped: no valid frame for 300 ms */
  RP_FAULT_RX_OVERRUN = 0x02  /* receive ring buffer overflowed since boot */
};

#define RP_WHEEL_MAX 1000   /* set-wheels unit: per mille of full PWM duty */
#define RP_SENSOR_MAX 1023u /* 10-bit ADC */
#define RP_SENSOR_COUNT 5u

#if defined(__GNUC__)
#define RP_PACKED __attribute__((packed))
#else
#define RP_PACKED
#endif

typedef struct RP_PACKED { uint16_t nonce; } rp_ping_t;
typedef struct RP_PACKED { int16_t left; int16_t right; } rp_set_wheels_t; /* per mille */
typedef struct RP_PACKED { uint8_t seq; uint8_t status; } rp_ack_t;
typedef struct RP_PACKED { uint16_t value[RP_SENSOR_COUNT]; } rp_sensors_t; /* 0..1023 */
typedef struct RP_PACKED {
  uint8_t faults;          /* RP_FAULT_* */
  uint16_t frames_ok;      /* valid frames received (wraps) */
  uint16_t crc_errors;     /* frames dropped for a CRC mismatch */
  uint16_t format_errors;  /* frames dropped for bad COBS / length / overlong */
  uint16_t rx_overruns;    /* bytes lost because the receive ring was full */
} rp_status_t;

/* C11 _Static_assert, accepted by gcc/clang in C99 mode as an extension. */
#if defined(__cplusplus)
#define RP_STATIC_ASSERT(c, m) static_assert(c, m)
#else
#define RP_STATIC_ASSERT(c, m) __extension__ _Static_assert(c, m)
#endif
RP_STATIC_ASSERT(sizeof(rp_ping_t) == 2, "ping layout");
RP_STATIC_ASSERT(sizeof(rp_set_wheels_t) == 4, "set_wheels layout");
RP_STATIC_ASSERT(sizeof(rp_ack_t) == 2, "ack layout");
RP_STATIC_ASSERT(sizeof(rp_sensors_t) == 10, "sensors layout");
RP_STATIC_ASSERT(sizeof(rp_status_t) == 9, "status layout");
/* The whole set-wheels command must fit in 12 bytes on the wire. */
RP_STATIC_ASSERT(RP_HEADER_LEN + sizeof(rp_set_wheels_t) + RP_CRC_LEN + 1u + 1u <= 12u,
                 "set_wheels wire size");

typedef struct {
  uint8_t type;
  union {
    rp_ping_t ping;
    rp_set_wheels_t set_wheels;
    rp_ack_t ack;
    rp_sensors_t sensors;
    rp_status_t status;
  } u;
} rp_msg_t;

/* Payload length of a message type, or -1 for an unknown type. */
int rp_msg_payload_len(uint8_t type);

/* Serialises msg's payload into out (>= RP_MAX_PAYLOAD bytes); returns its
 * length or -1 for an unknown type. Values are not range-checked here. */
int rp_msg_pack(const rp_msg_t *msg, uint8_t *out);

/* Parses a received frame into *msg. Returns RP_ST_OK, or RP_ST_UNKNOWN_TYPE,
 * RP_ST_BAD_LENGTH, RP_ST_BAD_VALUE. */
uint8_t rp_msg_unpack(const rp_frame_t *frame, rp_msg_t *msg);

/* pack + rp_frame_encode; returns bytes written (with delimiter) or 0. */
size_t rp_msg_encode(uint8_t seq, const rp_msg_t *msg, uint8_t *out, size_t cap);

#ifdef __cplusplus
}
#endif

#endif
