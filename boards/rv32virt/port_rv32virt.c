/* port_rv32virt.c - QEMU RISC-V virt: the NS16550 UART at 0x10000000,
 * polled, and the test device at 0x100000 that ends the emulator. */
#include <stdint.h>
#include "board_uart.h"
#include "port.h"

#define UART ((volatile uint8_t *)0x10000000u)
#define THR 0u
#define RBR 0u
#define LSR 5u
#define LSR_DR 0x01u
#define LSR_THRE 0x20u
#define TEST_DEVICE (*(volatile uint32_t *)0x00100000u)

void port_init(void)
{
}

void board_uart_tx(char c)
{
    while (!(UART[LSR] & LSR_THRE))
        ;
    UART[THR] = (uint8_t)c;
}

int port_getc(void)
{
    if (!(UART[LSR] & LSR_DR))
        return -1;
    return UART[RBR];
}

const char *port_board(void)
{
    return "rv32virt";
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
