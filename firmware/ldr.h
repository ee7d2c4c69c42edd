/* The five LED-LDR line sensors on ADC0..ADC4, AVCC reference, 10-bit,
 * ADC clock 125 kHz (16 MHz / 128, ~104 us per conversion). ldr_poll() never
 * waits: it collects a finished conversion and starts the next channel, so
 * the whole set refreshes about every 0.5 ms while the main loop runs. */
#ifndef ROBOCOP_FW_LDR_H
#define ROBOCOP_FW_LDR_H

#include <stdint.h>

#define LDR_COUNT 5u

void ldr_init(void);
void ldr_poll(void);
/* Latest reading of every sensor, 0..1023 (0 until the first conversion). */
void ldr_read(uint16_t out[LDR_COUNT]);

#endif
