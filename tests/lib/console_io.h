/* console_io.h - the console under test (tests/unit/test_console*.c): one console_t
 * that the tests type into byte by byte, its output kept in a short buffer
 * plus a running hash, and checks on that output that cost one flash string
 * each (the uno runs these tests, one suite per image).
 *
 * Every string given to these functions is a UT_ROM_STR string. A test file
 * says CIO_FILE() once, so that failures name it.
 */
#ifndef CONSOLE_IO_H
#define CONSOLE_IO_H

#include <stdbool.h>
#include <stdint.h>
#include "text/cksum.h"
#include "console/console.h"
#include "unit.h"

#ifdef __AVR__
#define CIO_ROM_BYTE(p) ((char)pgm_read_byte(p))
#define CIO_CAP 352u
#else
#define CIO_ROM_BYTE(p) (*(p))
#define CIO_CAP 1024u
#endif
#define CIO_TAIL 32u

/* What the console has printed since cio_clear. */
typedef struct {
    char buf[CIO_CAP];    /* the first CIO_CAP - 1 bytes, NUL-terminated */
    unsigned n;           /* bytes in buf */
    uint32_t total;       /* bytes in all */
    uint32_t hash;        /* FNV-1a of all of them */
    char tail[CIO_TAIL];  /* the last CIO_TAIL bytes, a ring */
} cio_cap_t;

extern console_t cio_con;
extern cio_cap_t cio_cap;
extern const aj_out_t cio_out; /* writes into cio_cap */

/* A fresh console (board "test", clock 1), its banner cleared away. */
void cio_boot(void);
void cio_clear(void);

/* Type s with a console_poll after each byte, as a board's loop does; or
 * without polls (while a run streams, so that no stats line comes between). */
void cio_type(const char *s);
void cio_type_raw(const char *s);
void cio_polls(unsigned n);
/* The output cleared, then show typed: what show prints is all there is. */
void cio_show(void);
/* Poll until the run is over; false if it does not end. */
bool cio_run_out(void);
/* Type sets (commands, each with its CR), clear the output, type run and
 * poll until the run is over: false if it does not end. */
bool cio_run_with(const char *sets);

/* The checks: the whole output is s, contains s, does not, ends with s
 * (at most CIO_TAIL bytes). On failure they report file:line and the output. */
enum { CIO_IS, CIO_HAS, CIO_HAS_NOT, CIO_ENDS };
bool cio_check(int kind, const char *s, const char *file, int line);
/* Typing in (printable) and CR gives its echo, the reply "ERR <code> <text>"
 * (one of cio_e1 .. cio_e5, or any CONSOLE_ERR_REPLY), the prompt. */
bool cio_refused(const char *in, const char *reply, const char *file, int line);
/* run is refused with CONSOLE_ERR_REPLY(RUN), "ERR 8 ", and aj_strerror(err). */
bool cio_refused_run(int err, const char *file, int line);
/* Typing in (printable) and CR gives its echo, "ERR 8 " and aj_strerror(err),
 * the prompt: a set that would make a parameter set no run accepts. */
bool cio_refused_why(const char *in, int err, const char *file, int line);

/* Every stats line, csv header or row, view line and end line in the output
 * must have a good checksum: how many there are, or -1 at the first bad one. */
int cio_checked_lines(void);

/* An aj_out_t that compares what it is given with the output from pos on. */
typedef struct {
    unsigned pos;
    bool bad;
} cio_cmp_t;
void cio_cmp_put(void *ctx, char c);

/* A sink that counts and hashes what it is given as cio_cap does (FNV-1a),
 * so that a reference output can be checked against the console's whole
 * output, however long (the uno keeps only CIO_CAP bytes of it): start,
 * print to out (and ROM strings with rom), then same: whether the console
 * printed exactly that since cio_clear. h must stay put while out is used. */
typedef struct {
    uint32_t n, hash;
    aj_out_t out;
} cio_fnv_t;
void cio_fnv_start(cio_fnv_t *h);
void cio_fnv_rom(cio_fnv_t *h, const char *s);
bool cio_fnv_same(const cio_fnv_t *h);

/* The small SCA run the run tests type in, then set mcs 20 and every 5
 * (CIO_SMALL_SCA), and the same parameters as a reference run starts from
 * (cio_small_params). */
#define CIO_SMALL_SCA "set L 16\rset N 6\rset f 0.1\rset seed 3\r"
void cio_small_params(sca_params_t *p);
/* What that run prints after its head, from engine `kind`, to out: its
 * stats lines and end line. The reference runs on the idle console's own
 * engine: a second engine_t would not fit the 8 KiB of RAM the bluepill's
 * emulator has. False if the engine refuses the parameters. */
bool cio_small_reference(engine_kind_t kind, const aj_out_t *out);

/* The console's output after "run\nOK running\n", compared byte by byte
 * with what a reference run prints to k.out (a checksum filter on the
 * comparer): cio_ref_start before it prints, then REF_WHOLE(r): every byte
 * the same, and nothing but "OK done\n> " after them. r must stay put. */
typedef struct {
    cio_cmp_t m;
    aj_out_t mo;
    cksum_t k;
} cio_ref_t;
void cio_ref_start(cio_ref_t *r);
bool cio_ref_whole(const cio_ref_t *r, const char *file, int line);

/* CONSOLE_ERR_REPLY(COMMAND), (ARGS), (NAME), (NUMBER), (RANGE): "ERR 1
 * unknown command", ..., "ERR 5 out of range". */
extern const char cio_e1[], cio_e2[], cio_e3[], cio_e4[], cio_e5[];

#define CIO_FILE() static const char cio_file_[] UT_ROM_ATTR = __FILE__
#define CIO_CHECK_(kind, s)                                       \
    do {                                                          \
        if (!cio_check(kind, UT_ROM_STR(s), cio_file_, __LINE__)) \
            return;                                               \
    } while (0)
#define IS(s) CIO_CHECK_(CIO_IS, s)
#define HAS(s) CIO_CHECK_(CIO_HAS, s)
#define HAS_NOT(s) CIO_CHECK_(CIO_HAS_NOT, s)
#define ENDS(s) CIO_CHECK_(CIO_ENDS, s)
/* Typing in must give exactly want. */
#define EXPECT(in, want)             \
    do {                             \
        cio_clear();                 \
        cio_type(UT_ROM_STR(in));    \
        IS(want);                    \
    } while (0)
#define REFUSED(in, reply)                                             \
    do {                                                               \
        if (!cio_refused(UT_ROM_STR(in), reply, cio_file_, __LINE__))  \
            return;                                                    \
    } while (0)
#define REFUSED_WHY(in, err)                                            \
    do {                                                                \
        if (!cio_refused_why(UT_ROM_STR(in), err, cio_file_, __LINE__)) \
            return;                                                     \
    } while (0)
#define REFUSED_RUN(err)                                    \
    do {                                                    \
        if (!cio_refused_run(err, cio_file_, __LINE__))     \
            return;                                         \
    } while (0)
#define REF_WHOLE(r)                                    \
    do {                                                \
        if (!cio_ref_whole(r, cio_file_, __LINE__))     \
            return;                                     \
    } while (0)
#define RUN_WITH(sets)                        \
    do {                                      \
        if (!cio_run_with(UT_ROM_STR(sets)))  \
            UT_FAIL("the run must end");      \
    } while (0)
#define RUN_OUT()                         \
    do {                                  \
        if (!cio_run_out())               \
            UT_FAIL("the run must end");  \
    } while (0)

/* The words of this build's models and engines, as ERR 5 and help list them. */
#ifdef ANTJAM_NO_LANGEVIN
#define MODELS "sca"
#else
#define MODELS "sca|langevin"
#endif
#ifdef ANTJAM_NO_RFREE
#define ENGINES "sequential"
#else
#define ENGINES "sequential|rejection-free"
#endif

#endif
