/* fuzz_statline.c - libFuzzer target for the monitor's line parser
 * (cli/monitor/statline.h): any bytes, cut into lines at LF as a serial line
 * would be, go through one parser state. Besides what ASan and UBSan catch,
 * it checks the promises statline.h makes:
 *   - data (record, end, header) is accepted only with a matching checksum,
 *     the one of the protocol version the state holds: "*hhhh" (CRC-16) for
 *     2, "*hh" (XOR) for 1, none for a version not known;
 *   - a bad checksum is reported only when the checksum's form is there and
 *     its value does not match;
 *   - a record starts with t=<whole number> and has at least one more field;
 *   - a plot line never ends in a checksum's form, and a plot header comes
 *     only right after "OK running";
 *   - every key and value is a NUL-terminated string inside the line's copy
 *     or the state's header;
 *   - the same line under the same state gets the same answer.
 *   make fuzz-statline   (corpus: tests/fuzz/corpus/statline)
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "text/cksum.h"
#include "monitor/statline.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int inside(const char *p, const char *buf)
{
    return p >= buf && p <= buf + STATLINE_MAX_LINE && memchr(p, '\0', (size_t)(buf + STATLINE_MAX_LINE + 1 - p));
}

static int hex_up(char c)
{
    return (c >= '0' && c <= '9') ? c - '0' : (c >= 'A' && c <= 'F') ? c - 'A' + 10 : -1;
}

/* The checksum's hex digits under version proto (0: none). */
static size_t digits(unsigned proto)
{
    return proto == 2 ? 4u : proto == 1 ? 2u : 0u;
}

/* Whether s[0 .. n-1] ends in "*" and the version's hex digits. */
static int sum_form(unsigned proto, const char *s, size_t n)
{
    size_t d = digits(proto), i;
    if (d == 0 || n < d + 1 || s[n - d - 1] != '*')
        return 0;
    for (i = n - d; i < n; i++)
        if (hex_up(s[i]) < 0)
            return 0;
    return 1;
}

/* Whether s[0 .. n-1] ends in a checksum that matches, by a second reading:
 * version 2 through cksum_line_ok (core/text/cksum.h), version 1 by hand. */
static int sum_ok(unsigned proto, const char *s, size_t n)
{
    if (!sum_form(proto, s, n))
        return 0;
    if (proto == 2)
        return cksum_line_ok(s, (unsigned)n);
    return statline_xor(s, n - 3) == (unsigned)(hex_up(s[n - 2]) * 16 + hex_up(s[n - 1]));
}

static void check_line(statline_state_t *st, const char *s, size_t n)
{
    static statline_line_t l, again;
    static statline_state_t before, st2;
    statline_kind_t k, k2;
    unsigned i;
    before = *st;
    k = statline_parse(st, s, n, &l);
    if (k != l.kind)
        abort();
    if ((k == STATLINE_RECORD || k == STATLINE_END || k == STATLINE_HEADER) && !sum_ok(before.proto, s, n))
        abort();
    if (k == STATLINE_BAD_SUM && (!sum_form(before.proto, s, n) || sum_ok(before.proto, s, n)))
        abort();
    /* Plot lines have no checksum, and a plot header comes only right after
     * OK running. */
    if ((k == STATLINE_PLOT || k == STATLINE_PLOT_HEADER) && sum_form(before.proto, s, n))
        abort();
    if (k == STATLINE_PLOT_HEADER && !before.after_running)
        abort();
    if (st->proto > 2)
        abort();
    if (k == STATLINE_RECORD &&
        (l.n < 2 || strcmp(l.key[0], "t") != 0 || !l.val[0][0] || !statline_field(&l, "t")))
        abort();
    if (l.n > STATLINE_MAX_FIELDS)
        abort();
    for (i = 0; i < l.n; i++) {
        if (!inside(l.key[i], l.buf) && !inside(l.key[i], st->hdr) &&
            strcmp(l.key[i], "version") != 0)
            abort();
        if (!inside(l.val[i], l.buf) && l.val[i][0] != '\0')
            abort();
        if (!l.key[i][0])
            abort();
    }
    if (strlen(l.text) > STATLINE_MAX_LINE)
        abort();
    /* The same line under the state it met gives the same kind. */
    st2 = before;
    k2 = statline_parse(&st2, s, n, &again);
    if (k2 != k || again.n != l.n)
        abort();
}

/* Random bytes almost never carry a matching checksum, so the grammar behind
 * it would go untested: when the input's first byte is odd, every line that
 * ends in "*" and as many characters as the state's version has digits
 * ("*????" or "*??") gets its true checksum written there first. */
static void fix_sum(unsigned proto, char *s, size_t n)
{
    static const char hex[] = "0123456789ABCDEF";
    size_t d = digits(proto), i;
    unsigned x;
    if (d == 0 || n < d + 1 || s[n - d - 1] != '*')
        return;
    x = proto == 2 ? cksum_crc(s, (unsigned)(n - d - 1)) : statline_xor(s, n - d - 1);
    for (i = 0; i < d; i++)
        s[n - 1 - i] = hex[(x >> (4 * i)) & 15u];
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static statline_state_t st;
    static char copy[4 * STATLINE_MAX_LINE];
    const char *s = (const char *)data, *end = s + size;
    int fix = size > 0 && (data[0] & 1u);
    statline_init(&st);
    /* The whole input as one line, then line by line. */
    check_line(&st, s, size);
    statline_init(&st);
    while (s < end) {
        const char *nl = memchr(s, '\n', (size_t)(end - s));
        size_t n = nl ? (size_t)(nl - s) : (size_t)(end - s);
        const char *next = nl ? nl + 1 : end;
        if (n && s[n - 1] == '\r')
            n--;
        if (fix && n <= sizeof copy) {
            memcpy(copy, s, n);
            fix_sum(st.proto, copy, n);
            check_line(&st, copy, n);
        } else {
            check_line(&st, s, n);
        }
        s = next;
    }
    return 0;
}
