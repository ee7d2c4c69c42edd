/* Two DC motors through an L293D: Timer1 fast PWM (mode 7, 10-bit, TOP =
 * 1023, clk/8: 1953 Hz) on OC1A (left) and OC1B (right), direction on two
 * pins each. A command is per mille of full duty, sign = direction, in
 * [-1000, 1000] (clamped here, though the protocol layer never passes more).
 * 0 disconnects the PWM and holds EN low (coast); |1000| disconnects it and
 * holds EN high (full on); otherwise OCR1x = round(|v| * 1024 / 1000) - 1, so
 * EN is high for OCR1x + 1 of every 1024 timer ticks: within 0.05 % of the
 * command. OCR1x is double-buffered by the timer and takes effect at the
 * next period. */
#ifndef ROBOCOP_FW_MOTORS_H
#define ROBOCOP_FW_MOTORS_H

#include <stdint.h>

/* Mode 7: 10-bit fast PWM, TOP = 0x3FF, clk/8: 16e6 / 8 / 1024 = 1953 Hz. */
#define MOTOR_PWM_TOP 1023u
#define MOTOR_WGM_A ((1 << WGM11) | (1 << WGM10))
#define MOTOR_WGM_B (1 << WGM12)
#define MOTOR_CS (1 << CS11)

void motors_init(void);
void motors_set(int16_t left_pm, int16_t right_pm);
void motors_stop(void);

#endif
