/* L293D motor driver on Timer1, see motors.h. */
#include "motors.h"

#include <avr/io.h>

#include "pins.h"

static uint16_t magnitude(int16_t v) {
  if (v < -1000) v = -1000;
  if (v > 1000) v = 1000;
  return (uint16_t)(v < 0 ? -v : v);
}

/* OCR1x for a duty of pm per mille: EN is high for OCR1x + 1 of the
 * MOTOR_PWM_TOP + 1 ticks of a period; rounded to nearest. */
static uint16_t ocr_for(uint16_t pm) {
  uint32_t ticks = ((uint32_t)pm * (MOTOR_PWM_TOP + 1u) + 500u) / 1000u;
  if (ticks < 1u) ticks = 1u;
  if (ticks > MOTOR_PWM_TOP) ticks = MOTOR_PWM_TOP;
  return (uint16_t)(ticks - 1u);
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
  OCR1A = 0;
  OCR1B = 0;
  TCCR1A = MOTOR_WGM_A; /* outputs disconnected until a duty is set */
  TCCR1B = MOTOR_WGM_B | MOTOR_CS;
}

void motors_set(int16_t left_pm, int16_t right_pm) {
  uint16_t l = magnitude(left_pm);
  uint16_t r = magnitude(right_pm);
  uint8_t a = MOTOR_WGM_A;
  uint8_t d = PORTD & (uint8_t)~((1 << PIN_LEFT_EN) | (1 << PIN_RIGHT_EN));
  set_dir(PIN_LEFT_IN1, PIN_LEFT_IN2, left_pm);
  set_dir(PIN_RIGHT_IN1, PIN_RIGHT_IN2, right_pm);
  if (l >= 1000) {
    d = (uint8_t)(d | (1 << PIN_LEFT_EN));
  } else if (l > 0) {
    OCR1A = ocr_for(l);
    a = (uint8_t)(a | (1 << COM1A1));
  }
  if (r >= 1000) {
    d = (uint8_t)(d | (1 << PIN_RIGHT_EN));
  } else if (r > 0) {
    OCR1B = ocr_for(r);
    a = (uint8_t)(a | (1 << COM1B1));
  }
  TCCR1A = a;
  PORTD = d;
}

void motors_stop(void) { motors_set(0, 0); }
