/* console.h - the serial console of docs/protocol.md (version 2), fed byte by
 * byte: line editing with echo, the commands, the parameters, and the runs
 * whose stats lines it streams. Owns console_board_t, console_params_t and console_t.
 *
 * The same on every board and on the host (`antjam console`): the caller
 * owns the console_t (about 600 bytes at ANTJAM_MAX_L = 500 on AVR, most of it
 * the SCA's state, which shares a union with the Langevin model's; the
 * rejection-free engine adds the several KB core/sca/rfree.h gives), gives
 * every received byte to console_feed and calls console_poll whenever it has
 * nothing else to do, taking every byte that waits before each poll:
 *
 *   static console_t con;
 *   console_board_t b = {port_board(), port_clock_hz(), port_rx_lost};
 *   console_init(&con, &out, &b);          // banner and prompt
 *   for (;;) {
 *       int c;
 *       while ((c = port_getc()) >= 0)
 *           console_feed(&con, c);
 *       console_poll(&con);                 // one MCS, or a few Langevin steps
 *   }
 *
 * Everything goes out through one aj_out_t with "\n" line ends (a board's
 * port turns them into CRLF). Nothing is allocated, nothing is global.
 * Built with ANTJAM_NO_LANGEVIN (aj_config.h) it offers the SCA alone and
 * refuses `set model langevin` with ERR 5; built with ANTJAM_NO_RFREE it runs
 * the sequential engine alone and refuses `set engine rejection-free` with
 * ERR 5.
 */
#ifndef CONSOLE_H
#define CONSOLE_H

#include <stdbool.h>
#include <stdint.h>
#include "base/aj_config.h"
#include "text/cksum.h"
#include "sca/engine.h"
#include "text/report.h"
#ifndef ANTJAM_NO_LANGEVIN
#include "reduced/langevin.h"
#endif

/* The protocol version the banner announces. */
#define CONSOLE_PROTOCOL 2
/* The longest command line, in characters; a longer one gets ERR 6. */
#define CONSOLE_LINE_MAX 63
/* The error codes of the replies "ERR <code> <text>" (docs/protocol.md),
 * each with its text. ERR 8's text is not fixed: it is aj_strerror's
 * message (aj_err.h) for why the parameter set makes no run. Macros rather
 * than an enum, so that CONSOLE_ERR_REPLY can spell a reply as one string
 * literal for whatever reads or tests a console. */
#define CONSOLE_ERR_COMMAND 1 /* the first word is no command */
#define CONSOLE_ERR_COMMAND_TEXT "unknown command"
#define CONSOLE_ERR_ARGS 2 /* a command with too few or too many words */
#define CONSOLE_ERR_ARGS_TEXT "wrong number of arguments"
#define CONSOLE_ERR_NAME 3 /* set with a name that is no parameter */
#define CONSOLE_ERR_NAME_TEXT "unknown parameter"
#define CONSOLE_ERR_NUMBER 4 /* a value that does not parse, or a byte not printable */
#define CONSOLE_ERR_NUMBER_TEXT "invalid number"
#define CONSOLE_ERR_RANGE 5 /* a value that parses but is not allowed */
#define CONSOLE_ERR_RANGE_TEXT "out of range"
#define CONSOLE_ERR_LONG 6 /* a line of more than CONSOLE_LINE_MAX characters */
#define CONSOLE_ERR_LONG_TEXT "line too long"
#define CONSOLE_ERR_BUSY 7 /* a command that a streaming run does not accept */
#define CONSOLE_ERR_BUSY_TEXT "busy"
#define CONSOLE_ERR_RUN 8 /* run with a set that makes no valid run */
#define CONSOLE_ERR_RUN_TEXT "" /* then aj_strerror's message */
/* CONSOLE_ERR_REPLY(RANGE) is "ERR 5 out of range"; CONSOLE_ERR_REPLY(RUN) is the
 * "ERR 8 " that the reason follows. */
#define CONSOLE_ERR_REPLY(name) "ERR " CONSOLE_STR_(CONSOLE_ERR_##name) " " CONSOLE_ERR_##name##_TEXT
#define CONSOLE_STR_(x) CONSOLE_STR2_(x)
#define CONSOLE_STR2_(x) #x

/* CONSOLE_LANGEVIN_STEPS: the most Langevin steps one console_poll does (fewer when
 * a stats line or the end comes first), so that stop is seen between them. */
#ifndef CONSOLE_LANGEVIN_STEPS
#define CONSOLE_LANGEVIN_STEPS 16u
#endif

/* CONSOLE_VIEW_COLS: the most characters in the picture of a view line
 * (format view): a lattice of L <= CONSOLE_VIEW_COLS columns gets one
 * character per column, a wider one ceil(L / CONSOLE_VIEW_COLS) columns per
 * character (statfmt.h). With the stats beside it a line of the full width
 * is about CONSOLE_VIEW_COLS + 35 characters. */
#ifndef CONSOLE_VIEW_COLS
#define CONSOLE_VIEW_COLS 64u
#endif

/* The demo (`demo`, docs/protocol.md): the SCA at L = 64, rho = 0.195
 * (N = 25), f = 0, seed 202, a stats line every 16 MCS, until stop; every
 * other model parameter at its default. It runs these without setting them:
 * the parameters `show` lists stay the person's own, and of them the demo
 * takes format (text as view lines) and color. Chosen by measurement
 * (docs/boards.md, "The demo"; tools/demo_scan.sh) so that on the uno a jam forms
 * within a second and forms and dissolves again some eight times within the
 * first minute. A build may set CONSOLE_DEMO_N, _SEED, _EVERY, and _L with
 * _N (L at most ANTJAM_MAX_L). */
#ifndef CONSOLE_DEMO_L
#define CONSOLE_DEMO_L 64u
#endif
#ifndef CONSOLE_DEMO_N
#define CONSOLE_DEMO_N 25u /* round(rho * 2L) */
#endif
#ifndef CONSOLE_DEMO_SEED
#define CONSOLE_DEMO_SEED 202u
#endif
#ifndef CONSOLE_DEMO_EVERY
#define CONSOLE_DEMO_EVERY 16u
#endif
#if ANTJAM_MAX_L < CONSOLE_DEMO_L
#error "the demo needs ANTJAM_MAX_L >= CONSOLE_DEMO_L"
#endif

/* What the banner says about the board, and what `status` asks it. */
typedef struct {
    const char *name;  /* "uno", "host", ...; an ANTJAM_ROM string */
    uint32_t clock_hz; /* the core clock */
    /* The received bytes the board has lost since reset (port_rx_lost), for
     * `status`; NULL where input cannot be lost (`antjam console`), and then
     * `status` does not mention it. */
    uint32_t (*rx_lost)(void);
} console_board_t;

/* The parameters `show` lists and `set` changes (docs/protocol.md). */
typedef struct {
    uint8_t model;     /* CONSOLE_MODEL_SCA or CONSOLE_MODEL_LANGEVIN */
    uint8_t format;    /* CONSOLE_FORMAT_TEXT, _CSV, _PLOT or _VIEW */
    uint8_t color;     /* view lines with ANSI colours (1) or plain (0) */
    uint8_t init;      /* sca_init_t */
    uint8_t engine;    /* engine_kind_t: the SCA's engine */
    uint8_t by_rho;    /* N follows rho when L changes (rho was set last) */
    uint16_t L, N;     /* lane length; particles */
    uint32_t rho_e9;   /* rho in units of 1e-9, when by_rho */
    prob_t f, Q, q;    /* evaporation and move probabilities */
    uint64_t seed;     /* seed of the random stream */
    uint64_t mcs;      /* run length in MCS (Langevin: steps); 0: until stop */
    uint64_t every;    /* MCS (steps) between stats lines, at least 1 */
    uint64_t gamma_e9; /* Gamma in units of 1e-9 */
    uint64_t dt_e9;    /* dt in units of 1e-9 */
} console_params_t;

enum { CONSOLE_MODEL_SCA = 0, CONSOLE_MODEL_LANGEVIN = 1 };
/* console_t.running: idle, a run of the parameters, or the demo (one more). */
enum { CONSOLE_IDLE = 0, CONSOLE_RUN = 1, CONSOLE_DEMO = 2 };
enum { CONSOLE_FORMAT_TEXT = 0, CONSOLE_FORMAT_CSV = 1, CONSOLE_FORMAT_PLOT = 2, CONSOLE_FORMAT_VIEW = 3 };

typedef struct {
    /* Where the text goes, and the two filters in front of it: o notes
     * whether the terminal's cursor is mid-line; cks adds the checksums. */
    const aj_out_t *down;
    const console_board_t *board; /* for the banner again, and status */
    aj_out_t o;
    cksum_t cks;
    console_params_t p;
    /* The run's state: one model at a time. */
    union {
        struct {
            engine_t e; /* engine_sca(&e): the state and counters */
            report_t rep;
        } sca;
#ifndef ANTJAM_NO_LANGEVIN
        struct {
            langevin_t s;
            langevin_report_t rep;
        } lgv;
#endif
    } run;
    uint64_t to_line;  /* MCS (steps) left until the next stats line */
    uint8_t running;   /* CONSOLE_IDLE (0), CONSOLE_RUN or CONSOLE_DEMO */
    bool jam;          /* console_jam */
    bool mid;          /* the last byte sent was not a line end */
    bool last_cr;      /* the previous byte received was CR */
    uint8_t err;       /* the first problem of the line being typed, 0: none */
    uint8_t len;       /* characters in line */
    char line[CONSOLE_LINE_MAX + 1];
} console_t;

/* Set every parameter to its default, print the banner and the prompt. out
 * and board must outlive c. */
void console_init(console_t *c, const aj_out_t *out, const console_board_t *board);

/* One received byte (0 .. 255; anything else is ignored). */
void console_feed(console_t *c, int byte);

/* Advance a run by one MCS or up to CONSOLE_LANGEVIN_STEPS Langevin steps, printing
 * the stats lines and the end that fall due. Returns whether a run is still
 * going; does nothing when idle. */
bool console_poll(console_t *c);

/* The parameters' defaults (docs/protocol.md): what `reset` restores. */
void console_defaults(console_params_t *p);

/* Whether a path-blocking cluster holds: what a board's LED shows
 * (port_led). Set at the end of an MCS (a poll of the Langevin model) whose
 * PBC holds at least three quarters of the N particles (4n >= 3N), cleared
 * at the end of one where it holds fewer than a third (3n < N), unchanged in
 * between, so that a cluster forming or melting does not make it flicker;
 * false while idle. */
static inline bool console_jam(const console_t *c)
{
    return c->jam;
}

#endif
