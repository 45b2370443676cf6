/* console_line.c - the console's line discipline: bytes in, echo, erase,
 * line ends, Ctrl-C and overlong or unprintable lines; and the terminal's
 * side of output, which knows whether the cursor is mid-line, so that output
 * breaking into a half-typed command can show it again. */
#include "console/console_priv.h"
#include "base/aj_config.h"

typedef char protocol_is_one_digit[CONSOLE_PROTOCOL < 10 ? 1 : -1];

static const char s_banner[] ANTJAM_ROM = "antjam " ANTJAM_VERSION " board=";
static const char s_clock[] ANTJAM_ROM = " clock=";
static const char s_max_l[] ANTJAM_ROM = " max_l=";
static const char s_protocol[] ANTJAM_ROM = " protocol=";
static const char s_prompt[] ANTJAM_ROM = "> ";
static const char s_rubout[] ANTJAM_ROM = "\b \b";

/* ---- output ------------------------------------------------------------------ */

/* Every byte goes through here, so the console knows whether the cursor is
 * at the start of a line. */
static void track(void *ctx, char ch)
{
    console_t *c = (console_t *)ctx;
    c->mid = ch != '\n';
    fmt_char(c->down, ch);
}

void console_rom(console_t *c, const char *s)
{
    fmt_str_rom(&c->o, s);
}

void console_newline(console_t *c)
{
    fmt_char(&c->o, '\n');
}

void console_fresh_line(console_t *c)
{
    if (c->mid)
        console_newline(c);
}

void console_retype(console_t *c)
{
    unsigned i;
    for (i = 0; i < c->len; i++)
        fmt_char(&c->o, c->line[i]);
}

void console_prompt(console_t *c)
{
    console_rom(c, s_prompt);
    console_retype(c);
}

/* ---- typing ------------------------------------------------------------------ */

static void forget_line(console_t *c)
{
    c->len = 0;
    c->err = 0;
}

/* An empty line while idle brings the banner back before the prompt, for a
 * terminal that was opened after the reset's banner went by. */
static void line_end(console_t *c)
{
    console_fresh_line(c); /* the echo of the line end */
    if (c->err)
        console_error(c, c->err, 0);
    else if (c->len)
        console_execute(c);
    else if (!c->running)
        console_banner(c);
    forget_line(c);
    if (!c->running)
        console_prompt(c);
}

/* Ctrl-C: the line being typed is dropped, and a run stops at once. */
static void interrupt(console_t *c)
{
    forget_line(c);
    console_fresh_line(c);
    console_stop(c);
    console_prompt(c);
}

void console_feed(console_t *c, int byte)
{
    bool after_cr = c->last_cr;
    c->last_cr = false;
    if (byte < 0 || byte > 255)
        return;
    if (byte == '\r' || byte == '\n') {
        c->last_cr = byte == '\r';
        if (byte == '\n' && after_cr)
            return; /* CR LF is one line end */
        line_end(c);
    } else if (byte == 3) {
        interrupt(c);
    } else if (byte == '\b' || byte == 127) {
        if (c->len && c->err != CONSOLE_ERR_LONG) {
            c->len--;
            console_rom(c, s_rubout);
        }
    } else if (byte < 0x20 || byte > 0x7E) {
        if (!c->err)
            c->err = CONSOLE_ERR_NUMBER;
    } else if (c->err == CONSOLE_ERR_LONG) {
        /* discarded: nothing more is stored or echoed */
    } else if (c->len == CONSOLE_LINE_MAX) {
        c->err = CONSOLE_ERR_LONG;
    } else {
        c->line[c->len++] = (char)byte;
        fmt_char(&c->o, (char)byte);
    }
}

void console_banner(console_t *c)
{
    console_rom(c, s_banner);
    fmt_str_rom(&c->o, c->board->name);
    console_rom(c, s_clock);
    fmt_u64(&c->o, c->board->clock_hz);
    console_rom(c, s_max_l);
    fmt_u64(&c->o, ANTJAM_MAX_L);
    console_rom(c, s_protocol);
    fmt_char(&c->o, (char)('0' + CONSOLE_PROTOCOL));
    console_newline(c);
}

void console_init(console_t *c, const aj_out_t *out, const console_board_t *board)
{
    c->down = out;
    c->board = board;
    c->o.put = track;
    c->o.ctx = c;
    cksum_init(&c->cks, &c->o);
    console_defaults(&c->p);
    c->running = CONSOLE_IDLE;
    c->jam = false;
    c->mid = false;
    c->last_cr = false;
    forget_line(c);
    console_banner(c);
    console_prompt(c);
}
