/* stack_paint.h - measure peak stack use: paint free RAM before main, find
 * the deepest overwritten byte after. */
#ifndef STACK_PAINT_H
#define STACK_PAINT_H

#include <stdint.h>

/* Fill [lo, hi) with the paint byte, stopping short of the live stack. */
void stack_paint(uint8_t *lo, uint8_t *hi);

#endif
