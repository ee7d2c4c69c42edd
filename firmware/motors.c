/* L293D motor driver on Timer1, see motors.h. */
#include "motors.h"

#include <avr/io.h>

#include "pins.h"

static uint16_t magnitude(int16_t v) {
  if (v < -1000) v = -1000;
  if (v > 1000) v = 1000;
  return (uint16_t)(v < 0 ? -v : v);
}

static void set_dir(uint8_t in1, uint8_t in2, int16_t v) {
  uint8_t p = PORTB & (uint8_t)~((1 << in1) | (1 << in2));
  if (v > 0) p = (uint8_t)(p | (1 << in1));
  if (v < 0) p = (uint8_t)(p | (1 << in2));
  PORTB = p;
}

void motors_init(void) {
  PORTD &= (uint8_t)~((1 << PIN_LEFT_EN) | (1 << PIN_RIGHT_EN));
  DDRD |= (1 << PIN_LEFT_EN) | (1 << PIN_RIGHT_EN);
  PORTB &= (uint8_t)~((1 << PIN_LEFT_IN1) | (1 << PIN_LEFT_IN2) | (1 << PIN_RIGHT_IN1) |
                      (1 << PIN_RIGHT_IN2));
  DDRB |= (1 << PIN_LEFT_IN1) | (1 << PIN_LEFT_IN2) | (1 << PIN_RIGHT_IN1) | (1 << PIN_RIGHT_IN2);
  ICR1 = MOTOR_PWM_TOP;
  OCR1A = 0;
  OCR1B = 0;
  TCCR1A = (1 << WGM11); /* outputs disconnected until a duty is set */
  TCCR1B = (1 << WGM13) | (1 << WGM12) | (1 << CS11);
}

void motors_set(int16_t left_pm, int16_t right_pm) {
  uint16_t l = magnitude(left_pm);
  uint16_t r = magnitude(right_pm);
  uint8_t a = (1 << WGM11);
  set_dir(PIN_LEFT_IN1, PIN_LEFT_IN2, left_pm);
  set_dir(PIN_RIGHT_IN1, PIN_RIGHT_IN2, right_pm);
  if (l > 0 && l < 1000) {
    OCR1A = (uint16_t)(l - 1u);
    a |= (1 << COM1A1);
  } else if (l >= 1000) {
    PORTD |= (1 << PIN_LEFT_EN);
  } else {
    PORTD &= (uint8_t)~(1 << PIN_LEFT_EN);
  }
  if (r > 0 && r < 1000) {
    OCR1B = (uint16_t)(r - 1u);
    a |= (1 << COM1B1);
  } else if (r >= 1000) {
    PORTD |= (1 << PIN_RIGHT_EN);
  } else {
    PORTD &= (uint8_t)~(1 << PIN_RIGHT_EN);
  }
  TCCR1A = a;
}

void motors_stop(void) { motors_set(0, 0); }
