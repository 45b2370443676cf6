/* fuzz_statline.c - libFuzzer target for the monitor's line parser
 * (cli/statline.h): any bytes, cut into lines at LF as a serial line
 * would be, go through one parser state. Besides what ASan and UBSan catch,
 * it checks the promises statline.h makes:
 *   - data (record, end, header) is accepted only with a matching *hh;
 *   - a bad checksum is reported only when *hh is there and does not match;
 *   - a record starts with t=<whole number> and has at least one more field;
 *   - every key and value is a NUL-terminated string inside the line's copy
 *     or the state's header;
 *   - the same line under the same state gets the same answer.
 *   make fuzz-statline   (corpus: tests/fuzz/corpus/statline)
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "cksum.h"
#include "statline.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int inside(const char *p, const char *buf)
{
    return p >= buf && p <= buf + SL_MAX_LINE && memchr(p, '\0', (size_t)(buf + SL_MAX_LINE + 1 - p));
}

static int hex_up(char c)
{
    return (c >= '0' && c <= '9') ? c - '0' : (c >= 'A' && c <= 'F') ? c - 'A' + 10 : -1;
}

/* Whether s[0 .. n-1] ends in a "*hh" that matches, by a second reading. */
static int sum_ok(const char *s, size_t n)
{
    if (n < 3 || s[n - 3] != '*' || hex_up(s[n - 2]) < 0 || hex_up(s[n - 1]) < 0)
        return 0;
    return cksum_xor(s, (unsigned)(n - 3)) == (unsigned)(hex_up(s[n - 2]) * 16 + hex_up(s[n - 1]));
}

static void check_line(sl_state_t *st, const char *s, size_t n)
{
    static sl_line_t l, again;
    static sl_state_t before, st2;
    sl_kind_t k, k2;
    unsigned i;
    before = *st;
    k = sl_parse(st, s, n, &l);
    if (k != l.kind)
        abort();
    if ((k == SL_RECORD || k == SL_END || k == SL_HEADER) && !sum_ok(s, n))
        abort();
    if (k == SL_BAD_SUM && (n < 3 || s[n - 3] != '*' || sum_ok(s, n)))
        abort();
    if (k == SL_RECORD &&
        (l.n < 2 || strcmp(l.key[0], "t") != 0 || !l.val[0][0] || !sl_field(&l, "t")))
        abort();
    if (l.n > SL_MAX_FIELDS)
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
    if (strlen(l.text) > SL_MAX_LINE)
        abort();
    /* The same line under the state it met gives the same kind. */
    st2 = before;
    k2 = sl_parse(&st2, s, n, &again);
    if (k2 != k || again.n != l.n)
        abort();
}

/* Random bytes almost never carry a matching checksum, so the grammar behind
 * it would go untested: when the input's first byte is odd, every line that
 * ends in "*??" gets its true checksum written there first. */
static void fix_sum(char *s, size_t n)
{
    static const char hex[] = "0123456789ABCDEF";
    unsigned x;
    if (n < 3 || s[n - 3] != '*')
        return;
    x = cksum_xor(s, (unsigned)(n - 3));
    s[n - 2] = hex[x >> 4];
    s[n - 1] = hex[x & 15u];
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static sl_state_t st;
    static char copy[4 * SL_MAX_LINE];
    const char *s = (const char *)data, *end = s + size;
    int fix = size > 0 && (data[0] & 1u);
    sl_init(&st);
    /* The whole input as one line, then line by line. */
    check_line(&st, s, size);
    sl_init(&st);
    while (s < end) {
        const char *nl = memchr(s, '\n', (size_t)(end - s));
        size_t n = nl ? (size_t)(nl - s) : (size_t)(end - s);
        const char *next = nl ? nl + 1 : end;
        if (n && s[n - 1] == '\r')
            n--;
        if (fix && n <= sizeof copy) {
            memcpy(copy, s, n);
            fix_sum(copy, n);
            check_line(&st, copy, n);
        } else {
            check_line(&st, s, n);
        }
        s = next;
    }
    return 0;
}
