/* Two DC motors through an L293D: Timer1 fast PWM (mode 14, TOP = ICR1 = 999,
 * clk/8: 2 kHz) on OC1A (left) and OC1B (right), direction on two pins each.
 * A command is per mille of full duty, sign = direction, in [-1000, 1000]
 * (values outside are clamped by motors_set, though the protocol layer never
 * passes them). 0 disconnects the PWM and holds EN low (coast); |1000|
 * disconnects it and holds EN high (full on); otherwise OCR1x = |v| - 1, so
 * EN is high for exactly |v| of every 1000 timer ticks. */
#ifndef ROBOCOP_FW_MOTORS_H
#define ROBOCOP_FW_MOTORS_H

#include <stdint.h>

#define MOTOR_PWM_TOP 999u

void motors_init(void);
void motors_set(int16_t left_pm, int16_t right_pm);
void motors_stop(void);

#endif
