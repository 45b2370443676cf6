/* port_lm3s6965.c - TI Stellaris LM3S6965 (Cortex-M3): UART0, a PL011 at
 * 0x4000C000, polled. QEMU's model needs no set-up; a real chip also needs
 * the UART and GPIOA clocks and PA0/PA1 in UART mode, done in port_init. */
#include <stdint.h>
#include "board_uart.h"
#include "port.h"
#include "systick.h"

#define UART0 0x4000C000u
#define DR (*(volatile uint32_t *)(UART0 + 0x000u))
#define FR (*(volatile uint32_t *)(UART0 + 0x018u))
#define IBRD (*(volatile uint32_t *)(UART0 + 0x024u))
#define FBRD (*(volatile uint32_t *)(UART0 + 0x028u))
#define LCRH (*(volatile uint32_t *)(UART0 + 0x02Cu))
#define CTL (*(volatile uint32_t *)(UART0 + 0x030u))
#define FR_RXFE (1u << 4)
#define FR_TXFF (1u << 5)

#define RCGC1 (*(volatile uint32_t *)0x400FE104u)
#define RCGC2 (*(volatile uint32_t *)0x400FE108u)
#define GPIOA_AFSEL (*(volatile uint32_t *)0x40004420u)
#define GPIOA_DEN (*(volatile uint32_t *)0x4000451Cu)

#define CLOCK_HZ 12000000u /* the internal oscillator the chip starts on */

void port_init(void)
{
    RCGC1 |= 1u; /* UART0 clock */
    RCGC2 |= 1u; /* GPIOA clock */
    GPIOA_AFSEL |= 3u;
    GPIOA_DEN |= 3u;
    CTL = 0;
    /* 115200 baud from 12 MHz: 12e6 / (16 * 115200) = 6.5104: 6 + 33/64. */
    IBRD = 6;
    FBRD = 33;
    LCRH = 0x60u; /* 8N1, no FIFO */
    CTL = 0x301u; /* UARTEN, TXE, RXE */
    systick_start();
}

void board_uart_tx(char c)
{
    while (FR & FR_TXFF)
        ;
    DR = (uint8_t)c;
}

int port_getc(void)
{
    if (FR & FR_RXFE)
        return -1;
    return (int)(DR & 0xFFu);
}

const char *port_board(void)
{
    return "lm3s6965";
}

uint32_t port_clock_hz(void)
{
    return CLOCK_HZ;
}
