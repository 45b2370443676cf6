/* port_lm3s6965.c - TI Stellaris LM3S6965 (Cortex-M3): UART0, a PL011 at
 * 0x4000C000, on PA0 (RX) and PA1 (TX), 115200 8N1, its 16-byte FIFOs on.
 * Received bytes come in by the UART0 interrupt (IRQ 5), into the ring of
 * rx_ring.h; sending waits on the transmit FIFO.
 * The chip resets onto its internal oscillator (12 MHz, but only to +-30%,
 * too loose for a UART); port_init moves the system clock to the EVB's 8 MHz
 * crystal, then enables the UART and GPIOA clocks and PA0/PA1's UART
 * function. QEMU's model needs none of it but accepts all of it. The
 * EVB's user LED is on PF0, lit when the pin is high. */
#include <stdint.h>
#include "board_uart.h"
#include "nvic.h"
#include "port.h"
#include "rx_ring.h"
#include "systick.h"

#define UART0 0x4000C000u
#define DR (*(volatile uint32_t *)(UART0 + 0x000u))
#define FR (*(volatile uint32_t *)(UART0 + 0x018u))
#define IBRD (*(volatile uint32_t *)(UART0 + 0x024u))
#define FBRD (*(volatile uint32_t *)(UART0 + 0x028u))
#define LCRH (*(volatile uint32_t *)(UART0 + 0x02Cu))
#define CTL (*(volatile uint32_t *)(UART0 + 0x030u))
#define IFLS (*(volatile uint32_t *)(UART0 + 0x034u))
#define IM (*(volatile uint32_t *)(UART0 + 0x038u))
#define ICR (*(volatile uint32_t *)(UART0 + 0x044u))
#define FR_RXFE (1u << 4)
#define FR_TXFF (1u << 5)
#define DR_OE (1u << 11)  /* the FIFO was full and a byte was lost */
#define INT_RX (1u << 4)  /* the receive FIFO at its trigger level */
#define INT_RT (1u << 6)  /* bytes in the FIFO, the line quiet for 32 bits */

#define RCGC1 (*(volatile uint32_t *)0x400FE104u)
#define RCGC2 (*(volatile uint32_t *)0x400FE108u)
#define GPIOA_AFSEL (*(volatile uint32_t *)0x40004420u)
#define GPIOA_DEN (*(volatile uint32_t *)0x4000451Cu)
/* Port F's data register at the address that masks pin 0 alone. */
#define GPIOF_DATA_PF0 (*(volatile uint32_t *)0x40025004u)
#define GPIOF_DIR (*(volatile uint32_t *)0x40025400u)
#define GPIOF_DEN (*(volatile uint32_t *)0x4002551Cu)

#define SYSCTL_RCC (*(volatile uint32_t *)0x400FE060u)
#define RCC_MOSCDIS (1u << 0)
#define RCC_OSCSRC_MASK (3u << 4)
#define RCC_XTAL_MASK (0xFu << 6)
#define RCC_XTAL_8MHZ (0xEu << 6)
#define RCC_BYPASS (1u << 11)
#define RCC_USESYSDIV (1u << 22)

#define CLOCK_HZ 8000000u /* the EVB's crystal, PLL bypassed */

/* The system clock from the 8 MHz main oscillator, undivided. */
static void clock_crystal(void)
{
    volatile uint32_t n;
    uint32_t rcc = SYSCTL_RCC;
    rcc &= ~RCC_MOSCDIS; /* start the main oscillator */
    SYSCTL_RCC = rcc;
    for (n = 0; n < 20000u; n++)
        ; /* let it settle (a few ms) */
    rcc = (rcc & ~(RCC_OSCSRC_MASK | RCC_XTAL_MASK | RCC_USESYSDIV)) | RCC_XTAL_8MHZ | RCC_BYPASS;
    SYSCTL_RCC = rcc;
}

void port_init(void)
{
    clock_crystal();
    RCGC1 |= 1u; /* UART0 clock */
    RCGC2 |= 1u | (1u << 5); /* GPIOA and GPIOF clocks */
    GPIOA_AFSEL |= 3u;
    GPIOA_DEN |= 3u;
    GPIOF_DATA_PF0 = 0; /* PF0, the LED: an output, low (dark) */
    GPIOF_DIR |= 1u;
    GPIOF_DEN |= 1u;
    CTL = 0;
    /* 115200 baud from 8 MHz: 8e6 / (16 * 115200) = 4.3403: 4 + 22/64. */
    IBRD = 4;
    FBRD = 22;
    LCRH = 0x70u; /* 8N1, FIFOs on */
    IFLS = 0;     /* the receive interrupt at 2 of 16 bytes, the timeout for fewer */
    IM = INT_RX | INT_RT;
    CTL = 0x301u; /* UARTEN, TXE, RXE */
    nvic_enable_uart_irq();
    systick_start();
}

/* Empty the receive FIFO into the ring. The interrupts are cleared first,
 * so a byte that comes after the last read raises them again. */
void board_uart_irq(void)
{
    ICR = INT_RX | INT_RT;
    while (!(FR & FR_RXFE)) {
        uint32_t d = DR;
        rx_ring_put((uint8_t)d, (d & DR_OE) != 0);
    }
}

void board_uart_tx(char c)
{
    while (FR & FR_TXFF)
        ;
    DR = (uint8_t)c;
}

uint32_t port_clock_hz(void)
{
    return CLOCK_HZ;
}

void port_led(bool on)
{
    GPIOF_DATA_PF0 = on ? 1u : 0u;
}
