/* console_io.c - typing into the console under test and checking its output. */
#include "console_io.h"
#include "base/aj_err.h"
#include "text/cksum.h"

console_t cio_con;
cio_cap_t cio_cap;

const char cio_e1[] UT_ROM_ATTR = CONSOLE_ERR_REPLY(COMMAND);
const char cio_e2[] UT_ROM_ATTR = CONSOLE_ERR_REPLY(ARGS);
const char cio_e3[] UT_ROM_ATTR = CONSOLE_ERR_REPLY(NAME);
const char cio_e4[] UT_ROM_ATTR = CONSOLE_ERR_REPLY(NUMBER);
const char cio_e5[] UT_ROM_ATTR = CONSOLE_ERR_REPLY(RANGE);

static void cap_put(void *ctx, char c)
{
    cio_cap_t *k = &cio_cap;
    (void)ctx;
    if (k->n < CIO_CAP - 1u) {
        k->buf[k->n++] = c;
        k->buf[k->n] = '\0';
    }
    k->tail[k->total % CIO_TAIL] = c;
    k->total++;
    k->hash = (k->hash ^ (uint8_t)c) * 16777619u;
}

const aj_out_t cio_out = {cap_put, 0};

void cio_clear(void)
{
    cio_cap.n = 0;
    cio_cap.buf[0] = '\0';
    cio_cap.total = 0;
    cio_cap.hash = 2166136261u;
}

void cio_boot(void)
{
    static const char name[] ANTJAM_ROM = "test";
    static console_board_t b; /* the console keeps a pointer to it */
    b.name = name;
    b.clock_hz = 1;
    b.rx_lost = 0; /* status then has no rx_lost field */
    console_init(&cio_con, &cio_out, &b);
    cio_clear();
}

void cio_type(const char *s)
{
    char c;
    while ((c = CIO_ROM_BYTE(s++)) != '\0') {
        console_feed(&cio_con, (unsigned char)c);
        console_poll(&cio_con);
    }
}

void cio_type_raw(const char *s)
{
    char c;
    while ((c = CIO_ROM_BYTE(s++)) != '\0')
        console_feed(&cio_con, (unsigned char)c);
}

void cio_polls(unsigned n)
{
    while (n--)
        console_poll(&cio_con);
}

bool cio_run_out(void)
{
    uint32_t n;
    for (n = 0; n < 100000u; n++)
        if (!console_poll(&cio_con))
            return true;
    return false;
}

static bool out_is(const char *want)
{
    unsigned i;
    char c;
    for (i = 0; (c = CIO_ROM_BYTE(want + i)) != '\0'; i++)
        if (i >= cio_cap.n || cio_cap.buf[i] != c)
            return false;
    return i == cio_cap.total;
}

static bool out_has(const char *want)
{
    unsigned i, j;
    for (i = 0; i < cio_cap.n; i++) {
        for (j = 0; CIO_ROM_BYTE(want + j) != '\0'; j++)
            if (i + j >= cio_cap.n || cio_cap.buf[i + j] != CIO_ROM_BYTE(want + j))
                break;
        if (CIO_ROM_BYTE(want + j) == '\0')
            return true;
    }
    return false;
}

static bool out_ends(const char *want)
{
    unsigned n = 0, i;
    while (CIO_ROM_BYTE(want + n) != '\0')
        n++;
    if (n > cio_cap.total || n > CIO_TAIL)
        return false;
    for (i = 0; i < n; i++)
        if (cio_cap.tail[(cio_cap.total - n + i) % CIO_TAIL] != CIO_ROM_BYTE(want + i))
            return false;
    return true;
}

/* One character of a failure message, escaped so the message stays on a line. */
static void put_escaped(char c)
{
    static const char hex[] = "0123456789abcdef";
    const aj_out_t *o = ut_out();
    if (c == '\n') {
        fmt_char(o, '\\');
        fmt_char(o, 'n');
    } else if (c == '\r') {
        fmt_char(o, '\\');
        fmt_char(o, 'r');
    } else if ((unsigned char)c < 0x20u || (unsigned char)c > 0x7Eu) {
        fmt_char(o, '\\');
        fmt_char(o, 'x');
        fmt_char(o, hex[(unsigned char)c >> 4]);
        fmt_char(o, hex[(unsigned char)c & 15u]);
    } else {
        fmt_char(o, c);
    }
}

static const char s_this[] UT_ROM_ATTR = "  this: \"";
static const char s_output[] UT_ROM_ATTR = "\"\n  output: \"";
static const char s_close[] UT_ROM_ATTR = "\"\n";

static void put_rom(const char *s)
{
    char c;
    while ((c = CIO_ROM_BYTE(s++)) != '\0')
        fmt_char(ut_out(), c);
}

/* A ROM string and then the output, after a failed check. */
static void explain(const char *rom)
{
    unsigned i;
    put_rom(s_this);
    while (CIO_ROM_BYTE(rom) != '\0')
        put_escaped(CIO_ROM_BYTE(rom++));
    put_rom(s_output);
    for (i = 0; i < cio_cap.n; i++)
        put_escaped(cio_cap.buf[i]);
    put_rom(s_close);
}

static const char check_what[4][28] UT_ROM_ATTR = {
    "the output must be", "the output must contain", "the output must not contain",
    "the output must end with"};

bool cio_check(int kind, const char *s, const char *file, int line)
{
    bool ok;
    switch (kind) {
    case CIO_IS: ok = out_is(s); break;
    case CIO_HAS: ok = out_has(s); break;
    case CIO_HAS_NOT: ok = !out_has(s); break;
    default: ok = out_ends(s); break;
    }
    if (!ok) {
        ut_fail(file, line, check_what[kind]);
        explain(s);
    }
    return ok;
}

/* The output from pos on must start with s: the position after it, or
 * CIO_CAP when it does not. */
static unsigned match(unsigned pos, const char *s)
{
    char c;
    while (pos < CIO_CAP && (c = CIO_ROM_BYTE(s++)) != '\0')
        pos = pos < cio_cap.n && cio_cap.buf[pos] == c ? pos + 1u : CIO_CAP;
    return pos;
}

static const char s_nl[] UT_ROM_ATTR = "\n";
static const char s_prompt[] UT_ROM_ATTR = "\n> ";
static const char s_run[] UT_ROM_ATTR = "run\r";
static const char s_run8[] UT_ROM_ATTR = "run\n" CONSOLE_ERR_REPLY(RUN);
static const char refused_what[] UT_ROM_ATTR = "the line must be refused with";
static const char run8_what[] UT_ROM_ATTR = "run must be refused with ERR 8 and this reason";
static const char s_err8[] UT_ROM_ATTR = CONSOLE_ERR_REPLY(RUN);
static const char why_what[] UT_ROM_ATTR = "the line must be refused with ERR 8 and this reason";

bool cio_refused(const char *in, const char *reply, const char *file, int line)
{
    cio_clear();
    cio_type(in);
    console_feed(&cio_con, '\r');
    if (match(match(match(match(0, in), s_nl), reply), s_prompt) == cio_cap.total)
        return true;
    ut_fail(file, line, refused_what);
    explain(reply);
    return false;
}

bool cio_refused_run(int err, const char *file, int line)
{
    const char *why = aj_strerror(err); /* an ANTJAM_ROM string */
    cio_clear();
    cio_type(s_run);
    if (match(match(match(0, s_run8), why), s_prompt) == cio_cap.total)
        return true;
    ut_fail(file, line, run8_what);
    explain(why);
    return false;
}

bool cio_refused_why(const char *in, int err, const char *file, int line)
{
    const char *why = aj_strerror(err); /* an ANTJAM_ROM string */
    cio_clear();
    cio_type(in);
    console_feed(&cio_con, '\r');
    if (match(match(match(match(match(0, in), s_nl), s_err8), why), s_prompt) == cio_cap.total)
        return true;
    ut_fail(file, line, why_what);
    explain(why);
    return false;
}

int cio_checked_lines(void)
{
    const char *b = cio_cap.buf;
    unsigned i = 0, start, n = 0;
    while (i < cio_cap.n) {
        char c, d;
        start = i;
        while (i < cio_cap.n && b[i] != '\n')
            i++;
        c = b[start];
        d = i > start + 1u ? b[start + 1u] : '\0';
        /* "t=", "t,", "end ", "end,", a csv row (a digit first), or a view
         * line (a column's character or a colour first) */
        if ((c == 't' && (d == '=' || d == ',')) || (c == 'e' && d == 'n') ||
            (c >= '0' && c <= '9') || c == '.' || c == '<' || c == 'X' || c == '\033' ||
            (c == '>' && d != ' ')) {
            if (!cksum_line_ok(b + start, i - start))
                return -1;
            n++;
        }
        i++;
    }
    return (int)n;
}

void cio_cmp_put(void *ctx, char c)
{
    cio_cmp_t *m = (cio_cmp_t *)ctx;
    if (m->pos >= cio_cap.n || cio_cap.buf[m->pos] != c)
        m->bad = true;
    m->pos++;
}

static void fnv_put(void *ctx, char c)
{
    cio_fnv_t *h = (cio_fnv_t *)ctx;
    h->n++;
    h->hash = (h->hash ^ (uint8_t)c) * 16777619u;
}

void cio_fnv_start(cio_fnv_t *h)
{
    h->n = 0;
    h->hash = 2166136261u;
    h->out.put = fnv_put;
    h->out.ctx = h;
}

void cio_fnv_rom(cio_fnv_t *h, const char *s)
{
    char c;
    while ((c = CIO_ROM_BYTE(s++)) != '\0')
        fnv_put(h, c);
}

bool cio_fnv_same(const cio_fnv_t *h)
{
    return h->n == cio_cap.total && h->hash == cio_cap.hash;
}

void cio_small_params(sca_params_t *p)
{
    sca_params_default(p);
    p->L = 16;
    p->N = 6;
    p->f = RNG_PROB_ONE / 10u + 1u; /* parse_prob("0.1") */
    p->seed = 3;
}

bool cio_small_reference(engine_kind_t kind, const aj_out_t *out)
{
    engine_t *e = &cio_con.run.sca.e;
    sca_params_t p;
    report_t r;
    unsigned t;
    cio_small_params(&p);
    if (engine_init(e, kind, &p) != AJ_OK)
        return false;
    report_start(&r, engine_sca(e));
    for (t = 1; t <= 20u; t++) {
        engine_mcs(e);
        if (t % 5u == 0)
            report_line(&r, engine_sca(e), out);
    }
    report_summary(engine_sca(e), out);
    return true;
}

static const char s_run_head[] UT_ROM_ATTR = "run\nOK running\n";
static const char ref_what[] UT_ROM_ATTR = "the run's lines must be the reference run's";
static const char ref_end_what[] UT_ROM_ATTR = "only OK done and the prompt may follow them";

void cio_ref_start(cio_ref_t *r)
{
    r->m.pos = match(0, s_run_head);
    r->m.bad = false;
    r->mo.put = cio_cmp_put;
    r->mo.ctx = &r->m;
    cksum_init(&r->k, &r->mo);
}

bool cio_ref_whole(const cio_ref_t *r, const char *file, int line)
{
    if (r->m.bad) {
        ut_fail(file, line, ref_what);
        return false;
    }
    /* then "OK done\n> " */
    return ut_eq_u64(file, line, ref_end_what, r->m.pos + 10u, cio_cap.total);
}

static const char s_show[] UT_ROM_ATTR = "show\r";

void cio_show(void)
{
    cio_clear();
    cio_type(s_show);
}

bool cio_run_with(const char *sets)
{
    cio_type(sets);
    cio_clear();
    cio_type(s_run);
    return cio_run_out();
}
