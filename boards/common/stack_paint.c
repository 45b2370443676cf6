/* stack_paint.c - peak stack by painting: free RAM between the end of .bss
 * and the top of the stack is filled with a pattern at reset; the lowest byte
 * that no longer holds it marks the deepest the stack has been. */
#include <stdint.h>
#include "port.h"
#include "stack_paint.h"

#define PAINT 0xA5u
#define LIVE_MARGIN 64u /* bytes below the reset-time stack pointer left alone */

#ifdef __AVR__
/* The bounds are link-time constants (crt_avr.c paints from the end of .bss
 * to RAMEND): no RAM to remember them in. */
#include <avr/io.h>
extern uint8_t __bss_end;
#define paint_lo (&__bss_end)
#define paint_top ((uint8_t *)RAMEND + 1)
#else
static uint8_t *paint_lo, *paint_top;
#endif

void stack_paint(uint8_t *lo, uint8_t *hi)
{
    uint8_t *p;
    /* The live stack begins at the current frame: stop a margin below it. */
    uintptr_t stop = (uintptr_t)__builtin_frame_address(0) - LIVE_MARGIN;
#ifndef __AVR__
    paint_lo = lo;
    paint_top = hi;
#endif
    for (p = lo; (uintptr_t)p < stop && p < hi; p++)
        *p = PAINT;
}

uint32_t port_stack_peak(void)
{
    uint8_t *p = paint_lo;
#ifndef __AVR__
    if (!paint_lo)
        return 0;
#endif
    while (p < paint_top && *p == PAINT)
        p++;
    return (uint32_t)(paint_top - p);
}
