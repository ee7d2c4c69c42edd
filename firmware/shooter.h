/* The shooter trigger: shooter_fire() raises PD6 for FW_TRIGGER_MS ms; the
 * pulse ends in shooter_poll(). A shot requested while a pulse is running is
 * ignored (one pulse, one shot). */
#ifndef ROBOCOP_FW_SHOOTER_H
#define ROBOCOP_FW_SHOOTER_H

#include <stdint.h>

#define FW_TRIGGER_MS 50u

void shooter_init(void);
void shooter_fire(uint16_t now_ms);
void shooter_poll(uint16_t now_ms);

#endif
