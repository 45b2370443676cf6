/* rx_ring.h - the serial boards' receive ring: the UART's receive interrupt
 * puts each byte in, port_getc takes them out, and a byte that finds the ring
 * full is counted, never dropped silently (port_rx_lost), and so is one the
 * UART itself lost. It defines the port's port_getc and port_rx_lost
 * (port.h): a board that includes it has them.
 *
 * Include it from the board's port file only, once: the ring is that file's
 * static state, shared by its interrupt handler (the one writer of rx_head
 * and rx_lost_n) and the main loop (the one writer of rx_tail), so neither
 * side needs to mask interrupts. RX_RING_SIZE (a power of two, at most 32768;
 * at most 128 on AVR, whose 16-bit loads are not atomic) is the board's, a -D
 * in its board.mk: how many bytes may arrive while the main loop is busy
 * (an MCS, a reply) before one is lost.
 */
#ifndef RX_RING_H
#define RX_RING_H

#include <stdint.h>
#include "port.h"

#ifndef RX_RING_SIZE
#define RX_RING_SIZE 64
#endif
#if RX_RING_SIZE < 2 || (RX_RING_SIZE & (RX_RING_SIZE - 1)) != 0 || RX_RING_SIZE > 32768
#error "RX_RING_SIZE must be a power of two from 2 to 32768"
#endif

/* Free-running counts of the bytes put and taken: head - tail is how many
 * wait, 0 .. RX_RING_SIZE, which an 8-bit count holds up to a ring of 128. */
#if RX_RING_SIZE <= 128
typedef uint8_t rx_index_t;
#else
#ifdef __AVR__
#error "RX_RING_SIZE above 128 needs 16-bit indices, which AVR cannot load atomically"
#endif
typedef uint16_t rx_index_t;
#endif

/* The lost count: 16 bits on AVR, where each byte of a counter costs code in
 * the interrupt handler, stopping at 65535 ("at least"); 32 bits elsewhere. */
#ifdef __AVR__
typedef uint16_t rx_count_t;
#define RX_COUNT_MAX 0xFFFFu
#else
typedef uint32_t rx_count_t;
#define RX_COUNT_MAX 0xFFFFFFFFu
#endif

static volatile uint8_t rx_buf[RX_RING_SIZE];
static volatile rx_index_t rx_head, rx_tail;
static volatile rx_count_t rx_lost_n;

/* From the interrupt handler: one byte received, and whether the UART lost
 * one before it (an overrun: its own buffer was full). */
static inline void rx_ring_put(uint8_t c, int overrun)
{
    rx_index_t h = rx_head;
    uint8_t lost = overrun ? 1u : 0u;
    if ((rx_index_t)(h - rx_tail) == RX_RING_SIZE) {
        lost++;
    } else {
        rx_buf[h & (RX_RING_SIZE - 1u)] = c;
        rx_head = (rx_index_t)(h + 1u);
    }
    if (lost) {
        rx_count_t n = (rx_count_t)(rx_lost_n + lost);
        rx_lost_n = n < lost ? (rx_count_t)RX_COUNT_MAX : n; /* it wrapped: stay at the top */
    }
}

/* From the main loop: the oldest byte, or -1 when none waits. */
int port_getc(void)
{
    rx_index_t t = rx_tail;
    int c;
    if (t == rx_head)
        return -1;
    c = rx_buf[t & (RX_RING_SIZE - 1u)];
    rx_tail = (rx_index_t)(t + 1u);
    return c;
}

/* From the main loop: the lost count, read until two reads agree, since the
 * interrupt may change it halfway through a read on an 8-bit CPU. */
uint32_t port_rx_lost(void)
{
    rx_count_t n;
    do
        n = rx_lost_n;
    while (n != rx_lost_n);
    return n;
}

#endif
