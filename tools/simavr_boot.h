/* simavr_boot.h - simavr_run's bootloader mode (tools/simavr_boot.c): a
 * bootloader image in the boot section, the chip reset each time a program
 * opens the serial line, and the flash compared with an image at the end. */
#ifndef SIMAVR_BOOT_H
#define SIMAVR_BOOT_H

#include <simavr/sim_avr.h>

/* Takes argv[*i] (and its argument, moving *i on) when it is --bootloader
 * HEX or --check-flash HEX; returns 1 when it did. */
int boot_option(int argc, char **argv, int *i);
/* --bootloader was given: the firmware ELF is then optional. */
int boot_mode(void);
/* After the firmware is loaded and UART0 wired: the bootloader into flash,
 * the reset vector on its first address. Exits with 2 on a bad image, or
 * when pty is 0 (the mode needs --pty). */
void boot_load(avr_t *avr, int pty);
/* With --bootloader: from now on each open of the pseudo-terminal at path
 * by a program is an external reset, and the line is closed while none has
 * it open. */
void boot_watch(const char *path);
/* With --bootloader: no program has the line open, so what UART0 sends is
 * lost. */
int boot_line_closed(void);
/* Every 1024 instructions: a reset for an open of the line, and the clock
 * held to the wall clock while the bootloader runs. */
void boot_step(avr_t *avr);
/* At the end: --check-flash's verdict on stderr; 1 when the flash differs. */
int boot_finish(const avr_t *avr);

#endif
