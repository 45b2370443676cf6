/* console_priv.h - what the console's parts share, and no caller needs:
 * console_line.c (the line discipline and the terminal's cursor),
 * console_cmd.c (the command words, dispatch and the replies),
 * console_param.c (the parameter table) and console_run.c (the run driver
 * and each model's part of a run). Include it only from core/console_*.c. */
#ifndef CONSOLE_PRIV_H
#define CONSOLE_PRIV_H

#include <stdbool.h>
#include <stdint.h>
#include "console.h"

#ifdef ANTJAM_NO_LANGEVIN
#define HAVE_LANGEVIN 0
#else
#define HAVE_LANGEVIN 1
#endif

/* console_line.c: output through c->o, which notes where the cursor is. */
void con_rom(con_t *c, const char *s); /* an AJ_ROM string */
void con_newline(con_t *c);
/* Start output on a line of its own. */
void con_fresh_line(con_t *c);
/* What the person has typed so far, again (after output broke into it). */
void con_retype(con_t *c);
void con_prompt(con_t *c);

/* console_cmd.c: the replies, and a word among AJ_ROM strings. */
/* "OK", or "OK" and the AJ_ROM word what ("OK running"). */
void con_ok(con_t *c, const char *what);
/* "ERR <code> <message>"; for CON_ERR_RUN the message is aj_strerror(why). */
void con_error(con_t *c, unsigned code, int why);
/* The index of w among n AJ_ROM strings of `width` bytes from table, or -1. */
int con_find(const char *w, const char *table, unsigned width, unsigned n);
/* The complete line in c->line: split into words and carried out. */
void con_execute(con_t *c);

/* console_param.c: show, and set (0 or the reply code; a refused set
 * changes nothing). */
void con_show(con_t *c);
unsigned con_set(con_t *c, const char *name, const char *val);

/* console_run.c: run starts one (or replies ERR 8); finish prints the end
 * line of the run so far and leaves it idle; stop is `stop` and Ctrl-C;
 * run_t is the running model's t. */
void con_run(con_t *c);
void con_finish(con_t *c);
void con_stop(con_t *c);
uint64_t con_run_t(const con_t *c);

#endif
