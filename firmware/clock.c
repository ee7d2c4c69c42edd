/* Timer0 millisecond clock, see clock.h. */
#include "clock.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

static volatile uint16_t ms;
static volatile uint16_t us_acc;

ISR(TIMER0_OVF_vect) {
  uint16_t us = (uint16_t)(us_acc + 1024u);
  while (us >= 1000u) {
    us = (uint16_t)(us - 1000u);
    ++ms;
  }
  us_acc = us;
}

void clock_init(void) {
  TCCR0 = (1 << CS01) | (1 << CS00); /* normal mode, clk/64 */
  TIMSK |= (1 << TOIE0);
}

uint16_t clock_ms(void) {
  uint16_t v;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { v = ms; }
  return v;
}
