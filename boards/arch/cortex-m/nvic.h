/* nvic.h - turning on the board's UART interrupt in the Cortex-M NVIC: the
 * interrupt BOARD_UART_IRQ (board.mk's UART_IRQ), whose vector is
 * board_uart_irq (startup.c). */
#ifndef NVIC_H
#define NVIC_H

#include <stdint.h>

#define NVIC_ISER ((volatile uint32_t *)0xE000E100u)

static inline void nvic_enable_uart_irq(void)
{
    NVIC_ISER[BOARD_UART_IRQ >> 5] = 1u << (BOARD_UART_IRQ & 31);
}

#endif
