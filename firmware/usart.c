/* Interrupt-driven USART receive ring + polled transmit, see usart.h. */
#include "usart.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

#define URX_MASK (URX_SIZE - 1u)

static volatile uint8_t rx_buf[URX_SIZE];
static volatile uint8_t rx_head; /* written by the ISR */
static volatile uint8_t rx_tail; /* written by the main program */
static volatile uint16_t rx_lost;

static void count_loss(void) {
  if (rx_lost != 0xFFFFu) ++rx_lost;
}

ISR(USART_RXC_vect) {
  uint8_t status = UCSRA;
  uint8_t c = UDR;
  uint8_t next = (uint8_t)((rx_head + 1u) & URX_MASK);
  if (status & (1 << DOR)) count_loss();
  if (next == rx_tail) {
    count_loss();
  } else {
    rx_buf[rx_head] = c;
    rx_head = next;
  }
}

void USARTInit(uint16_t ubrr_value) {
  /* Order matters under simavr (it ignores URSEL): UBRRH, UBRRL, then UCSRC. */
  UBRRH = (uint8_t)(ubrr_value >> 8);
  UBRRL = (uint8_t)ubrr_value;
  UCSRC = (1 << URSEL) | (1 << UCSZ1) | (1 << UCSZ0);
  UCSRB = (1 << RXEN) | (1 << TXEN) | (1 << RXCIE);
  sei();
}

void USARTSetDoubleSpeed(uint8_t on) {
  if (on) {
    UCSRA |= (1 << U2X);
  } else {
    UCSRA &= (uint8_t)~(1 << U2X);
  }
}

uint8_t UDataAvailable(void) { return (uint8_t)((uint8_t)(rx_head - rx_tail) & URX_MASK); }

char UReadData(void) {
  uint8_t c;
  if (rx_head == rx_tail) return 0;
  c = rx_buf[rx_tail];
  rx_tail = (uint8_t)((rx_tail + 1u) & URX_MASK);
  return (char)c;
}

void UWriteData(char data) {
  while (!(UCSRA & (1 << UDRE))) {
  }
  UDR = (uint8_t)data;
}

void UWriteString(const char *str) {
  while (*str) UWriteData(*str++);
}

uint16_t UOverflowCount(void) {
  uint16_t n;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { n = rx_lost; }
  return n;
}
