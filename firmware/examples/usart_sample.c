/* The tutorial's USART sample program, unchanged in behaviour:
 * '1' switches all four LEDs on PORTC0..3 on (active low: PORTC = 0) and
 * answers " <All LEDs are now switched on>", '0' switches them off and answers
 * " <All LEDs are now switched off>", 'a'/'A' answers " <Hi>", 'b'/'B'
 * answers " <Bye>"; anything else is ignored. 19200 bit/s (UBRR 51). */
#include <avr/io.h>

#include "usart.h"

#ifdef ROBOCOP_SIMAVR_SECTION
#include <avr/avr_mcu_section.h>
AVR_MCU(F_CPU, ROBOCOP_MCU_NAME);
#endif

int main(void) {
  char data;
  USARTInit(51);
  DDRC |= 0x0F;
  PORTC = 0x0F;
  for (;;) {
    while (UDataAvailable() == 0) {
    }
    data = UReadData();
    switch (data) {
      case '1':
        PORTC = 0x00;
        UWriteString(" <All LEDs are now switched on>");
        break;
      case '0':
        PORTC = 0x0F;
        UWriteString(" <All LEDs are now switched off>");
        break;
      case 'a':
      case 'A':
        UWriteString(" <Hi>");
        break;
      case 'b':
      case 'B':
        UWriteString(" <Bye>");
        break;
      default:
        break;
    }
  }
}
