/* port_uno.c - Arduino Uno (ATmega328P at 16 MHz): USART0 on D0 (RX) and
 * D1 (TX), the pins wired to the board's USB serial chip, at 115200 8N1
 * (double speed, UBRR0 = 16: 117647 baud, 2.1% off, as the Arduino core);
 * the LED marked L on D13 (PB5, active high). */
#include <avr/io.h>
#include <stdint.h>
#include "board_uart.h"
#include "port.h"

void avr_cycles_start(void);

void port_init(void)
{
    UCSR0A = _BV(U2X0);
    UBRR0 = 16;
    UCSR0C = _BV(UCSZ01) | _BV(UCSZ00); /* 8N1 */
    UCSR0B = _BV(RXEN0) | _BV(TXEN0);
    DDRB |= _BV(DDB5); /* D13, the LED: an output, low (dark) */
    avr_cycles_start();
}

void board_uart_tx(char c)
{
    while (!(UCSR0A & _BV(UDRE0)))
        ;
    UDR0 = (uint8_t)c;
}

int port_getc(void)
{
    if (!(UCSR0A & _BV(RXC0)))
        return -1;
    return UDR0;
}

const char *port_board(void)
{
    return "uno";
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
