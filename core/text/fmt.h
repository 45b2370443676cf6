/* fmt.h - antjam's one formatter: text out through one caller-given function,
 * integers and exact fixed-point ratios, no libc. Owns aj_out_t.
 *
 * Every number antjam prints goes through here, so the host and every board
 * print the same bytes. Ratios are computed from integers: fmt_ratio(o, a, b, d)
 * prints a / b rounded half up to d decimals, exactly.
 */
#ifndef FMT_H
#define FMT_H

#include <stdint.h>

/* Where text goes: put(ctx, c) is called once per byte. Lines end in "\n"; a
 * port that needs CRLF adds the CR. */
typedef struct {
    void (*put)(void *ctx, char c);
    void *ctx;
} aj_out_t;

void fmt_char(const aj_out_t *o, char c);
void fmt_str(const aj_out_t *o, const char *s);
/* A string kept in ANTJAM_ROM (aj_config.h): flash on AVR, read byte by byte. */
void fmt_str_rom(const aj_out_t *o, const char *s);
void fmt_u64(const aj_out_t *o, uint64_t v);
void fmt_i64(const aj_out_t *o, int64_t v);

/* num / den rounded half up to `decimals` digits (at most 18) after the point;
 * "inf" when den is 0. */
void fmt_ratio(const aj_out_t *o, uint64_t num, uint64_t den, unsigned decimals);

/* The same with trailing zeros (and a bare point) removed: 0.950000 -> 0.95. */
void fmt_ratio_trim(const aj_out_t *o, uint64_t num, uint64_t den, unsigned decimals);

/* Text into a caller's char buffer: kept NUL-terminated, and what does not
 * fit (past size - 1 bytes) is dropped. fmt_buf_init empties buf and points
 * o at it; b, buf and o belong to the caller. */
typedef struct {
    char *buf;
    unsigned size, n; /* size >= 1 */
} fmt_buf_t;

void fmt_buf_init(fmt_buf_t *b, aj_out_t *o, char *buf, unsigned size);

#endif
