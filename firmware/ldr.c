/* Round-robin ADC scan, see ldr.h. */
#include "ldr.h"

#include <avr/io.h>

#include "pins.h"

static uint16_t value[LDR_COUNT];
static uint8_t channel;

static void start(uint8_t ch) {
  ADMUX = (uint8_t)((1 << REFS0) | (LDR_FIRST_CHANNEL + ch));
  ADCSRA |= (1 << ADSC);
}

void ldr_init(void) {
  DDRA &= (uint8_t)~0x1Fu;
  PORTA &= (uint8_t)~0x1Fu;
  ADCSRA = (1 << ADEN) | (1 << ADPS2) | (1 << ADPS1) | (1 << ADPS0);
  channel = 0;
  start(channel);
}

void ldr_poll(void) {
  if (ADCSRA & (1 << ADSC)) return;
  value[channel] = ADC;
  channel = (uint8_t)(channel + 1u);
  if (channel >= LDR_COUNT) channel = 0;
  start(channel);
}

void ldr_read(uint16_t out[LDR_COUNT]) {
  uint8_t i;
  for (i = 0; i < LDR_COUNT; ++i) out[i] = value[i];
}
