/* port_uno.c - Arduino Uno (ATmega328P at 16 MHz): USART0 on D0 (RX) and
 * D1 (TX), the pins wired to the board's USB serial chip, at 115200 8N1
 * (double speed, UBRR0 = 16: 117647 baud, 2.1% off, as the Arduino core).
 * Received bytes come in by the USART_RX interrupt, into the ring of
 * rx_ring.h (RX_RING_SIZE in board.mk); sending waits on UDRE0 with
 * interrupts on, so the receiver is served while the console prints. The
 * LED marked L is on D13 (PB5, active high). */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <stdint.h>
#include "board_uart.h"
#include "base/aj_config.h"
#include "port.h"
#include "rx_ring.h"

void avr_cycles_start(void);

/* The USART holds 2 received bytes and a third in its shift register: the
 * next start bit after that is an overrun (DOR0), a byte lost. */
ISR(USART_RX_vect)
{
    uint8_t st = UCSR0A;
    rx_ring_put(UDR0, st & _BV(DOR0));
}

void port_init(void)
{
    UCSR0A = _BV(U2X0);
    UBRR0 = 16;
    UCSR0C = _BV(UCSZ01) | _BV(UCSZ00); /* 8N1 */
    UCSR0B = _BV(RXCIE0) | _BV(RXEN0) | _BV(TXEN0);
    DDRB |= _BV(DDB5); /* D13, the LED: an output, low (dark) */
    avr_cycles_start(); /* and sei() */
}

void board_uart_tx(char c)
{
    while (!(UCSR0A & _BV(UDRE0)))
        ;
    UDR0 = (uint8_t)c;
}

uint32_t port_clock_hz(void)
{
    return F_CPU;
}

void port_led(bool on)
{
    if (on)
        PORTB |= _BV(PORTB5);
    else
        PORTB &= (uint8_t)~_BV(PORTB5);
}
