/* console_priv.h - what the console's parts share, and no caller needs:
 * console_line.c (the line discipline and the terminal's cursor),
 * console_cmd.c (the command words, dispatch and the replies),
 * console_param.c (the parameter table) and console_run.c (the run driver
 * and each model's part of a run). Include it only from core/console_*.c. */
#ifndef CONSOLE_PRIV_H
#define CONSOLE_PRIV_H

#include <stdbool.h>
#include <stdint.h>
#include "console/console.h"

#ifdef ANTJAM_NO_LANGEVIN
#define HAVE_LANGEVIN 0
#else
#define HAVE_LANGEVIN 1
#endif

/* console_line.c: output through c->o, which notes where the cursor is. */
void console_rom(console_t *c, const char *s); /* an ANTJAM_ROM string */
void console_newline(console_t *c);
/* Start output on a line of its own. */
void console_fresh_line(console_t *c);
/* What the person has typed so far, again (after output broke into it). */
void console_retype(console_t *c);
void console_prompt(console_t *c);
/* The banner line: version, board, clock, capacity, protocol. */
void console_banner(console_t *c);

/* console_cmd.c: the replies, and words among ANTJAM_ROM strings. */
/* "OK", or "OK" and the ANTJAM_ROM word what ("OK running"). */
void console_ok(console_t *c, const char *what);
/* "ERR <code> <message>"; for CONSOLE_ERR_RUN the message is aj_strerror(why).
 * _start leaves the line open for more of the message. */
void console_error(console_t *c, unsigned code, int why);
void console_error_start(console_t *c, unsigned code, int why);
/* A list is ANTJAM_ROM strings one after the other, each ending in its NUL
 * ("sca\0langevin"): nth gives the i-th, find the index of w among the
 * first n, or -1. */
const char *console_nth(const char *list, unsigned i);
int console_find(const char *w, const char *list, unsigned n);
/* The complete line in c->line: split into words and carried out. */
void console_execute(console_t *c);

/* console_param.c: show; set with its reply (OK, or ERR with the allowed
 * values of a word-valued parameter; a refused set changes nothing); and
 * `help <name>`, a parameter's values and default, with the reply. */
void console_show(console_t *c);
void console_set_reply(console_t *c, const char *name, const char *val);
void console_describe(console_t *c, const char *name);

/* console_run.c: run starts one, of the parameters or the demo's (or
 * replies ERR 8); finish prints the end line of the run so far and leaves
 * it idle; stop is `stop` and Ctrl-C; run_t is the running model's t. */
void console_run(console_t *c, bool demo);
void console_finish(console_t *c);
void console_stop(console_t *c);
uint64_t console_run_t(const console_t *c);

#endif
