/* console_cmd.c - the console's command words and their dispatch, and the
 * replies (OK, ERR). Every text lives in ANTJAM_ROM (flash on AVR, where RAM is
 * 2 KiB). */
#include "console/console_priv.h"
#include "base/aj_config.h"
#include "base/aj_err.h"

/* The texts of ERR 1 .. 7, in the order of their codes (a list: console_nth). */
static const char err_text[] ANTJAM_ROM =
    CONSOLE_ERR_COMMAND_TEXT "\0" CONSOLE_ERR_ARGS_TEXT "\0" CONSOLE_ERR_NAME_TEXT "\0"
    CONSOLE_ERR_NUMBER_TEXT "\0" CONSOLE_ERR_RANGE_TEXT "\0" CONSOLE_ERR_LONG_TEXT "\0"
    CONSOLE_ERR_BUSY_TEXT;

typedef char err_codes_are_one_digit[CONSOLE_ERR_RUN < 10 ? 1 : -1];

enum { C_HELP, C_SHOW, C_SET, C_RUN, C_STOP, C_STATUS, C_RESET, C_DEMO, C_COUNT };
static const char cmd_name[] ANTJAM_ROM = "help\0show\0set\0run\0stop\0status\0reset\0demo";

static const char s_ok[] ANTJAM_ROM = "OK";
static const char s_err[] ANTJAM_ROM = "ERR ";
static const char s_idle[] ANTJAM_ROM = "state=idle";
static const char s_state_t[] ANTJAM_ROM = "state=running t=";
static const char s_rx_lost[] ANTJAM_ROM = " rx_lost=";
#ifdef ANTJAM_TERSE_HELP
static const char s_help[] ANTJAM_ROM =
    "help [name] show run stop status reset demo, set <name> <value>\n"
    "names: model L N rho f Q q seed mcs every init engine Gamma dt format color\n";
#else
static const char s_help[] ANTJAM_ROM =
    "help                this list\n"
    "help <name>         a parameter's values and default\n"
    "show                every parameter\n"
    "set <name> <value>  change one\n"
    "run                 start a run\n"
    "stop                end it (or Ctrl-C)\n"
    "status              idle, or running and t\n"
    "reset               every parameter to its default\n"
    "demo                jams forming and dissolving, live\n"
    "names: model L N rho f Q q seed mcs every init engine Gamma dt format color\n";
#endif

/* ---- replies ----------------------------------------------------------------- */

void console_ok(console_t *c, const char *what)
{
    console_rom(c, s_ok);
    if (what)
        console_rom(c, what);
    console_newline(c);
}

void console_error_start(console_t *c, unsigned code, int why)
{
    console_rom(c, s_err);
    fmt_char(&c->o, (char)('0' + code)); /* one digit */
    fmt_char(&c->o, ' ');
    console_rom(c, code == CONSOLE_ERR_RUN ? aj_strerror(why) : console_nth(err_text, code - 1u));
}

void console_error(console_t *c, unsigned code, int why)
{
    console_error_start(c, code, why);
    console_newline(c);
}

/* ---- words ------------------------------------------------------------------- */

/* Whether the text w equals the ANTJAM_ROM string r. */
static bool is(const char *w, const char *r)
{
    char ch;
    while ((ch = (char)ANTJAM_ROM_READ_U8(r)) != '\0') {
        if (*w != ch)
            return false;
        w++;
        r++;
    }
    return *w == '\0';
}

const char *console_nth(const char *list, unsigned i)
{
    while (i)
        if (ANTJAM_ROM_READ_U8(list++) == '\0')
            i--;
    return list;
}

int console_find(const char *w, const char *list, unsigned n)
{
    unsigned i;
    for (i = 0; i < n; i++, list = console_nth(list, 1))
        if (is(w, list))
            return (int)i;
    return -1;
}

/* ---- commands ---------------------------------------------------------------- */

/* Split the line into at most 4 words (a 4th means too many for any
 * command); returns how many. */
static unsigned split(char *s, char *w[4])
{
    unsigned n = 0;
    for (;;) {
        while (*s == ' ')
            s++;
        if (*s == '\0' || n == 4u)
            return n;
        w[n++] = s;
        while (*s != ' ' && *s != '\0')
            s++;
        if (*s == '\0')
            return n;
        *s++ = '\0';
    }
}

/* Each command's words (itself included), whether its last word may be
 * left out (help), and whether it is carried out while a run streams (the
 * others get ERR 7 then). */
#define WORDS 0x0Fu
#define WHILE_RUNNING 0x10u
#define LAST_OPTIONAL 0x20u
static const uint8_t cmd_shape[C_COUNT] ANTJAM_ROM = {
    2 | LAST_OPTIONAL, 1, 3, 1, 1 | WHILE_RUNNING, 1 | WHILE_RUNNING, 1 | WHILE_RUNNING, 1};

void console_execute(console_t *c)
{
    unsigned shape;
    char *w[4];
    unsigned n;
    int cmd;
    c->line[c->len] = '\0';
    n = split(c->line, w);
    if (n == 0)
        return;
    cmd = console_find(w[0], cmd_name, C_COUNT);
    if (cmd < 0) {
        console_error(c, CONSOLE_ERR_COMMAND, 0);
        return;
    }
    shape = ANTJAM_ROM_READ_U8(&cmd_shape[cmd]);
    if (c->running && !(shape & WHILE_RUNNING)) {
        console_error(c, CONSOLE_ERR_BUSY, 0);
        return;
    }
    if (n != (shape & WORDS) && !(shape & LAST_OPTIONAL && n + 1u == (shape & WORDS))) {
        console_error(c, CONSOLE_ERR_ARGS, 0);
        return;
    }
    switch (cmd) {
    case C_HELP:
        if (n == 1u) {
            console_rom(c, s_help);
            console_ok(c, 0);
        } else {
            console_describe(c, w[1]);
        }
        break;
    case C_SHOW:
        console_show(c);
        console_ok(c, 0);
        break;
    case C_SET: console_set_reply(c, w[1], w[2]); break;
    case C_RUN: console_run(c, false); break;
    case C_DEMO: console_run(c, true); break;
    case C_STOP: console_stop(c); break;
    case C_STATUS:
        if (c->running) {
            console_rom(c, s_state_t);
            fmt_u64(&c->o, console_run_t(c));
        } else {
            console_rom(c, s_idle);
        }
        if (c->board->rx_lost) {
            console_rom(c, s_rx_lost);
            fmt_u64(&c->o, c->board->rx_lost());
        }
        console_newline(c);
        console_ok(c, 0);
        break;
    default: /* C_RESET: a run in progress ends with its end line */
        if (c->running)
            console_finish(c);
        console_defaults(&c->p);
        console_ok(c, 0);
        break;
    }
}
