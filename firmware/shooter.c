/* Timed trigger pulse, see shooter.h. */
#include "shooter.h"

#include <avr/io.h>

#include "pins.h"

static uint8_t active;
static uint16_t started_ms;

void shooter_init(void) {
  PORTD &= (uint8_t)~(1 << PIN_TRIGGER);
  DDRD |= (1 << PIN_TRIGGER);
}

void shooter_fire(uint16_t now_ms) {
  if (active) return;
  active = 1;
  started_ms = now_ms;
  PORTD |= (1 << PIN_TRIGGER);
}

void shooter_poll(uint16_t now_ms) {
  if (active && (uint16_t)(now_ms - started_ms) >= FW_TRIGGER_MS) {
    PORTD &= (uint8_t)~(1 << PIN_TRIGGER);
    active = 0;
  }
}
