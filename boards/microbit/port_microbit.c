/* port_microbit.c - BBC micro:bit (nRF51822): UART0 on the USB serial pins
 * (TX P0.24, RX P0.25) at 115200 baud; TIMER0 in 32-bit mode at 16 MHz as
 * the cycle counter. The nRF51's Cortex-M0 has no SysTick. Received bytes
 * come in by the UART0 interrupt (IRQ 2, on RXDRDY), into the ring of
 * rx_ring.h; sending waits on TXDRDY.
 *
 * The LED: the v1's 5 x 5 matrix is wired as 3 rows (P0.13-P0.15, the
 * anodes, active high) by 9 columns (P0.4-P0.12, the cathodes, active low).
 * Without scanning, a row pin and some column pins light the LEDs where they
 * cross: row 2 with columns 1, 2 and 3 are the three LEDs x = 4, 0 and 2 of
 * the display's middle row (y = 2), a dashed bar across it. The columns stay
 * low and the row pin is the switch; the other pins are left as inputs. */
#include <stdint.h>
#include "board_uart.h"
#include "nvic.h"
#include "port.h"
#include "rx_ring.h"

#define REG(a) (*(volatile uint32_t *)(a))
#define UART0 0x40002000u
#define UART_STARTRX REG(UART0 + 0x000u)
#define UART_STARTTX REG(UART0 + 0x008u)
#define UART_RXDRDY REG(UART0 + 0x108u)
#define UART_TXDRDY REG(UART0 + 0x11Cu)
#define UART_INTENSET REG(UART0 + 0x304u)
#define UART_ERRORSRC REG(UART0 + 0x480u)
#define INT_RXDRDY (1u << 2)
#define ERR_OVERRUN (1u << 0) /* a byte came with the 6-byte FIFO full */
#define UART_ENABLE REG(UART0 + 0x500u)
#define UART_PSELTXD REG(UART0 + 0x50Cu)
#define UART_PSELRXD REG(UART0 + 0x514u)
#define UART_RXD REG(UART0 + 0x518u)
#define UART_TXD REG(UART0 + 0x51Cu)
#define UART_BAUDRATE REG(UART0 + 0x524u)
#define BAUD_115200 0x01D7E000u
#define PIN_TX 24u
#define PIN_RX 25u

#define TIMER0 0x40008000u
#define TIMER_START REG(TIMER0 + 0x000u)
#define TIMER_CAPTURE0 REG(TIMER0 + 0x040u)
#define TIMER_MODE REG(TIMER0 + 0x504u)
#define TIMER_BITMODE REG(TIMER0 + 0x508u)
#define TIMER_PRESCALER REG(TIMER0 + 0x510u)
#define TIMER_CC0 REG(TIMER0 + 0x540u)

#define GPIO 0x50000000u
#define GPIO_OUTSET REG(GPIO + 0x508u)
#define GPIO_OUTCLR REG(GPIO + 0x50Cu)
#define GPIO_DIRSET REG(GPIO + 0x518u)
#define LED_ROW (1u << 14)                         /* ROW2 */
#define LED_COLS ((1u << 4) | (1u << 5) | (1u << 6)) /* COL1-COL3 */

#define CLOCK_HZ 16000000u

static int tx_started; /* TXDRDY is only raised after a first byte */
static uint32_t last_count, wraps;

void port_init(void)
{
    UART_PSELTXD = PIN_TX;
    UART_PSELRXD = PIN_RX;
    UART_BAUDRATE = BAUD_115200;
    UART_ENABLE = 4u;
    UART_STARTTX = 1u;
    UART_INTENSET = INT_RXDRDY;
    nvic_enable_uart_irq();
    UART_STARTRX = 1u;
    TIMER_MODE = 0u;      /* timer */
    TIMER_BITMODE = 3u;   /* 32 bits */
    TIMER_PRESCALER = 0u; /* 16 MHz */
    TIMER_START = 1u;
    GPIO_OUTCLR = LED_ROW | LED_COLS; /* all low: dark */
    GPIO_DIRSET = LED_ROW | LED_COLS;
}

void board_uart_tx(char c)
{
    if (tx_started)
        while (!UART_TXDRDY)
            ;
    UART_TXDRDY = 0u;
    UART_TXD = (uint8_t)c;
    tx_started = 1;
}

/* Every byte of the receive FIFO into the ring: each read of RXD takes one,
 * and RXDRDY comes back while more wait. */
void board_uart_irq(void)
{
    while (UART_RXDRDY) {
        int overrun = (UART_ERRORSRC & ERR_OVERRUN) != 0;
        if (overrun)
            UART_ERRORSRC = ERR_OVERRUN; /* written 1 to clear */
        UART_RXDRDY = 0u;
        rx_ring_put((uint8_t)UART_RXD, overrun);
    }
}

/* 32 bits at 16 MHz wrap every 268 s; callers poll far more often than that. */
uint64_t port_cycles(void)
{
    uint32_t now;
    TIMER_CAPTURE0 = 1u;
    now = TIMER_CC0;
    if (now < last_count)
        wraps++;
    last_count = now;
    return ((uint64_t)wraps << 32) | now;
}

uint32_t port_clock_hz(void)
{
    return CLOCK_HZ;
}

void port_led(bool on)
{
    if (on)
        GPIO_OUTSET = LED_ROW;
    else
        GPIO_OUTCLR = LED_ROW;
}
