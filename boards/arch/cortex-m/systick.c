/* systick.c - port_cycles on Cortex-M3 boards: SysTick counts core clocks
 * down from 2^24 - 1; its interrupt extends the count to 64 bits. */
#include <stdint.h>
#include "port.h"
#include "systick.h"

#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)

static volatile uint32_t wraps;

void SysTick_Handler(void)
{
    wraps++;
}

void systick_start(void)
{
    SYST_RVR = 0x00FFFFFFu;
    SYST_CVR = 0;
    SYST_CSR = 7u; /* enable, interrupt, core clock */
}

uint64_t port_cycles(void)
{
    uint32_t w, v;
    do {
        w = wraps;
        v = SYST_CVR;
    } while (w != wraps);
    return ((uint64_t)w << 24) | (0x00FFFFFFu - v);
}
