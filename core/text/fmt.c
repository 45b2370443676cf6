/* fmt.c - integers and exact ratios as text. */
#include "text/fmt.h"
#include "base/aj_config.h"
#include "base/u64.h"

void fmt_char(const aj_out_t *o, char c)
{
    o->put(o->ctx, c);
}

void fmt_str(const aj_out_t *o, const char *s)
{
    while (*s)
        o->put(o->ctx, *s++);
}

void fmt_str_rom(const aj_out_t *o, const char *s)
{
    char c;
    while ((c = (char)ANTJAM_ROM_READ_U8(s)) != '\0') {
        o->put(o->ctx, c);
        s++;
    }
}

void fmt_u64(const aj_out_t *o, uint64_t v)
{
    char buf[20];
    int n = 0;
    do
        buf[n++] = (char)('0' + u64_div(&v, 10u));
    while (v);
    while (n)
        o->put(o->ctx, buf[--n]);
}

void fmt_i64(const aj_out_t *o, int64_t v)
{
    if (v < 0) {
        o->put(o->ctx, '-');
        fmt_u64(o, (uint64_t)0 - (uint64_t)v);
    } else {
        fmt_u64(o, (uint64_t)v);
    }
}

/* Digits of num / den: the integer part, then `decimals` digits, rounded half up
 * (a carry may ripple into the integer part). */
static void ratio(const aj_out_t *o, uint64_t num, uint64_t den, unsigned decimals, int trim)
{
    char frac[18];
    uint64_t ip;
    unsigned i, n;
    static const char inf[] ANTJAM_ROM = "inf";
    if (den == 0) {
        fmt_str_rom(o, inf);
        return;
    }
    if (decimals > sizeof frac)
        decimals = sizeof frac;
    /* Keep r * 10 from overflowing: only absurd denominators lose exactness. */
    for (;;) {
        uint64_t t = den;
        if (!u64_mul_add(&t, 10u, 0))
            break;
        u64_div(&num, 2u);
        u64_div(&den, 2u);
    }
    u64_divmod(&ip, &num, &den); /* num: the remainder r, below den */
    for (i = 0; i < decimals; i++) {
        char d = '0';
        u64_mul_add(&num, 10u, 0); /* below 10 den: at most nine subtractions */
        while (u64_sub_if(&num, &den))
            d++;
        frac[i] = d;
    }
    u64_mul_add(&num, 2u, 0); /* 2 r < 2^64: r < den < 2^61 */
    if (u64_sub_if(&num, &den)) { /* remainder >= half: round up */
        for (i = decimals; i > 0; i--) {
            if (frac[i - 1] != '9') {
                frac[i - 1]++;
                break;
            }
            frac[i - 1] = '0';
        }
        if (i == 0)
            u64_mul_add(&ip, 1u, 1u);
    }
    fmt_u64(o, ip);
    n = decimals;
    if (trim)
        while (n > 0 && frac[n - 1] == '0')
            n--;
    if (n) {
        o->put(o->ctx, '.');
        for (i = 0; i < n; i++)
            o->put(o->ctx, frac[i]);
    }
}

void fmt_ratio(const aj_out_t *o, uint64_t num, uint64_t den, unsigned decimals)
{
    ratio(o, num, den, decimals, 0);
}

void fmt_ratio_trim(const aj_out_t *o, uint64_t num, uint64_t den, unsigned decimals)
{
    ratio(o, num, den, decimals, 1);
}

static void buf_put(void *ctx, char c)
{
    fmt_buf_t *b = (fmt_buf_t *)ctx;
    if (b->n + 1u < b->size)
        b->buf[b->n++] = c;
    b->buf[b->n] = '\0';
}

void fmt_buf_init(fmt_buf_t *b, aj_out_t *o, char *buf, unsigned size)
{
    b->buf = buf;
    b->size = size;
    b->n = 0;
    buf[0] = '\0';
    o->put = buf_put;
    o->ctx = b;
}
