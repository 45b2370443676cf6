/* semihost.c - ending a run on an Arm board under QEMU: semihosting
 * SYS_EXIT_EXTENDED (0x20) with ADP_Stopped_ApplicationExit and the status, so
 * the emulator's exit status is the program's. Run QEMU with
 * -semihosting-config enable=on. */
#include <stdint.h>
#include "port.h"

void port_exit(int status)
{
    volatile uint32_t block[2] = {0x20026u, (uint32_t)status};
    register uint32_t r0 __asm__("r0") = 0x20u;
    register uint32_t r1 __asm__("r1") = (uint32_t)(uintptr_t)block;
    for (;;)
        __asm__ volatile("bkpt 0xab" : : "r"(r0), "r"(r1) : "memory");
}
