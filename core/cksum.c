/* cksum.c - "*hh" before every line end. */
#include "cksum.h"

static char hex(unsigned v)
{
    return (char)(v < 10u ? '0' + v : 'A' + (v - 10u));
}

static void put(void *ctx, char c)
{
    cksum_t *k = (cksum_t *)ctx;
    if (c == '\n') {
        fmt_char(k->down, '*');
        fmt_char(k->down, hex(k->x >> 4));
        fmt_char(k->down, hex(k->x & 15u));
        k->x = 0;
    } else {
        k->x ^= (uint8_t)c;
    }
    fmt_char(k->down, c);
}

void cksum_init(cksum_t *k, const aj_out_t *down)
{
    k->out.put = put;
    k->out.ctx = k;
    k->down = down;
    k->x = 0;
}

uint8_t cksum_xor(const char *s, unsigned n)
{
    uint8_t x = 0;
    while (n--)
        x ^= (uint8_t)*s++;
    return x;
}

bool cksum_line_ok(const char *s, unsigned n)
{
    uint8_t x;
    if (n < 3u || s[n - 3u] != '*')
        return false;
    x = cksum_xor(s, n - 3u);
    return s[n - 2u] == hex(x >> 4) && s[n - 1u] == hex(x & 15u);
}
