/* fuzz_console.c - libFuzzer target for the console's input (core/console/console.h):
 * any bytes, fed one at a time with a console_poll after each, as a board's
 * loop does, so that runs start, stream and get stopped in between. Besides
 * what ASan and UBSan catch, it checks what the console promises:
 *   - the line being typed never holds more than CONSOLE_LINE_MAX characters;
 *   - one byte and one poll never send more than a bounded amount of text;
 *   - whatever came before, Ctrl-C leaves it idle at the prompt, and then
 *     `status` gets exactly "state=idle" and OK.
 * Inputs are cut at 1024 bytes: a run does one MCS (L <= 500 by default)
 * per byte, which keeps every input fast.
 *   make fuzz-console   (corpus: tests/fuzz/corpus/console)
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "console/console.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define MAX_INPUT 1024u
/* More than help, or a stats line, the end line, OK and the prompt with the
 * half-typed line shown again. */
#define MAX_PER_BYTE 2048u

static console_t con;
static char tail[64];
static unsigned sent;

static void put(void *ctx, char c)
{
    (void)ctx;
    memmove(tail, tail + 1, sizeof tail - 1);
    tail[sizeof tail - 1] = c;
    sent++;
}

static const aj_out_t out = {put, NULL};

static int ends_with(const char *s)
{
    size_t n = strlen(s);
    return memcmp(tail + sizeof tail - n, s, n) == 0;
}

static void feed(int byte)
{
    sent = 0;
    console_feed(&con, byte);
    console_poll(&con);
    if (con.len > CONSOLE_LINE_MAX || sent > MAX_PER_BYTE)
        abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const console_board_t b = {"fuzz", 1, NULL};
    const char *s;
    size_t i;
    memset(tail, 0, sizeof tail);
    console_init(&con, &out, &b);
    if (size > MAX_INPUT)
        size = MAX_INPUT;
    for (i = 0; i < size; i++)
        feed(data[i]);
    feed(3);
    if (console_poll(&con) || !ends_with("\n> "))
        abort();
    for (s = "status\r"; *s; s++)
        feed(*s);
    if (!ends_with("status\nstate=idle\nOK\n> "))
        abort();
    return 0;
}
