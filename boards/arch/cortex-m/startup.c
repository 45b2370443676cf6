/* startup.c - reset and vectors for every Cortex-M board: copy .data, zero
 * .bss, paint the free RAM below the stack (for port_stack_peak), call main.
 * The linker script (sections.ld) provides the symbols. The vector table
 * runs up to the board's UART interrupt, BOARD_UART_IRQ (board.mk's
 * UART_IRQ), whose entry is board_uart_irq; the interrupts between are
 * never enabled and their entries are 0 (one taken would fault, and the
 * fault is reported). */
#include <stdint.h>
#include "board_uart.h"
#include "port.h"
#include "stack_paint.h"

#ifndef BOARD_UART_IRQ
#error "BOARD_UART_IRQ: the UART's interrupt number (UART_IRQ in the board.mk)"
#endif

extern uint32_t _sidata[], _sdata[], _edata[], _sbss[], _ebss[], _estack[];
extern int main(void);
void Reset_Handler(void);
void Default_Handler(void);
void SysTick_Handler(void) __attribute__((weak, alias("Default_Handler")));

void Reset_Handler(void)
{
    uint32_t *src = _sidata, *dst;
    for (dst = _sdata; dst < _edata;)
        *dst++ = *src++;
    for (dst = _sbss; dst < _ebss;)
        *dst++ = 0;
    stack_paint((uint8_t *)_ebss, (uint8_t *)_estack);
    port_exit(main());
}

/* A fault or stray interrupt: report it and stop with a failure status. */
void Default_Handler(void)
{
    static const char msg[] = "\n*** fault ***\n";
    const char *p;
    for (p = msg; *p; p++)
        port_putc(*p);
    port_exit(3);
}

__attribute__((section(".vectors"), used)) static void (*const vectors[16 + BOARD_UART_IRQ + 1])(void) = {
    (void (*)(void))(uintptr_t)_estack, /* initial stack pointer */
    Reset_Handler,
    Default_Handler, /* NMI */
    Default_Handler, /* HardFault */
    Default_Handler, /* MemManage */
    Default_Handler, /* BusFault */
    Default_Handler, /* UsageFault */
    0, 0, 0, 0,
    Default_Handler, /* SVCall */
    Default_Handler, /* DebugMon */
    0,
    Default_Handler, /* PendSV */
    SysTick_Handler,
    [16 + BOARD_UART_IRQ] = board_uart_irq,
};
