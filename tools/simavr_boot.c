/* simavr_boot.c - simavr_run's bootloader mode, for flashing a firmware
 * through a serial bootloader under simavr (tests/scripts/flash_test.sh).
 *
 * --bootloader HEX puts the Intel HEX image HEX into flash as a programmer
 * writes it: each byte at its address, the later record kept where two give
 * the same byte, and bytes past the end of flash left out (the chip has no
 * such address; stderr counts them). The reset vector moves to the image's
 * first address, as the BOOTRST fuse does with BOOTSZ naming the boot
 * section that starts there: on the ATmega328P 256, 512, 1024 or 2048 words,
 * at 0x7E00, 0x7C00, 0x7800 or 0x7000 (an Uno's optiboot: 256 words, 0x7E00).
 * The firmware ELF, when one is given, is the application already in flash;
 * without one the application section is erased (0xFF), as on a new chip.
 *
 * The mode needs --pty, whose line then behaves as an Arduino's USB serial
 * port: each time a program opens the pseudo-terminal the chip gets an
 * external reset (EXTRF set; stderr says so), as the USB serial chip resets
 * it through DTR when the port is opened (a pty has no DTR), and what the
 * chip sends while no program has it open is lost, with what the terminal
 * still held. The chip starts as after power-on (PORF set).
 *
 * A bootloader's timeouts run against the wall clock of the program at the
 * other end: while the program counter is in the boot section the simulated
 * clock is held to the wall clock at -f (simavr is faster than the chip),
 * and UART0's status reads do not sleep (simavr's AVR_UART_FLAG_POLL_SLEEP
 * makes each poll of an idle line take tens of microseconds).
 *
 * --check-flash HEX: at the end, the flash must hold each byte of HEX.
 * stderr says "simavr_run: flash holds HEX: all N bytes", or how many
 * differ and the first; the exit status is then 1 (unless a signal ended
 * the run: 128 + its number).
 */
#define _XOPEN_SOURCE 700 /* nanosleep */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <time.h>
#include <fcntl.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <simavr/avr_uart.h>
#include <simavr/sim_avr.h>
#include <simavr/sim_regbit.h>
#include "simavr_boot.h"

static const char *boot_hex, *check_hex;
static uint32_t boot_start;
static int watch_fd = -1;
static int line_fd = -1; /* the terminal's side the programs open, for flushing it */
static int attached;     /* the programs that have it open now */
static unsigned steps;
/* The pace while the bootloader runs: a cycle count and when it was reached. */
static int pacing;
static avr_cycle_count_t pace_cycle;
static struct timespec pace_t0;

/* An Intel HEX image read for a flash of size bytes: its bytes in img at
 * their addresses, set[a] where one was given; lo and hi its first and last
 * address in flash, n their count; past the bytes beyond the flash (from
 * past_lo to past_hi); twice the bytes that two records gave. */
struct hex_image {
    uint8_t *img, *set;
    uint32_t lo, hi, n, past, past_lo, past_hi, twice;
};

static int hex_digit(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    return -1;
}

/* The record's bytes from the hex digits after its colon; their count, or
 * -1 when a digit is bad or the checksum does not add up to 0. */
static int hex_record(const char *s, uint8_t *b, int max)
{
    int n = 0, sum = 0;
    while (hex_digit(s[0]) >= 0 && n < max) {
        if (hex_digit(s[1]) < 0)
            return -1;
        b[n] = (uint8_t)(hex_digit(s[0]) << 4 | hex_digit(s[1]));
        sum += b[n++];
        s += 2;
    }
    if ((*s && *s != '\r' && *s != '\n') || n < 5 || n != b[0] + 5 || (sum & 0xFF) != 0)
        return -1;
    return n;
}

static void hex_put(struct hex_image *h, uint32_t size, uint32_t a, uint8_t v)
{
    if (a >= size) {
        if (!h->past++ || a < h->past_lo)
            h->past_lo = a;
        if (a > h->past_hi)
            h->past_hi = a;
        return;
    }
    if (h->set[a])
        h->twice++;
    else if (!h->n++ || a < h->lo)
        h->lo = a;
    if (a > h->hi)
        h->hi = a;
    h->img[a] = v;
    h->set[a] = 1;
}

/* Reads path (records 00 data, 01 end, 02 and 04 the address's upper part,
 * 03 and 05 a start address, which a flash does not hold); 0, or -1 with a
 * message on stderr. */
static int hex_read(const char *path, uint32_t size, struct hex_image *h)
{
    char line[600];
    uint8_t b[260];
    uint32_t base = 0, k, lineno = 0;
    int n;
    FILE *f = fopen(path, "r");
    memset(h, 0, sizeof *h);
    if (!f) {
        perror(path);
        return -1;
    }
    h->img = malloc(size);
    h->set = calloc(size, 1);
    if (!h->img || !h->set) {
        fprintf(stderr, "simavr_run: out of memory\n");
        exit(2);
    }
    while (fgets(line, sizeof line, f)) {
        lineno++;
        if (line[0] == '\r' || line[0] == '\n')
            continue;
        n = line[0] == ':' ? hex_record(line + 1, b, (int)sizeof b) : -1;
        if (n < 0 || b[3] > 5 || ((b[3] == 2 || b[3] == 4) && b[0] != 2)) {
            fprintf(stderr, "simavr_run: %s:%lu: not an Intel HEX record\n", path,
                    (unsigned long)lineno);
            fclose(f);
            return -1;
        }
        if (b[3] == 1)
            break;
        if (b[3] == 2 || b[3] == 4)
            base = (uint32_t)(b[4] << 8 | b[5]) << (b[3] == 2 ? 4 : 16);
        if (b[3] == 0)
            for (k = 0; k < b[0]; k++)
                hex_put(h, size, base + (uint32_t)(b[1] << 8 | b[2]) + k, b[4 + k]);
    }
    fclose(f);
    return 0;
}

static void hex_free(struct hex_image *h)
{
    free(h->img);
    free(h->set);
}

int boot_option(int argc, char **argv, int *i)
{
    if (*i + 1 >= argc)
        return 0;
    if (!strcmp(argv[*i], "--bootloader"))
        boot_hex = argv[++*i];
    else if (!strcmp(argv[*i], "--check-flash"))
        check_hex = argv[++*i];
    else
        return 0;
    return 1;
}

int boot_mode(void)
{
    return boot_hex != NULL;
}

void boot_load(avr_t *avr, int pty)
{
    struct hex_image h;
    uint32_t flash = avr->flashend + 1, words, a, uart_flags = 0;
    if (!boot_hex)
        return;
    if (!pty) {
        fprintf(stderr, "simavr_run: --bootloader needs --pty: the bootloader runs when a "
                        "program opens the line\n");
        exit(2);
    }
    if (hex_read(boot_hex, flash, &h) != 0)
        exit(2);
    for (words = 256; words <= 2048 && h.lo != flash - 2 * words; words *= 2)
        ;
    if (!h.n || words > 2048) {
        fprintf(stderr,
                "simavr_run: %s starts at 0x%04X, not where a boot section of 256, 512, 1024 "
                "or 2048 words starts\n",
                boot_hex, (unsigned)h.lo);
        exit(2);
    }
    for (a = h.lo; a < flash; a++) /* the boot section: the image, else erased */
        avr->flash[a] = h.set[a] ? h.img[a] : 0xFF;
    fprintf(stderr, "simavr_run: bootloader %s: %lu bytes at 0x%04X-0x%04X (BOOTSZ %lu words), "
                    "the reset vector at 0x%04X\n",
            boot_hex, (unsigned long)h.n, (unsigned)h.lo, (unsigned)h.hi, (unsigned long)words,
            (unsigned)h.lo);
    if (h.twice)
        fprintf(stderr, "simavr_run: %s gives %lu bytes twice: the later kept\n", boot_hex,
                (unsigned long)h.twice);
    if (h.past)
        fprintf(stderr,
                "simavr_run: %s has %lu bytes past the end of flash (0x%04X-0x%04X): left out, "
                "the chip has no such address\n",
                boot_hex, (unsigned long)h.past, (unsigned)h.past_lo, (unsigned)h.past_hi);
    hex_free(&h);
    boot_start = flash - 2 * words;
    avr->reset_pc = avr->pc = boot_start;
    avr->codeend = avr->flashend;
    avr_ioctl(avr, AVR_IOCTL_UART_GET_FLAGS('0'), &uart_flags);
    uart_flags &= ~(uint32_t)AVR_UART_FLAG_POLL_SLEEP;
    avr_ioctl(avr, AVR_IOCTL_UART_SET_FLAGS('0'), &uart_flags);
}

void boot_watch(const char *path)
{
    if (!boot_hex)
        return;
    /* opened before the watch starts, so not counted as a program's */
    line_fd = open(path, O_RDWR | O_NOCTTY | O_CLOEXEC);
    watch_fd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (line_fd < 0 || watch_fd < 0 ||
        inotify_add_watch(watch_fd, path, IN_OPEN | IN_CLOSE) < 0) {
        perror("simavr_run: cannot watch the pseudo-terminal");
        exit(2);
    }
}

int boot_line_closed(void)
{
    return boot_hex && attached == 0;
}

/* The opens and closes of the line since the last look: 1 when a program
 * opened it. What came out while it was closed is dropped once the last
 * program has closed it. */
static int line_opened(void)
{
    uint32_t ev[1024]; /* events, aligned as their struct */
    const struct inotify_event *e;
    ssize_t n, k;
    int opened = 0, was = attached;
    while ((n = read(watch_fd, ev, sizeof ev)) > 0) {
        for (k = 0; k < n; k += (ssize_t)(sizeof *e + e->len)) {
            e = (const struct inotify_event *)(const void *)((const char *)ev + k);
            if (e->mask & IN_OPEN) {
                attached++;
                opened = 1;
            }
            if ((e->mask & IN_CLOSE) && attached > 0)
                attached--;
        }
    }
    if (opened || (was && !attached))
        tcflush(line_fd, TCIFLUSH);
    return opened;
}

/* Sleeps while the simulated clock is ahead of the wall clock, counted from
 * when the program counter entered the boot section. */
static void pace(const avr_t *avr)
{
    struct timespec now;
    avr_cycle_count_t c;
    long long ahead;
    if (avr->pc < boot_start) {
        pacing = 0;
        return;
    }
    clock_gettime(CLOCK_MONOTONIC, &now);
    if (!pacing) {
        pacing = 1;
        pace_cycle = avr->cycle;
        pace_t0 = now;
        return;
    }
    c = avr->cycle - pace_cycle;
    ahead = (long long)(c / avr->frequency) * 1000000000LL +
            (long long)(c % avr->frequency * 1000000000ull / avr->frequency) -
            ((now.tv_sec - pace_t0.tv_sec) * 1000000000LL + (now.tv_nsec - pace_t0.tv_nsec));
    if (ahead > 1000000) {
        struct timespec d = {(time_t)(ahead / 1000000000LL), (long)(ahead % 1000000000LL)};
        nanosleep(&d, NULL);
    }
}

void boot_step(avr_t *avr)
{
    if (!boot_hex)
        return;
    if ((++steps & 3u) == 0 && line_opened()) {
        fprintf(stderr, "simavr_run: external reset at cycle %llu: the line was opened\n",
                (unsigned long long)avr->cycle);
        avr_reset(avr);
        avr_regbit_set(avr, avr->reset_flags.extrf);
        pacing = 0;
    }
    pace(avr);
}

int boot_finish(const avr_t *avr)
{
    struct hex_image h;
    uint32_t a, diff = 0, first = 0;
    if (!check_hex)
        return 0;
    if (hex_read(check_hex, avr->flashend + 1, &h) != 0)
        return 1;
    for (a = h.lo; h.n && a <= h.hi; a++)
        if (h.set[a] && avr->flash[a] != h.img[a] && !diff++)
            first = a;
    if (diff)
        fprintf(stderr,
                "simavr_run: flash differs from %s: %lu of its %lu bytes, the first at 0x%04X "
                "(0x%02X, not 0x%02X)\n",
                check_hex, (unsigned long)diff, (unsigned long)h.n, (unsigned)first,
                avr->flash[first], h.img[first]);
    else
        fprintf(stderr, "simavr_run: flash holds %s: all %lu bytes\n", check_hex,
                (unsigned long)h.n);
    if (h.past)
        fprintf(stderr, "simavr_run: %s has %lu bytes past the end of flash\n", check_hex,
                (unsigned long)h.past);
    hex_free(&h);
    return diff != 0 || h.past != 0;
}
