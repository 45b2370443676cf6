/* crt.c - the C side of RISC-V start-up: paint the stack, run main, exit
 * with its status; the trap handler (machine mode), which hands the
 * external interrupt to the board's board_uart_irq and reports any
 * exception as a fault; and the cycle counter (mcycle/mcycleh). */
#include <stdint.h>
#include "board_uart.h"
#include "port.h"
#include "rv_irq.h"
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

#define MCAUSE_MEI 0x8000000Bu /* interrupt bit | machine external interrupt */

static inline uint32_t csr_mcause(void)
{
    register uint32_t v __asm__("a0");
    __asm__ volatile(".word 0x34202573" : "=r"(v)); /* csrr a0, mcause */
    return v;
}

/* mtvec in direct mode needs a 4-byte-aligned handler. */
void rv_trap(void) __attribute__((interrupt("machine"), aligned(4)));

void rv_trap(void)
{
    static const char msg[] = "\n*** fault ***\n";
    const char *p;
    if (csr_mcause() == MCAUSE_MEI) {
        board_uart_irq();
        return;
    }
    for (p = msg; *p; p++)
        port_putc(*p);
    port_exit(3);
}

void rv_irq_enable_external(void)
{
    register uint32_t v __asm__("a0") = (uint32_t)(uintptr_t)rv_trap;
    __asm__ volatile(".word 0x30551073" : : "r"(v)); /* csrw mtvec, a0 */
    v = 1u << 11;
    __asm__ volatile(".word 0x30452073" : : "r"(v)); /* csrs mie, a0: MEIE */
    v = 1u << 3;
    __asm__ volatile(".word 0x30052073" : : "r"(v) : "memory"); /* csrs mstatus, a0: MIE */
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
