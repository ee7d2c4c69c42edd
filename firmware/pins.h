/* Pin assignment of the robot firmware on an ATmega16/32 (40-pin DIP); the
 * same table is in docs/firmware.md. L293D: EN1/EN2 take the Timer1 PWM,
 * IN1..IN4 the direction; a motor with both IN pins low and EN low coasts. */
#ifndef ROBOCOP_FW_PINS_H
#define ROBOCOP_FW_PINS_H

#include <avr/io.h>

/* Left motor: EN1 = OC1A (PD5), IN1 = PB0, IN2 = PB1. */
#define PIN_LEFT_EN PD5
#define PIN_LEFT_IN1 PB0
#define PIN_LEFT_IN2 PB1
/* Right motor: EN2 = OC1B (PD4), IN3 = PB2, IN4 = PB3. */
#define PIN_RIGHT_EN PD4
#define PIN_RIGHT_IN1 PB2
#define PIN_RIGHT_IN2 PB3
/* Shooter trigger: PD6, active high, one FW_TRIGGER_MS pulse per shot. */
#define PIN_TRIGGER PD6
/* Failsafe LED: PD7, on (high) while the motors are held stopped. */
#define PIN_FAILSAFE_LED PD7
/* Line sensors (LED-LDR dividers): ADC0..ADC4 = PA0..PA4, left to right. */
#define LDR_FIRST_CHANNEL 0

#endif
