/* port_rv32virt.c - QEMU RISC-V virt: the NS16550 UART at 0x10000000, its
 * 16-byte FIFOs on, and the test device at 0x100000 that ends the emulator.
 * Received bytes come in by the UART's interrupt (PLIC source 10, to hart 0
 * in machine mode), into the ring of rx_ring.h; sending waits on THRE. */
#include <stdint.h>
#include "board_uart.h"
#include "port.h"
#include "rv_irq.h"
#include "rx_ring.h"

#define UART ((volatile uint8_t *)0x10000000u)
#define THR 0u
#define RBR 0u
#define IER 1u
#define FCR 2u
#define MCR 4u
#define LSR 5u
#define IER_RDA 0x01u  /* interrupt when received data is available */
#define FCR_FIFO 0x07u /* FIFOs on and cleared; the interrupt from 1 byte */
#define MCR_OUT2 0x08u /* a PC-style 16550 gates its interrupt line with OUT2 */
#define LSR_DR 0x01u
#define LSR_OE 0x02u   /* the FIFO was full and a byte was lost */
#define LSR_THRE 0x20u
#define TEST_DEVICE (*(volatile uint32_t *)0x00100000u)

#define UART_IRQ 10u
#define PLIC 0x0C000000u
#define PLIC_PRIORITY(n) (*(volatile uint32_t *)(PLIC + 4u * (n)))
#define PLIC_ENABLE0 (*(volatile uint32_t *)(PLIC + 0x2000u))  /* context 0: hart 0, M */
#define PLIC_THRESHOLD0 (*(volatile uint32_t *)(PLIC + 0x200000u))
#define PLIC_CLAIM0 (*(volatile uint32_t *)(PLIC + 0x200004u))

void port_init(void)
{
    UART[FCR] = FCR_FIFO;
    UART[MCR] |= MCR_OUT2;
    UART[IER] = IER_RDA;
    PLIC_PRIORITY(UART_IRQ) = 1u;
    PLIC_THRESHOLD0 = 0u;
    PLIC_ENABLE0 = 1u << UART_IRQ;
    rv_irq_enable_external();
}

/* The machine external interrupt: claim it from the PLIC, empty the receive
 * FIFO into the ring, complete it. */
void board_uart_irq(void)
{
    uint32_t src = PLIC_CLAIM0;
    uint8_t lsr;
    while ((lsr = UART[LSR]) & LSR_DR)
        rx_ring_put(UART[RBR], (lsr & LSR_OE) != 0);
    if (src)
        PLIC_CLAIM0 = src;
}

void board_uart_tx(char c)
{
    while (!(UART[LSR] & LSR_THRE))
        ;
    UART[THR] = (uint8_t)c;
}

uint32_t port_clock_hz(void)
{
    return 10000000u; /* virt's timebase; mcycle counts instructions under QEMU */
}

/* The virt machine has no LED. */
void port_led(bool on)
{
    (void)on;
}

void port_exit(int status)
{
    for (;;)
        TEST_DEVICE = status ? (((uint32_t)status << 16) | 0x3333u) : 0x5555u;
}
