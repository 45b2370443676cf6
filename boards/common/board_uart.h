/* board_uart.h - what each serial board's UART driver provides to the
 * shared port code. */
#ifndef BOARD_UART_H
#define BOARD_UART_H

/* Send one byte, blocking until the transmitter takes it. */
void board_uart_tx(char c);

#endif
