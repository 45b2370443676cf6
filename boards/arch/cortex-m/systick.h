/* systick.h - SysTick as the cycle counter of Cortex-M3 boards. */
#ifndef SYSTICK_H
#define SYSTICK_H

/* Start counting; port_cycles then reads the count. */
void systick_start(void);

#endif
