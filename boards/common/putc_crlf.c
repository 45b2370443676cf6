/* putc_crlf.c - port_putc and port_put for serial boards: "\n" goes out as
 * "\r\n", as terminals expect; board_uart_tx sends one raw byte. */
#include "port.h"
#include "board_uart.h"

void port_putc(char c)
{
    if (c == '\n')
        board_uart_tx('\r');
    board_uart_tx(c);
}

void port_put(void *ctx, char c)
{
    (void)ctx;
    port_putc(c);
}
