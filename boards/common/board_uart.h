/* board_uart.h - what each serial board's UART driver provides to the
 * shared port code. */
#ifndef BOARD_UART_H
#define BOARD_UART_H

/* Send one byte, blocking until the transmitter takes it. */
void board_uart_tx(char c);

/* The UART's receive interrupt: everything received goes into the port's
 * ring (rx_ring.h). On Cortex-M it is the vector table's entry for the
 * board's UART_IRQ (board.mk), on RISC-V the trap handler calls it for the
 * UART's external interrupt; AVR uses its own ISR() vector instead. */
void board_uart_irq(void);

#endif
