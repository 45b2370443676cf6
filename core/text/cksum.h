/* cksum.h - the stats lines' checksum (docs/protocol.md, version 2): "*hhhh"
 * before each line end, hhhh the CRC-16 of every byte of the line before the
 * '*' in four uppercase hex digits. The CRC is CRC-16/CCITT-FALSE: polynomial
 * x^16 + x^12 + x^5 + 1 (0x1021), initial value 0xFFFF, bits taken most
 * significant first, no final XOR; the CRC of "123456789" is 0x29B1.
 * docs/protocol.md says which corruptions it always detects. Owns cksum_t.
 *
 * It is computed a bit at a time, with no table: 256 entries of 16 bits
 * would cost the uno 512 bytes of flash, and a line of 100 bytes takes some
 * 800 shifts, a few hundred microseconds at 16 MHz, beside the tens of
 * milliseconds the MCS behind each line take.
 *
 * cksum_t is an output filter: text written to cks->out goes on to the output
 * it was given, with "*hhhh" inserted before every "\n". So any line printer
 * (report_line, langevin_report_line, ...) gains a checksum without changing.
 */
#ifndef CKSUM_H
#define CKSUM_H

#include <stdbool.h>
#include <stdint.h>
#include "text/fmt.h"

#define CKSUM_POLY 0x1021u /* x^16 + x^12 + x^5 + 1, the x^16 term implied */
#define CKSUM_INIT 0xFFFFu /* the CRC of no bytes */

typedef struct {
    aj_out_t out;          /* write here: the filter's input */
    const aj_out_t *down;  /* where the checksummed text goes */
    uint16_t crc;          /* the CRC of the line so far */
} cksum_t;

/* Set up k to write checksummed lines to down (which must outlive k). */
void cksum_init(cksum_t *k, const aj_out_t *down);

/* The CRC of the bytes behind crc with the byte c after them. */
uint16_t cksum_crc16(uint16_t crc, char c);

/* The CRC of n bytes. */
uint16_t cksum_crc(const char *s, unsigned n);

/* Whether a line (without its line end) of n bytes ends in a "*hhhh" that
 * matches the bytes before it. Lowercase hex digits do not match. */
bool cksum_line_ok(const char *s, unsigned n);

#endif
