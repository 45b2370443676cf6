/* cksum.c - "*hhhh", the line's CRC-16, before every line end. */
#include "text/cksum.h"

static char hex(unsigned v)
{
    v &= 15u;
    return (char)(v < 10u ? '0' + v : 'A' + (v - 10u));
}

uint16_t cksum_crc16(uint16_t crc, char c)
{
    unsigned i;
    crc ^= (uint16_t)((uint16_t)(uint8_t)c << 8);
    for (i = 0; i < 8u; i++) {
        bool top = (crc & 0x8000u) != 0u;
        crc = (uint16_t)(crc << 1);
        if (top)
            crc ^= CKSUM_POLY;
    }
    return crc;
}

static void put(void *ctx, char c)
{
    cksum_t *k = (cksum_t *)ctx;
    if (c == '\n') {
        unsigned sh = 16u;
        fmt_char(k->down, '*');
        while (sh) {
            sh -= 4u;
            fmt_char(k->down, hex(k->crc >> sh));
        }
        k->crc = CKSUM_INIT;
    } else {
        k->crc = cksum_crc16(k->crc, c);
    }
    fmt_char(k->down, c);
}

void cksum_init(cksum_t *k, const aj_out_t *down)
{
    k->out.put = put;
    k->out.ctx = k;
    k->down = down;
    k->crc = CKSUM_INIT;
}

uint16_t cksum_crc(const char *s, unsigned n)
{
    uint16_t crc = CKSUM_INIT;
    while (n--)
        crc = cksum_crc16(crc, *s++);
    return crc;
}

bool cksum_line_ok(const char *s, unsigned n)
{
    uint16_t crc;
    unsigned i;
    if (n < 5u || s[n - 5u] != '*')
        return false;
    crc = cksum_crc(s, n - 5u);
    for (i = 0; i < 4u; i++)
        if (s[n - 4u + i] != hex(crc >> (12u - 4u * i)))
            return false;
    return true;
}
