/* simavr_run.c - run an AVR firmware under libsimavr with its UART0 wired to
 * stdin/stdout byte for byte, for tests, identity checks and benchmarks, or to
 * a pseudo-terminal for a terminal program or antjam monitor.
 *
 *   simavr_run [-m atmega328p] [-f 16000000] [--cycles] [--max-cycles N] [--pty]
 *              [--real-uart] [--boot-ms N] [--led] [--led-stderr] [--pace] FW.elf
 *   simavr_run --pty --bootloader HEX [--check-flash HEX] [options] [FW.elf]
 *
 * --pty opens a pseudo-terminal (raw), prints "simavr_run: char device
 * redirected to /dev/pts/N (label uart0)" on stderr, as QEMU's -serial pty
 * does, and wires UART0 to it both ways instead of stdin/stdout. The runner
 * keeps the terminal's other end open itself, so what the firmware prints
 * before anyone attaches waits in the terminal (up to its buffer, then the
 * firmware waits) instead of being lost.
 *
 * Input waits until the firmware has turned its receiver on, so a script
 * piped in loses none of its first bytes. By default it then goes in as fast
 * as simavr's UART takes it, which holds up to 63 bytes and tells the runner
 * when it is full (flow control no real line has). --real-uart makes the line
 * a real one: the bytes arrive at 115200 baud, 8N1 (one every 10 bit times
 * of the -f clock), whether or not the firmware reads them, and the UART holds
 * RX_DEPTH of them unread, as the ATmega328P's USART does (a 2-byte FIFO and
 * its shift register); a byte that arrives while RX_DEPTH wait is lost, an
 * overrun. simavr's UART cannot take bytes that fast: it raises RXC once per
 * byte time of its own, which counts a parity bit (11 bits at the 117647 baud
 * of UBRR0 = 16 with U2X0: 1496 cycles at 16 MHz, where 115200 8N1 is 1389),
 * so a firmware that reads every byte at once would still fall behind by one
 * byte in 13. Where its byte time is the longer, the bytes come at that pace. At the end (or on SIGTERM or SIGINT) the runner then says on
 * stderr "simavr_run: real UART: N bytes received, M lost to overrun".
 *
 * --boot-ms N plays an Uno's bootloader after the reset that opening its
 * port causes: for N ms the firmware does not start, and whatever comes in
 * meanwhile is read and thrown away (tests/scripts/monitor_pty_test.sh: antjam monitor
 * must wait for the prompt).
 *
 * --led reports each change of pin PB5 (the Uno's LED, D13) as a line
 * "# led on cycle=N" or "# led off cycle=N" (N the CPU cycle it happened at)
 * on stdout, in order with the UART's bytes, or on stderr with --pty.
 * --led-stderr is --led with the lines on stderr, for a terminal (make run:
 * tools/term_run gives stderr's lines CR LF ends on a raw terminal).
 *
 * --pace runs the board at its own clock rate, -f cycles per second of wall
 * time, instead of as fast as the host can (tools/pace.c): its lines,
 * its LED and the line's input then come when they would on the chip. The
 * bytes are the same either way; only wall time differs.
 *
 * --bootloader HEX runs a bootloader from the boot section, reset each time a
 * program opens the pty, and --check-flash HEX compares the flash with an
 * image at the end: tools/simavr_boot.c.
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
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/select.h>
#include <unistd.h>

#include <simavr/avr_ioport.h>
#include <simavr/avr_uart.h>
#include <simavr/sim_avr.h>
#include <simavr/sim_elf.h>
#include "monitor/tty.h"
#include "simavr_boot.h"
#include "pace.h"

#define GPIOR0_DATA_ADDR 0x3E /* I/O 0x1E */
#define LINE_BAUD 115200u
#define RX_DEPTH 3u /* bytes the USART holds unread: its FIFO of 2, the shift register */

static avr_irq_t *uart_in;
/* xoff: simavr's UART has no room, or (until its first XON) the firmware has
 * not turned the receiver on yet; listening: it has. */
static int xoff = 1, listening, stdin_open = 1;
static int in_fd = STDIN_FILENO;
static int pty_fd = -1; /* the pseudo-terminal's master side with --pty */
static int out_dirty;   /* stdout has bytes not flushed yet */
static volatile sig_atomic_t stop_signal;
static FILE *led_out; /* --led: stdout, or stderr with --pty or --led-stderr */
static struct pace pace;
static int pacing; /* --pace */

/* --real-uart: the line's timing and what it lost. */
static int real_uart;
static avr_uart_t *uart0;             /* its receive FIFO's fill */
static avr_cycle_count_t byte_cycles; /* one byte on the line at LINE_BAUD */
static avr_cycle_count_t next_byte;   /* when the line is free for the next */
static int pending = -1;              /* a byte read from the input, not yet sent */
static unsigned long rx_in, rx_overrun;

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
        if (!boot_line_closed())
            pty_put(c);
        return;
    }
    if (fwrite(&c, 1, 1, stdout) != 1)
        exit(0); /* the reader went away */
    out_dirty = 1;
    if (c == '\n') {
        fflush(stdout);
        out_dirty = 0;
    }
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
    fprintf(led_out, "# led %s cycle=%llu\n", lit ? "on" : "off", (unsigned long long)avr->cycle);
    fflush(led_out);
}

static void on_xon(struct avr_irq_t *irq, uint32_t value, void *param)
{
    (void)irq;
    (void)value;
    (void)param;
    xoff = 0;
    listening = 1;
}

static void on_xoff(struct avr_irq_t *irq, uint32_t value, void *param)
{
    (void)irq;
    (void)value;
    (void)param;
    xoff = 1;
}

/* One byte of input if one is waiting (never blocks), or -1. */
static int read_input(void)
{
    fd_set fds;
    struct timeval tv = {0, 0};
    unsigned char c;
    if (!stdin_open)
        return -1;
    FD_ZERO(&fds);
    FD_SET(in_fd, &fds);
    if (select(in_fd + 1, &fds, NULL, NULL, &tv) <= 0)
        return -1;
    if (read(in_fd, &c, 1) != 1) {
        /* stdin ends for good; a pty only has nothing just now */
        if (pty_fd < 0)
            stdin_open = 0;
        return -1;
    }
    return c;
}

/* Feed one input byte to the UART when it has room and one is waiting. */
static void feed_input(void)
{
    int c;
    if (xoff || (c = read_input()) < 0)
        return;
    avr_raise_irq(uart_in, (uint32_t)c);
}

/* --real-uart, once the line is free (avr->cycle >= next_byte): the next
 * byte goes out on it, into the UART unless RX_DEPTH bytes wait unread. */
static void line_step(avr_t *avr)
{
    unsigned fill;
    if (!listening)
        return;
    if (pending < 0) {
        pending = read_input();
        if (pending < 0)
            return;
        if (next_byte < avr->cycle)
            next_byte = avr->cycle; /* the line was idle: this byte starts now */
        return;
    }
    rx_in++;
    fill = (unsigned)(uart0->input.write - uart0->input.read) & (uart_fifo_fifo_size - 1u);
    if (fill >= RX_DEPTH)
        rx_overrun++;
    else
        avr_raise_irq(uart_in, (uint32_t)pending);
    /* simavr sets its byte time when the firmware sets the baud rate */
    next_byte += byte_cycles > uart0->cycles_per_byte ? byte_cycles : uart0->cycles_per_byte;
    pending = read_input(); /* the next one, if it is there already */
}

/* --boot-ms: for ms milliseconds, read whatever comes in and drop it. */
static void swallow_input(unsigned long ms)
{
    struct timespec t0, t;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (;;) {
        struct pollfd p = {in_fd, POLLIN, 0};
        unsigned char c[64];
        long left;
        clock_gettime(CLOCK_MONOTONIC, &t);
        left = (long)ms - ((t.tv_sec - t0.tv_sec) * 1000L + (t.tv_nsec - t0.tv_nsec) / 1000000L);
        if (left <= 0)
            return;
        if (poll(&p, 1, (int)left) > 0 && (p.revents & POLLIN))
            if (read(in_fd, c, sizeof c) == 0 && pty_fd < 0)
                return; /* stdin ended */
    }
}

static void on_stop_signal(int sig)
{
    stop_signal = sig;
}

/* UART0's state, for the fill of its receive FIFO: the io module of kind
 * "uart" named '0'. */
static avr_uart_t *find_uart0(avr_t *avr)
{
    avr_io_t *io;
    for (io = avr->io_port; io; io = io->next)
        if (io->kind && !strcmp(io->kind, "uart") && ((avr_uart_t *)io)->name == '0')
            return (avr_uart_t *)io;
    return NULL;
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

/* --pace: what a host too slow (or too loaded) to keep up cost. */
static void pace_report(void)
{
    if (pacing && pace.lost_ns)
        fprintf(stderr, "simavr_run: --pace: the host fell behind, %llu ms of board time given up\n",
                (unsigned long long)(pace.lost_ns / 1000000u));
}

static void usage(void)
{
    fprintf(stderr,
            "usage: simavr_run [-m MCU] [-f HZ] [--cycles] [--max-cycles N] [--pty] "
            "[--real-uart] [--boot-ms N] [--led] [--led-stderr] [--pace] FW.elf\n"
            "       simavr_run --pty --bootloader HEX [--check-flash HEX] [options] [FW.elf]\n");
    exit(2);
}

int main(int argc, char **argv)
{
    const char *mcu = "atmega328p", *path = NULL;
    unsigned long freq = 16000000ul;
    unsigned long long max_cycles = 0;
    int show_cycles = 0, use_pty = 0, led = 0, i, saved, state;
    unsigned long boot_ms = 0;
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
        else if (!strcmp(argv[i], "--led-stderr"))
            led = 2;
        else if (!strcmp(argv[i], "--pace"))
            pacing = 1;
        else if (!strcmp(argv[i], "--real-uart"))
            real_uart = 1;
        else if (!strcmp(argv[i], "--boot-ms") && i + 1 < argc)
            boot_ms = strtoul(argv[++i], NULL, 10);
        else if (!strcmp(argv[i], "--max-cycles") && i + 1 < argc)
            max_cycles = strtoull(argv[++i], NULL, 10);
        else if (boot_option(argc, argv, &i))
            ;
        else if (argv[i][0] == '-' || path)
            usage();
        else
            path = argv[i];
    }
    if (!path && !boot_mode())
        usage();

    /* The ELF loader talks on stdout; keep stdout for the UART alone. */
    fflush(stdout);
    saved = dup(STDOUT_FILENO);
    dup2(STDERR_FILENO, STDOUT_FILENO);
    memset(&fw, 0, sizeof fw);
    if (path && elf_read_firmware(path, &fw) != 0) {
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
    if (path)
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
    led_out = use_pty || led == 2 ? stderr : stdout;
    if (led)
        avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('B'), IOPORT_IRQ_PIN5),
                                on_led, avr);
    if (real_uart) {
        uart0 = find_uart0(avr);
        if (!uart0) {
            fprintf(stderr, "simavr_run: --real-uart: no UART0 on %s\n", mcu);
            return 2;
        }
        byte_cycles = (avr_cycle_count_t)((freq * 10ull + LINE_BAUD / 2u) / LINE_BAUD);
    }
    boot_load(avr, use_pty);
    if (use_pty) {
        const char *pty_name = open_pty();
        fprintf(stderr, "simavr_run: char device redirected to %s (label uart0)\n", pty_name);
        fflush(stderr);
        boot_watch(pty_name);
    }
    signal(SIGTERM, on_stop_signal);
    signal(SIGINT, on_stop_signal);
    if (boot_ms)
        swallow_input(boot_ms);
    if (pacing)
        pace_start(&pace, freq, avr->cycle);

    for (;;) {
        state = avr_run(avr);
        if (state == cpu_Done || state == cpu_Crashed)
            break;
        ++n;
        if (pacing)
            pace_step(&pace, avr->cycle);
        if (real_uart) {
            /* Poll the input every 1024 instructions; a burst already read
             * goes on at the line's pace. */
            if (avr->cycle >= next_byte && (pending >= 0 || (n & 0x3FFu) == 0))
                line_step(avr);
        } else if ((n & 0x3FFu) == 0) {
            feed_input();
        }
        if ((n & 0x3FFu) == 0) {
            if (out_dirty) { /* a prompt has no line end to flush it */
                fflush(stdout);
                out_dirty = 0;
            }
            if (stop_signal)
                break;
            boot_step(avr);
        }
        if (max_cycles && avr->cycle > max_cycles) {
            fflush(stdout);
            fprintf(stderr, "simavr_run: over %llu cycles\n", max_cycles);
            pace_report();
            return 124;
        }
    }
    fflush(stdout);
    if (real_uart)
        fprintf(stderr, "simavr_run: real UART: %lu bytes received, %lu lost to overrun\n",
                rx_in, rx_overrun);
    pace_report();
    if (boot_finish(avr) && !stop_signal)
        return 1;
    if (stop_signal)
        return 128 + stop_signal;
    if (show_cycles)
        fprintf(stderr, "cycles=%llu\n", (unsigned long long)avr->cycle);
    if (state == cpu_Crashed) {
        fprintf(stderr, "simavr_run: the firmware crashed\n");
        return 3;
    }
    return avr->data[GPIOR0_DATA_ADDR];
}
