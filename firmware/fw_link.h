/* The firmware's side of the wire protocol, free of AVR hardware so that the
 * same code runs on the AVR, in host tests and under libFuzzer.
 *
 * fw_link_rx() takes received bytes one at a time; every valid frame is
 * executed through the fw_hw_* hooks below and answered (ACK/NACK, PONG,
 * SENSORS or STATUS, with the request's seq). A command that repeats the seq
 * and type of the frame just before it (the host retrying after a lost
 * answer) is acknowledged with RP_ST_DUPLICATE and not executed again, so a
 * retried FIRE never shoots twice. Frames with a bad CRC or structure are
 * dropped silently and counted. fw_link_poll() is the failsafe: when no valid
 * frame has arrived for FW_FAILSAFE_MS the motors are stopped and
 * RP_FAULT_FAILSAFE is set until the next SET_WHEELS or STOP. Times are the
 * caller's 16-bit millisecond clock; only differences are used. */
#ifndef ROBOCOP_FW_LINK_H
#define ROBOCOP_FW_LINK_H

#include <stdint.h>

#include "protocol/rp_msg.h"

#ifdef __cplusplus
extern "C" {
#endif

/* 300 ms budget minus the clock's granularity (1.024 ms) and a main-loop
 * pass: the motors are stopped before 300 ms have passed. */
#define FW_FAILSAFE_MS 298u

typedef struct {
  rp_decoder_t dec;
  uint8_t prev_valid; /* prev_seq/prev_type hold the previous valid frame */
  uint8_t prev_seq;
  uint8_t prev_type;
  uint8_t failsafe;   /* 1: motors held stopped by the failsafe */
  uint16_t last_frame_ms;
  uint16_t frames_ok;
  uint16_t crc_errors;
  uint16_t format_errors;
} fw_link_t;

/* Hooks the integrating program provides. */
void fw_hw_set_wheels(int16_t left_pm, int16_t right_pm);
void fw_hw_fire(void);
void fw_hw_read_sensors(uint16_t out[RP_SENSOR_COUNT]);
uint16_t fw_hw_rx_overruns(void);
void fw_hw_send(const uint8_t *bytes, uint8_t n);

void fw_link_init(fw_link_t *l, uint16_t now_ms);
void fw_link_rx(fw_link_t *l, uint8_t byte, uint16_t now_ms);
void fw_link_poll(fw_link_t *l, uint16_t now_ms);

#ifdef __cplusplus
}
#endif

#endif
