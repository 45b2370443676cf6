/* test_statline.c - the protocol's checksum against corruption, exhaustively,
 * on real lines, host only (docs/protocol.md, "What the checksum catches").
 *
 * The corpus is what the console prints for a few runs: text, csv, view
 * (plain and in colour) for the SCA, text and csv for the Langevin model,
 * every stats line, csv header and row and end line. Each line is read by
 * antjam monitor's own parser (cli/monitor/statline.h) in the state the stream had
 * before it, and then, changed, must never be taken for data (a record, an
 * end line, a header, or a plot line, which has no checksum to hold):
 *   - every single-byte change: each position (the "*hhhh" included) set to
 *     each of the 255 other byte values;
 *   - every swap of two adjacent bytes that differ;
 *   - every pair of bit flips, for one line of each kind (a line of L bytes
 *     has 8L (8L - 1) / 2 such pairs; the long colour view lines are left to
 *     the first two kinds of change).
 * A change that makes a CR or LF cuts the line there, as it would on the
 * serial line: each piece is read on its own. The part after the cut keeps
 * the whole line's checksum, which it matches by chance only (1 in 65536,
 * docs/protocol.md): those changes are counted apart and reported, not
 * promised by the parser (antjam monitor drops such a rest on a CR LF line,
 * tests/scripts/monitor_test.sh). The same harness on version 1's XOR must find swaps that get
 * through, or it would not be testing anything.
 *
 * A pair of bit flips with one in the text and one in a check digit is
 * caught for every line of the corpus above; the last test shows it for
 * every position in every line up to STATLINE_MAX_LINE bytes.
 */
#include <string.h>
#include "monitor/statline.h"
#include "console/console.h"
#include "text/fmt.h"
#include "unit.h"

#define CAP 65536u
#define MAXLINES 160u

static char out[CAP];
static unsigned nout;

static void put(void *ctx, char c)
{
    (void)ctx;
    if (nout < CAP)
        out[nout++] = c;
}

static const aj_out_t cap = {put, 0};
static console_t con;

/* The console's output for the commands in cmds (each ending in CR), the
 * run they start played to its end. */
static void session(const char *cmds)
{
    static const console_board_t b = {"host", 1000000000u, 0};
    unsigned n;
    console_init(&con, &cap, &b);
    for (; *cmds; cmds++)
        console_feed(&con, (unsigned char)*cmds);
    for (n = 0; n < 1000000u && console_poll(&con); n++)
        ;
}

/* A data line of the corpus: where it is in out[], and the parser's state
 * before it. */
typedef struct {
    unsigned at, len;
    statline_state_t st;
} line_t;

static line_t lines[MAXLINES];
static unsigned nlines;
static statline_line_t parsed;

static bool is_data(statline_kind_t k)
{
    return k == STATLINE_RECORD || k == STATLINE_END || k == STATLINE_HEADER || k == STATLINE_PLOT;
}

/* Cut out[] into lines and keep the data lines, each with the state before
 * it; false if a line is too long, or the corpus too big. */
static bool collect(void)
{
    static statline_state_t st;
    unsigned i = 0, start;
    statline_init(&st);
    nlines = 0;
    while (i < nout) {
        statline_state_t before;
        start = i;
        while (i < nout && out[i] != '\n')
            i++;
        before = st;
        if (is_data(statline_parse(&st, out + start, i - start, &parsed))) {
            if (nlines == MAXLINES)
                return false;
            lines[nlines].at = start;
            lines[nlines].len = i - start;
            lines[nlines].st = before;
            nlines++;
        }
        i++;
    }
    return nout < CAP;
}

/* Whether any piece of s[0 .. n-1], cut at CR and LF, is read as data from
 * state st0. */
static bool accepted(const statline_state_t *st0, const char *s, unsigned n)
{
    static statline_state_t st;
    unsigned i, start = 0;
    st = *st0;
    for (i = 0; i <= n; i++) {
        if (i == n || s[i] == '\r' || s[i] == '\n') {
            if (is_data(statline_parse(&st, s + start, i - start, &parsed)))
                return true;
            start = i + 1u;
        }
    }
    return false;
}

typedef struct {
    unsigned long lines, bytes, singles, swaps, doubles, doubles_lines, got_through;
    unsigned long cuts, cuts_through; /* changes that made a CR or LF */
} tally_t;

static char m[STATLINE_MAX_LINE + 1]; /* the line being changed */

/* Whether s[0 .. n-1] holds a CR or LF. */
static bool cut(const char *s, unsigned n)
{
    return memchr(s, '\n', n) || memchr(s, '\r', n);
}

/* One changed line m: counted, and whether it was taken for data. */
static void try_one(const line_t *l, tally_t *t)
{
    bool got = accepted(&l->st, m, l->len);
    if (cut(m, l->len)) {
        t->cuts++;
        t->cuts_through += got;
    } else {
        t->got_through += got;
    }
}

static void singles_and_swaps(const line_t *l, tally_t *t)
{
    const char *s = out + l->at;
    unsigned i, v;
    t->lines++;
    t->bytes += l->len;
    memcpy(m, s, l->len);
    for (i = 0; i < l->len; i++) {
        for (v = 0; v < 256u; v++) {
            if ((char)v == s[i])
                continue;
            m[i] = (char)v;
            t->singles++;
            try_one(l, t);
        }
        m[i] = s[i];
    }
    for (i = 0; i + 1u < l->len; i++) {
        if (s[i] == s[i + 1u])
            continue;
        m[i] = s[i + 1u];
        m[i + 1u] = s[i];
        t->swaps++;
        try_one(l, t);
        m[i] = s[i];
        m[i + 1u] = s[i + 1u];
    }
}

static void double_flips(const line_t *l, tally_t *t)
{
    const char *s = out + l->at;
    unsigned a, b, bits = 8u * l->len;
    t->doubles_lines++;
    memcpy(m, s, l->len);
    for (a = 0; a < bits; a++) {
        m[a / 8u] = (char)(m[a / 8u] ^ (1u << (a % 8u)));
        for (b = a + 1u; b < bits; b++) {
            m[b / 8u] = (char)(m[b / 8u] ^ (1u << (b % 8u)));
            t->doubles++;
            try_one(l, t);
            m[b / 8u] = (char)(m[b / 8u] ^ (1u << (b % 8u)));
        }
        m[a / 8u] = (char)(m[a / 8u] ^ (1u << (a % 8u)));
    }
}

/* What kind of line it is, for picking one of each: its first bytes. */
static unsigned kind_of(const line_t *l)
{
    const char *s = out + l->at;
    if (s[0] == '\033')
        return 1u; /* a colour view line */
    if (s[0] == '.' || s[0] == '<' || s[0] == '>' || s[0] == 'X')
        return 2u;
    if (s[0] == 't')
        return s[1] == ',' ? 3u : 4u;
    if (s[0] == 'e')
        return s[3] == ',' ? 5u : 6u;
    return 7u; /* a csv row */
}

static void report(const char *what, const tally_t *t)
{
    /* each count, then the words that follow it */
    const unsigned long count[] = {t->lines, t->bytes, t->singles, t->swaps, t->doubles,
                                   t->doubles_lines, t->got_through, t->cuts, t->cuts_through};
    static const char *const then[] = {
        " lines (", " bytes), ", " single-byte changes, ", " adjacent swaps, ",
        " double bit flips in ", " lines; taken for data: ", "; besides, ",
        " of the changes made a CR or LF, cutting the line, and ",
        " of those were taken for data\n"};
    unsigned i;
    fmt_str(ut_out(), "  ");
    fmt_str(ut_out(), what);
    fmt_str(ut_out(), ": ");
    for (i = 0; i < sizeof then / sizeof then[0]; i++) {
        fmt_u64(ut_out(), count[i]);
        fmt_str(ut_out(), then[i]);
    }
}

/* The corpus: every format of both models. */
static const char *const runs[] = {
    "set L 100\rset rho 0.3\rset mcs 60\rset every 20\rrun\r",
    "set L 100\rset rho 0.3\rset mcs 60\rset every 20\rset format csv\rrun\r",
    "set model langevin\rset L 20\rset N 6\rset mcs 60\rset every 20\rrun\r",
    "set model langevin\rset L 20\rset N 6\rset mcs 60\rset every 20\rset format csv\rrun\r",
    "set L 64\rset rho 0.195\rset seed 202\rset mcs 48\rset every 16\rset format view\rrun\r",
    "set L 64\rset rho 0.195\rset seed 202\rset mcs 48\rset every 16\rset format view\r"
    "set color on\rrun\r",
    "set L 16\rset N 6\rset seed 3\rset mcs 20\rset every 10\rset format view\rset color on\r"
    "run\r",
};

UT_TEST(no_single_byte_change_adjacent_swap_or_double_bit_flip_of_a_real_line_is_taken_for_data)
{
    static tally_t t;
    unsigned r, i, kinds = 0;
    memset(&t, 0, sizeof t);
    for (r = 0; r < sizeof runs / sizeof runs[0]; r++) {
        nout = 0;
        session(runs[r]);
        UT_CHECK(collect());
        UT_CHECK(nlines >= 3u);
        for (i = 0; i < nlines; i++) {
            /* the kind, and the model: 8 kinds for each */
            unsigned k = kind_of(&lines[i]) + 8u * con.p.model;
            UT_CHECK(cksum_line_ok(out + lines[i].at, lines[i].len));
            singles_and_swaps(&lines[i], &t);
            /* the first line of each kind of each model, but a long colour
             * view line (the 64 columns of the demo's) */
            if (!(kinds & (1u << k)) && lines[i].len <= 120u) {
                kinds |= 1u << k;
                double_flips(&lines[i], &t);
            }
        }
    }
    report("protocol 2", &t);
    UT_EQ(t.got_through, 0u);
    UT_CHECK(t.cuts > 0u);
    UT_CHECK(t.doubles_lines == 12u); /* 7 kinds of SCA line, 5 of Langevin line */
}

/* The same harness, on the same lines with version 1's XOR in place of the
 * CRC, under a banner that says protocol=1: two digits swapped keep the XOR,
 * so swaps must get through. If none did, the harness would be blind. */
UT_TEST(the_same_harness_finds_swaps_that_version_1_s_xor_lets_through)
{
    static const char hex[] = "0123456789ABCDEF";
    static tally_t t;
    unsigned i, j;
    memset(&t, 0, sizeof t);
    nout = 0;
    session(runs[0]);
    UT_CHECK(collect());
    for (i = 0; i < nlines; i++) {
        line_t *l = &lines[i];
        char *s = out + l->at;
        unsigned x = 0;
        l->len -= 2u; /* "*hhhh" becomes "*hh" */
        for (j = 0; j + 3u < l->len; j++)
            x ^= (unsigned char)s[j];
        s[l->len - 2u] = hex[x >> 4];
        s[l->len - 1u] = hex[x & 15u];
        l->st.proto = 1;
        UT_CHECK(accepted(&l->st, s, l->len));
        singles_and_swaps(l, &t);
    }
    report("protocol 1", &t);
    UT_CHECK(t.got_through > 0u);
}

/* One bit flipped in the text of a line and one in a check digit (that
 * leaves it a hex digit): the CRC of the text changes by what the flip alone
 * does to the CRC of zeros (the CRC is linear, but for its initial value),
 * and that must never be what the digit's change does to the value read.
 * Checked for every bit of a text as long as a line can be, so for every
 * position of every line up to STATLINE_MAX_LINE bytes. */
UT_TEST(one_bit_flip_in_the_text_and_one_in_a_check_digit_never_cancel_in_any_line)
{
    static const char hex[] = "0123456789ABCDEF";
    static char z[STATLINE_MAX_LINE - 5u];
    unsigned d, b, k, i, nd = 0;
    uint16_t delta[16] = {0}, base;
    /* the changes of a digit's value that one bit flip of its character makes */
    for (d = 0; d < 16u; d++)
        for (b = 0; b < 8u; b++) {
            const char *p = memchr(hex, hex[d] ^ (char)(1u << b), 16);
            uint16_t x = p ? (uint16_t)(d ^ (unsigned)(p - hex)) : 0u;
            for (i = 0; i < nd && x && delta[i] != x; i++)
                ;
            if (x && i == nd)
                delta[nd++] = x;
        }
    UT_EQ(nd, 7u); /* 1, 2, 3, 4, 6, 7, 8 */
    memset(z, 0, sizeof z);
    base = cksum_crc(z, sizeof z);
    for (i = 0; i < 8u * sizeof z; i++) {
        uint16_t s;
        z[i / 8u] = (char)(1u << (i % 8u));
        s = (uint16_t)(cksum_crc(z, sizeof z) ^ base);
        z[i / 8u] = 0;
        UT_CHECK(s != 0u);
        for (k = 0; k < 4u; k++)
            for (d = 0; d < nd; d++)
                if (s == (uint16_t)(delta[d] << (4u * k))) {
                    UT_FAIL("a text bit and a digit bit cancel");
                }
    }
}

static const ut_case_t cases[] = {
    UT_CASE(no_single_byte_change_adjacent_swap_or_double_bit_flip_of_a_real_line_is_taken_for_data),
    UT_CASE(the_same_harness_finds_swaps_that_version_1_s_xor_lets_through),
    UT_CASE(one_bit_flip_in_the_text_and_one_in_a_check_digit_never_cancel_in_any_line),
};
UT_SUITE(suite_statline, "statline", cases);
