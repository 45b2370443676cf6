/* rv_irq.h - interrupts on RISC-V boards (machine mode): crt.c's trap
 * handler takes the machine external interrupt to board_uart_irq. */
#ifndef RV_IRQ_H
#define RV_IRQ_H

/* Point mtvec at the trap handler and enable the machine external
 * interrupt (mie.MEIE, then mstatus.MIE); the board's interrupt
 * controller (the PLIC on virt) must route the UART to it. */
void rv_irq_enable_external(void);

#endif
