/* USART driver with the tutorial's API (ATmega16/32, 8N1).
 *
 * Receiving is interrupt driven: the RXC interrupt moves each byte into a
 * URX_SIZE-byte ring buffer, and a byte that finds the ring full is dropped
 * and counted (UOverflowCount), as is a hardware data overrun (DOR). Sending
 * is polled: UWriteData waits until the data register is empty, so a caller
 * that sends long answers can let the receive ring fill up.
 * UBRR at 16 MHz, normal speed: 103 = 9600, 68 = 14400, 51 = 19200 bit/s;
 * with USARTSetDoubleSpeed(1) the rate doubles (16 = 117647 ~ 115200 bit/s). */
#ifndef ROBOCOP_FW_USART_H
#define ROBOCOP_FW_USART_H

#include <stdint.h>

#define URX_SIZE 32u /* power of two */

/* Sets the baud divisor, 8 data bits, no parity, 1 stop bit, enables RX, TX
 * and the receive interrupt, and enables interrupts globally. */
void USARTInit(uint16_t ubrr_value);
/* U2X: halves the divisor's bit time. Call after USARTInit. */
void USARTSetDoubleSpeed(uint8_t on);
/* Number of received bytes waiting in the ring. */
uint8_t UDataAvailable(void);
/* Next received byte; 0 when the ring is empty (check UDataAvailable first). */
char UReadData(void);
/* Sends one byte, waiting for the transmitter. */
void UWriteData(char data);
/* Sends a NUL-terminated string (without the NUL). */
void UWriteString(const char *str);
/* Bytes lost since boot: ring full or hardware overrun (saturates at 65535). */
uint16_t UOverflowCount(void);

#endif
