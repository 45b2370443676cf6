/* simavr_run.c - run an AVR firmware under libsimavr with its UART0 wired to
 * stdin/stdout byte for byte, for tests, identity checks and benchmarks, or to
 * a pseudo-terminal for a terminal program or antjam monitor.
 *
 *   simavr_run [-m atmega328p] [-f 16000000] [--cycles] [--max-cycles N] [--led] [--pty] FW.elf
 *
 * --pty opens a pseudo-terminal (raw), prints "simavr_run: char device
 * redirected to /dev/pts/N (label uart0)" on stderr, as QEMU's -serial pty
 * does, and wires UART0 to it both ways instead of stdin/stdout. The runner
 * keeps the terminal's other end open itself, so what the firmware prints
 * before anyone attaches waits in the terminal (up to its buffer, then the
 * firmware waits) instead of being lost.
 *
 * --led reports each change of pin PB5 (the Uno's LED, D13) as a line
 * "# led on cycle=N" or "# led off cycle=N" (N the CPU cycle it happened at)
 * on stdout, in order with the UART's bytes, or on stderr with --pty.
 *
 * The run ends when the firmware sleeps with interrupts off (what port_exit
 * does on AVR); the exit status is then the byte in GPIOR0, where port_exit
 * left the program's status. A crash ends with 3, running past --max-cycles
 * with 124. --cycles prints "cycles=N" (simavr is cycle-accurate) on stderr.
 */
#define _XOPEN_SOURCE 700 /* posix_openpt, grantpt, ptsname */
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/select.h>
#include <unistd.h>

#include <simavr/avr_ioport.h>
#include <simavr/avr_uart.h>
#include <simavr/sim_avr.h>
#include <simavr/sim_elf.h>
#include "tty.h"

#define GPIOR0_DATA_ADDR 0x3E /* I/O 0x1E */

static avr_irq_t *uart_in;
static int xoff, stdin_open = 1;
static int in_fd = STDIN_FILENO;
static int pty_fd = -1; /* the pseudo-terminal's master side with --pty */

/* A byte to the pseudo-terminal; when its buffer is full, wait for the reader
 * (the simulated CPU waits with us, as on a UART with flow control). */
static void pty_put(unsigned char c)
{
    for (;;) {
        ssize_t w = write(pty_fd, &c, 1);
        struct pollfd p = {pty_fd, POLLOUT, 0};
        if (w == 1)
            return;
        if (w < 0 && errno != EAGAIN && errno != EINTR) {
            perror("simavr_run: pty");
            exit(1);
        }
        poll(&p, 1, 100);
    }
}

static void on_uart_out(struct avr_irq_t *irq, uint32_t value, void *param)
{
    unsigned char c = (unsigned char)value;
    (void)irq;
    (void)param;
    if (pty_fd >= 0) {
        pty_put(c);
        return;
    }
    if (fwrite(&c, 1, 1, stdout) != 1)
        exit(0); /* the reader went away */
    if (c == '\n')
        fflush(stdout);
}

/* PB5: the LED, reported when it changes. */
static void on_led(struct avr_irq_t *irq, uint32_t value, void *param)
{
    static int lit;
    const avr_t *avr = (const avr_t *)param;
    (void)irq;
    if ((value != 0) == lit)
        return;
    lit = value != 0;
    fprintf(pty_fd >= 0 ? stderr : stdout, "# led %s cycle=%llu\n", lit ? "on" : "off",
            (unsigned long long)avr->cycle);
    fflush(pty_fd >= 0 ? stderr : stdout);
}

static void on_xon(struct avr_irq_t *irq, uint32_t value, void *param)
{
    (void)irq;
    (void)value;
    (void)param;
    xoff = 0;
}

static void on_xoff(struct avr_irq_t *irq, uint32_t value, void *param)
{
    (void)irq;
    (void)value;
    (void)param;
    xoff = 1;
}

/* Feed one input byte to the UART when it has room and one is waiting. */
static void feed_input(void)
{
    fd_set fds;
    struct timeval tv = {0, 0};
    unsigned char c;
    if (!stdin_open || xoff)
        return;
    FD_ZERO(&fds);
    FD_SET(in_fd, &fds);
    if (select(in_fd + 1, &fds, NULL, NULL, &tv) <= 0)
        return;
    if (read(in_fd, &c, 1) != 1) {
        /* stdin ends for good; a pty only has nothing just now */
        if (pty_fd < 0)
            stdin_open = 0;
        return;
    }
    avr_raise_irq(uart_in, c);
}

/* A raw pseudo-terminal (no echo, no CR/LF translation: the bytes as the UART
 * sends them), its slave side held open; returns its path. */
static const char *open_pty(void)
{
    const char *name;
    int slave;
    pty_fd = posix_openpt(O_RDWR | O_NOCTTY);
    if (pty_fd < 0 || grantpt(pty_fd) != 0 || unlockpt(pty_fd) != 0 ||
        !(name = ptsname(pty_fd))) {
        perror("simavr_run: cannot open a pseudo-terminal");
        exit(2);
    }
    slave = open(name, O_RDWR | O_NOCTTY);
    if (slave < 0 || tty_raw(slave, B115200, NULL) != 0) {
        perror("simavr_run: cannot open the pseudo-terminal");
        exit(2);
    }
    fcntl(pty_fd, F_SETFL, fcntl(pty_fd, F_GETFL) | O_NONBLOCK);
    in_fd = pty_fd;
    return name; /* the slave stays open until the runner exits */
}

static void usage(void)
{
    fprintf(stderr,
            "usage: simavr_run [-m MCU] [-f HZ] [--cycles] [--max-cycles N] [--led] [--pty] "
            "FW.elf\n");
    exit(2);
}

int main(int argc, char **argv)
{
    const char *mcu = "atmega328p", *path = NULL;
    unsigned long freq = 16000000ul;
    unsigned long long max_cycles = 0;
    int show_cycles = 0, use_pty = 0, led = 0, i, saved, state;
    uint32_t flags = 0;
    elf_firmware_t fw;
    avr_t *avr;
    unsigned long n = 0;

    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "-m") && i + 1 < argc)
            mcu = argv[++i];
        else if (!strcmp(argv[i], "-f") && i + 1 < argc)
            freq = strtoul(argv[++i], NULL, 10);
        else if (!strcmp(argv[i], "--cycles"))
            show_cycles = 1;
        else if (!strcmp(argv[i], "--pty"))
            use_pty = 1;
        else if (!strcmp(argv[i], "--led"))
            led = 1;
        else if (!strcmp(argv[i], "--max-cycles") && i + 1 < argc)
            max_cycles = strtoull(argv[++i], NULL, 10);
        else if (argv[i][0] == '-' || path)
            usage();
        else
            path = argv[i];
    }
    if (!path)
        usage();

    /* The ELF loader talks on stdout; keep stdout for the UART alone. */
    fflush(stdout);
    saved = dup(STDOUT_FILENO);
    dup2(STDERR_FILENO, STDOUT_FILENO);
    memset(&fw, 0, sizeof fw);
    if (elf_read_firmware(path, &fw) != 0) {
        fprintf(stderr, "simavr_run: cannot read %s\n", path);
        return 2;
    }
    avr = avr_make_mcu_by_name(mcu);
    if (!avr) {
        fprintf(stderr, "simavr_run: unknown MCU %s\n", mcu);
        return 2;
    }
    avr_init(avr);
    fw.frequency = (uint32_t)freq;
    avr_load_firmware(avr, &fw);
    avr->frequency = (uint32_t)freq;
    fflush(stdout);
    dup2(saved, STDOUT_FILENO);
    close(saved);

    avr_ioctl(avr, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
    flags &= ~(uint32_t)AVR_UART_FLAG_STDIO;
    avr_ioctl(avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
    avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT),
                            on_uart_out, NULL);
    avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON),
                            on_xon, NULL);
    avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF),
                            on_xoff, NULL);
    uart_in = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
    if (led)
        avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('B'), IOPORT_IRQ_PIN5),
                                on_led, avr);
    if (use_pty) {
        fprintf(stderr, "simavr_run: char device redirected to %s (label uart0)\n", open_pty());
        fflush(stderr);
    }

    for (;;) {
        state = avr_run(avr);
        if (state == cpu_Done || state == cpu_Crashed)
            break;
        if ((++n & 0x3FFu) == 0)
            feed_input();
        if (max_cycles && avr->cycle > max_cycles) {
            fflush(stdout);
            fprintf(stderr, "simavr_run: over %llu cycles\n", max_cycles);
            return 124;
        }
    }
    fflush(stdout);
    if (show_cycles)
        fprintf(stderr, "cycles=%llu\n", (unsigned long long)avr->cycle);
    if (state == cpu_Crashed) {
        fprintf(stderr, "simavr_run: the firmware crashed\n");
        return 3;
    }
    return avr->data[GPIOR0_DATA_ADDR];
}
