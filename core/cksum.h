/* cksum.h - the stats lines' checksum: "*hh" before each line end, hh the XOR
 * of every byte of the line before the '*', in two uppercase hex digits, as in
 * NMEA 0183 (docs/protocol.md). Owns cksum_t.
 *
 * cksum_t is an output filter: text written to cks->out goes on to the output
 * it was given, with "*hh" inserted before every "\n". So any line printer
 * (report_line, lgv_report_line, ...) gains a checksum without changing.
 */
#ifndef CKSUM_H
#define CKSUM_H

#include <stdbool.h>
#include <stdint.h>
#include "fmt.h"

typedef struct {
    aj_out_t out;          /* write here: the filter's input */
    const aj_out_t *down;  /* where the checksummed text goes */
    uint8_t x;             /* XOR of the line so far */
} cksum_t;

/* Set up k to write checksummed lines to down (which must outlive k). */
void cksum_init(cksum_t *k, const aj_out_t *down);

/* The XOR of n bytes. */
uint8_t cksum_xor(const char *s, unsigned n);

/* Whether a line (without its line end) of n bytes ends in a "*hh" that
 * matches the bytes before it. Lowercase hex digits do not match. */
bool cksum_line_ok(const char *s, unsigned n);

#endif
