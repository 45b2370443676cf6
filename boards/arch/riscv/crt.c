/* crt.c - the C side of RISC-V start-up: paint the stack, run main, exit
 * with its status; and the cycle counter (mcycle/mcycleh). */
#include <stdint.h>
#include "port.h"
#include "stack_paint.h"

extern uint8_t _ebss[], _estack[];
extern int main(void);
void rv_start(void);

void rv_start(void)
{
    stack_paint(_ebss, _estack);
    port_exit(main());
}

/* CSR reads spelled as machine words (csrr a0, mcycle / mcycleh): the
 * rv32imac multilib's -march has no zicsr, so the assembler has no csrr. */
static inline uint32_t csr_mcycle(void)
{
    register uint32_t v __asm__("a0");
    __asm__ volatile(".word 0xB0002573" : "=r"(v));
    return v;
}

static inline uint32_t csr_mcycleh(void)
{
    register uint32_t v __asm__("a0");
    __asm__ volatile(".word 0xB8002573" : "=r"(v));
    return v;
}

uint64_t port_cycles(void)
{
    uint32_t hi, lo;
    do {
        hi = csr_mcycleh();
        lo = csr_mcycle();
    } while (hi != csr_mcycleh());
    return ((uint64_t)hi << 32) | lo;
}
