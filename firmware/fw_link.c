/* Firmware protocol handler and failsafe, see fw_link.h. */
#include "fw_link.h"

static void reply(uint8_t seq, const rp_msg_t *m) {
  uint8_t out[RP_MAX_WIRE];
  size_t n = rp_msg_encode(seq, m, out, sizeof out);
  if (n > 0) fw_hw_send(out, (uint8_t)n);
}

static void reply_ack(uint8_t seq, uint8_t type, uint8_t status) {
  rp_msg_t m;
  m.type = type;
  m.u.ack.seq = seq;
  m.u.ack.status = status;
  reply(seq, &m);
}

static int effectful(uint8_t type) {
  return type == RP_T_SET_WHEELS || type == RP_T_STOP || type == RP_T_FIRE;
}

void fw_link_init(fw_link_t *l, uint16_t now_ms) {
  rp_decoder_init(&l->dec);
  l->prev_valid = 0;
  l->prev_seq = 0;
  l->prev_type = 0;
  l->failsafe = 1; /* no frame yet: motors stay stopped */
  l->last_frame_ms = now_ms;
  l->frames_ok = 0;
  l->crc_errors = 0;
  l->format_errors = 0;
}

static void execute(fw_link_t *l, const rp_frame_t *f, uint16_t now_ms) {
  rp_msg_t m;
  uint8_t st = rp_msg_unpack(f, &m);
  uint8_t dup = l->prev_valid && l->prev_seq == f->seq && l->prev_type == f->type;
  l->prev_valid = 1;
  l->prev_seq = f->seq;
  l->prev_type = f->type;
  if (st != RP_ST_OK) {
    reply_ack(f->seq, RP_T_NACK, st);
    return;
  }
  l->last_frame_ms = now_ms;
  if (dup && effectful(m.type)) {
    reply_ack(f->seq, RP_T_ACK, RP_ST_DUPLICATE);
    return;
  }
  switch (m.type) {
    case RP_T_SET_WHEELS:
      fw_hw_set_wheels(m.u.set_wheels.left, m.u.set_wheels.right);
      l->failsafe = 0;
      reply_ack(f->seq, RP_T_ACK, RP_ST_OK);
      break;
    case RP_T_STOP:
      fw_hw_set_wheels(0, 0);
      l->failsafe = 0;
      reply_ack(f->seq, RP_T_ACK, RP_ST_OK);
      break;
    case RP_T_FIRE:
      fw_hw_fire();
      reply_ack(f->seq, RP_T_ACK, RP_ST_OK);
      break;
    case RP_T_HEARTBEAT:
      reply_ack(f->seq, RP_T_ACK, RP_ST_OK);
      break;
    case RP_T_PING:
      m.type = RP_T_PONG;
      reply(f->seq, &m);
      break;
    case RP_T_READ_SENSORS: {
      uint16_t v[RP_SENSOR_COUNT];
      uint8_t i;
      fw_hw_read_sensors(v);
      m.type = RP_T_SENSORS;
      for (i = 0; i < RP_SENSOR_COUNT; ++i) m.u.sensors.value[i] = v[i];
      reply(f->seq, &m);
      break;
    }
    case RP_T_GET_STATUS: {
      uint16_t overruns = fw_hw_rx_overruns();
      m.type = RP_T_STATUS;
      m.u.status.faults = (uint8_t)((l->failsafe ? RP_FAULT_FAILSAFE : 0) |
                                    (overruns ? RP_FAULT_RX_OVERRUN : 0));
      m.u.status.frames_ok = l->frames_ok;
      m.u.status.crc_errors = l->crc_errors;
      m.u.status.format_errors = l->format_errors;
      m.u.status.rx_overruns = overruns;
      reply(f->seq, &m);
      break;
    }
    default: /* answers (PONG, ACK, ...) are not requests */
      reply_ack(f->seq, RP_T_NACK, RP_ST_UNKNOWN_TYPE);
      break;
  }
}

void fw_link_rx(fw_link_t *l, uint8_t byte, uint16_t now_ms) {
  rp_frame_t f;
  switch (rp_decoder_push(&l->dec, byte, &f)) {
    case RP_DEC_FRAME:
      ++l->frames_ok;
      execute(l, &f, now_ms);
      break;
    case RP_DEC_ERR_CRC:
      ++l->crc_errors;
      break;
    case RP_DEC_ERR_FORMAT:
    case RP_DEC_ERR_OVERLONG:
      ++l->format_errors;
      break;
    default:
      break;
  }
}

void fw_link_poll(fw_link_t *l, uint16_t now_ms) {
  if (!l->failsafe && (uint16_t)(now_ms - l->last_frame_ms) >= FW_FAILSAFE_MS) {
    fw_hw_set_wheels(0, 0);
    l->failsafe = 1;
  }
}
