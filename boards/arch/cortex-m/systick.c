/* systick.c - port_cycles on Cortex-M3 boards: SysTick counts core clocks
 * down from 2^24 - 1; its interrupt extends the count to 64 bits. */
#include <stdint.h>
#include "port.h"
#include "systick.h"

#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
#define SCB_ICSR (*(volatile uint32_t *)0xE000ED04u)
#define ICSR_PENDSTSET (1u << 26)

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
    while (SYST_CVR == 0)
        ; /* the count reloads on the first tick; until then it reads 0 */
}

uint64_t port_cycles(void)
{
    uint32_t w, v;
    do {
        w = wraps;
        v = SYST_CVR;
        /* A wrap whose interrupt is still pending (masked, or not yet
         * taken) has restarted the count: add it by hand. */
        if ((SCB_ICSR & ICSR_PENDSTSET) && v > 0x00800000u)
            w++;
    } while (w != wraps);
    return ((uint64_t)w << 24) | (0x00FFFFFFu - v);
}
