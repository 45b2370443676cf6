/* port.h - the one seam between antjam and a platform. Each board implements
 * these in boards/<name>/; nothing else of the platform reaches core/.
 *
 * Bytes are raw: port_putc writes exactly the byte it is given, and a board
 * whose serial line wants CRLF turns "\n" into "\r\n" in port_putc.
 */
#ifndef PORT_H
#define PORT_H

#include <stdbool.h>
#include <stdint.h>

/* Bring up the serial line (or stdio), once, before anything else. */
void port_init(void);

/* Write one byte, blocking until the line takes it. */
void port_putc(char c);

/* Read one byte without blocking: 0 .. 255, or -1 when none is waiting. A
 * serial board's receive interrupt keeps what arrives in a ring
 * (boards/common/rx_ring.h) until it is read, so bytes are not lost while
 * the caller is busy, up to the ring's size. */
int port_getc(void);

/* How many received bytes were lost since reset because the receive ring
 * (or the UART itself) had no room for them; 0 where input cannot be lost
 * (the host's stdin). */
uint32_t port_rx_lost(void);

/* A monotonic count of the board's cycles (or the host's nanoseconds), for
 * timing; it may wrap. */
uint64_t port_cycles(void);

/* The board's name (an ANTJAM_ROM string: in flash on the uno, fmt_str_rom
 * prints it) and core clock in Hz, for the banner. */
const char *port_board(void);
uint32_t port_clock_hz(void);

/* End the program with a status (0: success): semihosting, the test device, or
 * exit() on the host. Never returns. */
void port_exit(int status) __attribute__((noreturn));

/* The deepest the stack has reached since reset, in bytes, measured by
 * painting free RAM at reset (boards/common/stack_paint.c); 0 where unknown. */
uint32_t port_stack_peak(void);

/* The board's LED on or off: the firmware's loop passes it console_jam, so
 * it lights while a path-blocking cluster holds. uno: D13 (PB5), the LED
 * marked L; bluepill: PC13 (active low); microbit: the middle row of the
 * matrix, x = 0, 2, 4 (row 2 and columns 1-3 of the nRF51's 3 x 9 wiring);
 * lm3s6965: the status LED on PF0. A no-op where there is none (rv32virt,
 * the host). Cheap enough to call after every console_poll. */
void port_led(bool on);

/* An aj_out_t-style sink that writes through port_putc (ctx is unused). */
void port_put(void *ctx, char c);

#endif
