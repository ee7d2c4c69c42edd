/* Message payload (de)serialisation, see rp_msg.h. */
#include "rp_msg.h"

static void put16(uint8_t *p, uint16_t v) {
  p[0] = (uint8_t)(v & 0xFFu);
  p[1] = (uint8_t)(v >> 8);
}

static uint16_t get16(const uint8_t *p) { return (uint16_t)(p[0] | ((uint16_t)p[1] << 8)); }

int rp_msg_payload_len(uint8_t type) {
  switch (type) {
    case RP_T_PING:
    case RP_T_PONG:
      return (int)sizeof(rp_ping_t);
    case RP_T_SET_WHEELS:
      return (int)sizeof(rp_set_wheels_t);
    case RP_T_STOP:
    case RP_T_FIRE:
    case RP_T_READ_SENSORS:
    case RP_T_HEARTBEAT:
    case RP_T_GET_STATUS:
      return 0;
    case RP_T_ACK:
    case RP_T_NACK:
      return (int)sizeof(rp_ack_t);
    case RP_T_SENSORS:
      return (int)sizeof(rp_sensors_t);
    case RP_T_STATUS:
      return (int)sizeof(rp_status_t);
    default:
      return -1;
  }
}

int rp_msg_pack(const rp_msg_t *msg, uint8_t *out) {
  uint8_t i;
  switch (msg->type) {
    case RP_T_PING:
    case RP_T_PONG:
      put16(out, msg->u.ping.nonce);
      break;
    case RP_T_SET_WHEELS:
      put16(out, (uint16_t)msg->u.set_wheels.left);
      put16(out + 2, (uint16_t)msg->u.set_wheels.right);
      break;
    case RP_T_ACK:
    case RP_T_NACK:
      out[0] = msg->u.ack.seq;
      out[1] = msg->u.ack.status;
      break;
    case RP_T_SENSORS:
      for (i = 0; i < RP_SENSOR_COUNT; ++i) put16(out + 2 * i, msg->u.sensors.value[i]);
      break;
    case RP_T_STATUS:
      out[0] = msg->u.status.faults;
      put16(out + 1, msg->u.status.frames_ok);
      put16(out + 3, msg->u.status.crc_errors);
      put16(out + 5, msg->u.status.format_errors);
      put16(out + 7, msg->u.status.rx_overruns);
      break;
    default:
      break;
  }
  return rp_msg_payload_len(msg->type);
}

static int wheel_ok(int16_t v) { return v >= -RP_WHEEL_MAX && v <= RP_WHEEL_MAX; }

uint8_t rp_msg_unpack(const rp_frame_t *frame, rp_msg_t *msg) {
  const uint8_t *p = frame->payload;
  int want = rp_msg_payload_len(frame->type);
  uint8_t i;
  if (want < 0) return RP_ST_UNKNOWN_TYPE;
  if ((int)frame->len != want) return RP_ST_BAD_LENGTH;
  msg->type = frame->type;
  switch (frame->type) {
    case RP_T_PING:
    case RP_T_PONG:
      msg->u.ping.nonce = get16(p);
      break;
    case RP_T_SET_WHEELS:
      msg->u.set_wheels.left = (int16_t)get16(p);
      msg->u.set_wheels.right = (int16_t)get16(p + 2);
      if (!wheel_ok(msg->u.set_wheels.left) || !wheel_ok(msg->u.set_wheels.right)) {
        return RP_ST_BAD_VALUE;
      }
      break;
    case RP_T_ACK:
    case RP_T_NACK:
      msg->u.ack.seq = p[0];
      msg->u.ack.status = p[1];
      break;
    case RP_T_SENSORS:
      for (i = 0; i < RP_SENSOR_COUNT; ++i) {
        msg->u.sensors.value[i] = get16(p + 2 * i);
        if (msg->u.sensors.value[i] > RP_SENSOR_MAX) return RP_ST_BAD_VALUE;
      }
      break;
    case RP_T_STATUS:
      msg->u.status.faults = p[0];
      msg->u.status.frames_ok = get16(p + 1);
      msg->u.status.crc_errors = get16(p + 3);
      msg->u.status.format_errors = get16(p + 5);
      msg->u.status.rx_overruns = get16(p + 7);
      break;
    default:
      break;
  }
  return RP_ST_OK;
}

size_t rp_msg_encode(uint8_t seq, const rp_msg_t *msg, uint8_t *out, size_t cap) {
  uint8_t payload[RP_MAX_PAYLOAD];
  int len = rp_msg_pack(msg, payload);
  if (len < 0) return 0;
  return rp_frame_encode(seq, msg->type, payload, (uint8_t)len, out, cap);
}
