/* The robot firmware: protocol link on the USART, two motors, the shooter
 * trigger, five line sensors and the failsafe (see docs/firmware.md).
 * The main loop drains the receive ring, runs the failsafe, the trigger and
 * the ADC scan, then sleeps (idle) until the next interrupt. */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>

#include "clock.h"
#include "fw_link.h"
#include "ldr.h"
#include "motors.h"
#include "pins.h"
#include "shooter.h"
#include "usart.h"

#ifdef ROBOCOP_SIMAVR_SECTION
#include <avr/avr_mcu_section.h>
AVR_MCU(F_CPU, ROBOCOP_MCU_NAME);
#endif

/* 16 MHz, U2X: UBRR 16 = 117647 bit/s, the usual 115200 setting (2.1 %). */
#ifndef FW_UBRR
#define FW_UBRR 16
#endif
#ifndef FW_U2X
#define FW_U2X 1
#endif

static fw_link_t link;

void fw_hw_set_wheels(int16_t left_pm, int16_t right_pm) { motors_set(left_pm, right_pm); }
void fw_hw_fire(void) { shooter_fire(clock_ms()); }
void fw_hw_read_sensors(uint16_t out[RP_SENSOR_COUNT]) { ldr_read(out); }
uint16_t fw_hw_rx_overruns(void) { return UOverflowCount(); }
void fw_hw_send(const uint8_t *bytes, uint8_t n) {
  uint8_t i;
  for (i = 0; i < n; ++i) UWriteData((char)bytes[i]);
}

/* The ADC interrupt only wakes the main loop so that the scan keeps going. */
EMPTY_INTERRUPT(ADC_vect)

int main(void) {
  motors_init();
  shooter_init();
  ldr_init();
  ADCSRA |= (1 << ADIE);
  clock_init();
  DDRD |= (1 << PIN_FAILSAFE_LED);
  USARTInit(FW_UBRR);
  USARTSetDoubleSpeed(FW_U2X);
  fw_link_init(&link, clock_ms());
  MCUCR = (uint8_t)(MCUCR & ~((1 << SM2) | (1 << SM1) | (1 << SM0))); /* idle */
  for (;;) {
    uint16_t now;
    while (UDataAvailable()) fw_link_rx(&link, (uint8_t)UReadData(), clock_ms());
    now = clock_ms();
    fw_link_poll(&link, now);
    shooter_poll(now);
    ldr_poll();
    if (link.failsafe) {
      PORTD |= (1 << PIN_FAILSAFE_LED);
    } else {
      PORTD &= (uint8_t)~(1 << PIN_FAILSAFE_LED);
    }
    cli();
    if (!UDataAvailable()) {
      sleep_enable();
      sei();
      sleep_cpu();
      sleep_disable();
    }
    sei();
  }
}
