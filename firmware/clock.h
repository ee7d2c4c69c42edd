/* Millisecond clock from Timer0 (normal mode, prescaler 64: an overflow every
 * 1.024 ms at 16 MHz). The overflow interrupt adds 1024 us and carries whole
 * milliseconds into clock_ms(), so the count never drifts; any single reading
 * is late by at most one overflow (1.024 ms). Timer0 is used in normal mode
 * because that is the mode simavr models for it. */
#ifndef ROBOCOP_FW_CLOCK_H
#define ROBOCOP_FW_CLOCK_H

#include <stdint.h>

void clock_init(void);
/* Milliseconds since clock_init (wraps after 65.5 s; use differences). */
uint16_t clock_ms(void);

#endif
