/* console.c - the line editor, the commands and the runs of the console.
 * Every text lives in AJ_ROM (flash on AVR, where RAM is 2 KiB). */
#include "console.h"
#include "aj_config.h"
#include "aj_err.h"
#include "parse.h"
#include "statfmt.h"

#ifdef ANTJAM_NO_LANGEVIN
#define HAVE_LANGEVIN 0
#else
#define HAVE_LANGEVIN 1
#endif

/* The error codes of the protocol's replies. */
enum {
    E_COMMAND = 1, /* unknown command */
    E_ARGS = 2,    /* wrong number of arguments */
    E_NAME = 3,    /* unknown parameter */
    E_NUMBER = 4,  /* invalid number, or a byte that is not printable */
    E_RANGE = 5,   /* out of range */
    E_LONG = 6,    /* line too long */
    E_BUSY = 7,    /* a run is streaming */
    E_RUN = 8      /* the parameter set makes no valid run */
};

static const char err_text[7][27] AJ_ROM = {
    "unknown command", "wrong number of arguments", "unknown parameter", "invalid number",
    "out of range",    "line too long",             "busy"};

enum { C_HELP, C_SHOW, C_SET, C_RUN, C_STOP, C_STATUS, C_RESET, C_COUNT };
static const char cmd_name[C_COUNT][7] AJ_ROM = {"help", "show", "set",  "run",
                                                 "stop", "status", "reset"};

enum {
    P_MODEL, P_L, P_N, P_RHO, P_F, P_Q, P_QL, P_SEED, P_MCS, P_EVERY, P_INIT, P_ENGINE, P_GAMMA,
    P_DT, P_FORMAT, P_COUNT
};
static const char par_name[P_COUNT][7] AJ_ROM = {"model", "L",      "N",     "rho",  "f",
                                                 "Q",     "q",      "seed",  "mcs",  "every",
                                                 "init",  "engine", "Gamma", "dt",   "format"};

/* The words of the three word-valued parameters: model, init, format. */
enum { W_MODEL = 0, W_INIT = 2, W_FORMAT = 4, W_COUNT = 7 };
static const char word[W_COUNT][9] AJ_ROM = {"sca",  "langevin", "random", "pbc",
                                             "text", "csv",      "plot"};

static const char s_banner[] AJ_ROM = "antjam " ANTJAM_VERSION " board=";
static const char s_clock[] AJ_ROM = " clock=";
static const char s_max_l[] AJ_ROM = " max_l=";
static const char s_protocol[] AJ_ROM = " protocol=";
static const char s_prompt[] AJ_ROM = "> ";
static const char s_rubout[] AJ_ROM = "\b \b";
static const char s_ok[] AJ_ROM = "OK";
static const char s_running[] AJ_ROM = " running";
static const char s_done[] AJ_ROM = " done";
static const char s_stopped[] AJ_ROM = " stopped";
static const char s_err[] AJ_ROM = "ERR ";
static const char s_idle[] AJ_ROM = "state=idle\n";
static const char s_state_t[] AJ_ROM = "state=running t=";
static const char s_help[] AJ_ROM =
    "help                this list\n"
    "show                every parameter\n"
    "set <name> <value>  change one\n"
    "run                 start a run\n"
    "stop                end it (or Ctrl-C)\n"
    "status              idle, or running and t\n"
    "reset               every parameter to its default\n"
    "names: model L N rho f Q q seed mcs every init engine Gamma dt format\n";

#define MCS_MAX 10000000000ull  /* mcs and every: at most 1e10 */
#define SEED_MAX 9999999999999999999ull
#define E9 1000000000u

/* ---- output ------------------------------------------------------------------ */

/* Every byte goes through here, so the console knows whether the cursor is
 * at the start of a line. */
static void track(void *ctx, char ch)
{
    con_t *c = (con_t *)ctx;
    c->mid = ch != '\n';
    fmt_char(c->down, ch);
}

static void rom(con_t *c, const char *s)
{
    fmt_str_rom(&c->o, s);
}

static void newline(con_t *c)
{
    fmt_char(&c->o, '\n');
}

/* Start output on a line of its own. */
static void fresh_line(con_t *c)
{
    if (c->mid)
        newline(c);
}

/* What the person has typed so far, again (after output broke into it). */
static void retype(con_t *c)
{
    unsigned i;
    for (i = 0; i < c->len; i++)
        fmt_char(&c->o, c->line[i]);
}

static void prompt(con_t *c)
{
    rom(c, s_prompt);
    retype(c);
}

static void ok(con_t *c, const char *what)
{
    rom(c, s_ok);
    if (what)
        rom(c, what);
    newline(c);
}

/* "ERR <code> <message>"; for E_RUN the message is aj_strerror(why). */
static void error(con_t *c, unsigned code, int why)
{
    rom(c, s_err);
    fmt_u64(&c->o, code);
    fmt_char(&c->o, ' ');
    rom(c, code == E_RUN ? aj_strerror(why) : err_text[code - 1u]);
    newline(c);
}

/* ---- words ------------------------------------------------------------------- */

/* Whether the text w equals the AJ_ROM string r. */
static bool is(const char *w, const char *r)
{
    char ch;
    while ((ch = (char)AJ_ROM_READ_U8(r)) != '\0') {
        if (*w != ch)
            return false;
        w++;
        r++;
    }
    return *w == '\0';
}

/* The index of w among n AJ_ROM strings of `width` bytes from table, or -1. */
static int find(const char *w, const char *table, unsigned width, unsigned n)
{
    unsigned i;
    for (i = 0; i < n; i++)
        if (is(w, table + i * width))
            return (int)i;
    return -1;
}

/* ---- parameters -------------------------------------------------------------- */

void console_defaults(con_params_t *p)
{
    sca_params_t s;
    sca_params_default(&s);
    p->model = CON_MODEL_SCA;
    p->format = CON_FORMAT_TEXT;
    p->init = (uint8_t)s.init;
    p->engine = ENG_SEQUENTIAL;
    p->by_rho = 1;
    p->L = s.L;
    p->N = s.N; /* round(0.075 * 2L) */
    p->rho_e9 = 75000000u;
    p->f = s.f;
    p->Q = s.Q;
    p->q = s.q;
    p->seed = s.seed;
    p->mcs = 10000u;
    p->every = 100u;
    p->gamma_e9 = 245000000u;
    p->dt_e9 = E9;
}

static void show_e9(con_t *c, uint64_t v)
{
    fmt_ratio_trim(&c->o, v, E9, 9);
}

static void show(con_t *c)
{
    const con_params_t *p = &c->p;
    unsigned i;
    for (i = 0; i < P_COUNT; i++) {
        rom(c, par_name[i]);
        fmt_char(&c->o, '=');
        switch (i) {
        case P_MODEL: rom(c, word[W_MODEL + p->model]); break;
        case P_L: fmt_u64(&c->o, p->L); break;
        case P_N: fmt_u64(&c->o, p->N); break;
        case P_RHO:
            if (p->by_rho)
                show_e9(c, p->rho_e9);
            else
                fmt_ratio_trim(&c->o, p->N, 2u * (uint32_t)p->L, 6);
            break;
        case P_F: show_e9(c, parse_prob_e9(p->f)); break;
        case P_Q: show_e9(c, parse_prob_e9(p->Q)); break;
        case P_QL: show_e9(c, parse_prob_e9(p->q)); break;
        case P_SEED: fmt_u64(&c->o, p->seed); break;
        case P_MCS: fmt_u64(&c->o, p->mcs); break;
        case P_EVERY: fmt_u64(&c->o, p->every); break;
        case P_INIT: rom(c, word[W_INIT + p->init]); break;
        case P_ENGINE: rom(c, eng_name((eng_kind_t)p->engine)); break;
        case P_GAMMA: show_e9(c, p->gamma_e9); break;
        case P_DT: show_e9(c, p->dt_e9); break;
        default: rom(c, word[W_FORMAT + p->format]); break;
        }
        newline(c);
    }
}

/* A parser's refusal as a reply code: text that is no number, or a number
 * that is not allowed (too big, negative, a fraction where a whole number is
 * needed, a probability above 1). */
static unsigned refused(int err)
{
    return err == AJ_ERR_SYNTAX ? E_NUMBER : E_RANGE;
}

/* A whole number in lo .. hi into *v, or the reply code. */
static unsigned whole(const char *s, uint64_t lo, uint64_t hi, uint64_t *v)
{
    int err = parse_u64(s, hi, v);
    if (err)
        return refused(err);
    return *v < lo ? E_RANGE : 0u;
}

/* A decimal in units of 1e-9, above lo_e9 - 1 and at most hi_e9. */
static unsigned decimal(const char *s, uint64_t lo_e9, uint64_t hi_e9, uint64_t *v)
{
    int err = parse_fixed(s, 9, hi_e9, false, v);
    if (err)
        return refused(err);
    return *v < lo_e9 ? E_RANGE : 0u;
}

/* One of n words starting at index first of the word table. */
static unsigned choice(const char *s, unsigned first, unsigned n, uint8_t *out)
{
    int i = find(s, word[first], sizeof word[0], n);
    if (i < 0)
        return E_RANGE;
    *out = (uint8_t)i;
    return 0;
}

/* An engine this build has, by the name engine.h gives it. */
static unsigned engine(const char *s, uint8_t *out)
{
    size_t n = 0;
    eng_kind_t k;
    while (s[n] != '\0')
        n++;
    if (eng_from_name(s, n, &k))
        return E_RANGE;
    *out = (uint8_t)k;
    return 0;
}

/* set <name> <value>: parse into locals, store only when all is well, so a
 * refused set changes nothing. */
static unsigned set(con_t *c, const char *name, const char *val)
{
    con_params_t *p = &c->p;
    int i = find(name, par_name[0], sizeof par_name[0], P_COUNT);
    unsigned e;
    uint64_t v;
    prob_t pr;
    int err;
    switch (i) {
    case P_MODEL: return choice(val, W_MODEL, HAVE_LANGEVIN ? 2 : 1, &p->model);
    case P_INIT: return choice(val, W_INIT, 2, &p->init);
    case P_ENGINE: return engine(val, &p->engine);
    case P_FORMAT: return choice(val, W_FORMAT, 3, &p->format);
    case P_L:
        if ((e = whole(val, 2, ANTJAM_MAX_L, &v)))
            return e;
        p->L = (uint16_t)v;
        if (p->by_rho)
            p->N = sca_N_of_rho(p->rho_e9, p->L);
        return 0;
    case P_N:
        if ((e = whole(val, 1, 2u * (uint32_t)p->L - 1u, &v)))
            return e;
        p->N = (uint16_t)v;
        p->by_rho = 0;
        return 0;
    case P_RHO:
        if ((e = decimal(val, 1, E9, &v)))
            return e;
        if (v == E9)
            return E_RANGE;
        p->rho_e9 = (uint32_t)v;
        p->N = sca_N_of_rho(p->rho_e9, p->L);
        p->by_rho = 1;
        return 0;
    case P_F:
    case P_Q:
    case P_QL:
        if ((err = parse_prob(val, &pr)))
            return refused(err);
        if (i == P_F)
            p->f = pr;
        else if (i == P_Q)
            p->Q = pr;
        else
            p->q = pr;
        return 0;
    case P_SEED: e = whole(val, 0, SEED_MAX, &v); break;
    case P_MCS: e = whole(val, 0, MCS_MAX, &v); break;
    case P_EVERY: e = whole(val, 1, MCS_MAX, &v); break;
    case P_GAMMA: e = decimal(val, E9 / 1000u, 1000ull * E9, &v); break;
    case P_DT: e = decimal(val, 1, 100ull * E9, &v); break;
    default: return E_NAME;
    }
    if (e)
        return e;
    if (i == P_SEED)
        p->seed = v;
    else if (i == P_MCS)
        p->mcs = v;
    else if (i == P_EVERY)
        p->every = v;
    else if (i == P_GAMMA)
        p->gamma_e9 = v;
    else
        p->dt_e9 = v;
    return 0;
}

/* ---- runs -------------------------------------------------------------------- */

/* Each model's part of a run: start (validating the whole set first), the
 * csv header, advance, a stats line, the end line. out is the checksummed
 * output, or for plot lines the plain one. */

static void sca_header(con_t *c)
{
    sfmt_sca_header(&c->cks.out);
}

static int sca_start(con_t *c)
{
    const con_params_t *p = &c->p;
    sca_params_t s;
    int err;
    s.L = p->L;
    s.N = p->N;
    s.Q = p->Q;
    s.q = p->q;
    s.f = p->f;
    s.seed = p->seed;
    s.init = (sca_init_t)p->init;
    if (!(err = eng_init(&c->run.sca.e, (eng_kind_t)p->engine, &s)))
        report_start(&c->run.sca.rep, eng_sca(&c->run.sca.e));
    return err;
}

static void sca_line(con_t *c)
{
    const sca_t *s = eng_sca(&c->run.sca.e);
    if (c->p.format == CON_FORMAT_TEXT)
        report_line(&c->run.sca.rep, s, &c->cks.out);
    else if (c->p.format == CON_FORMAT_CSV)
        sfmt_sca_line(&c->run.sca.rep, s, &c->cks.out, false);
    else
        sfmt_sca_line(&c->run.sca.rep, s, &c->o, true);
}

static void sca_end(con_t *c)
{
    const sca_t *s = eng_sca(&c->run.sca.e);
    if (c->p.format == CON_FORMAT_TEXT)
        report_summary(s, &c->cks.out);
    else if (c->p.format == CON_FORMAT_CSV)
        sfmt_sca_end(s, &c->cks.out);
}

#if HAVE_LANGEVIN
static void lgv_header(con_t *c)
{
    sfmt_lgv_header(&c->cks.out);
}

static int lgv_start(con_t *c)
{
    const con_params_t *p = &c->p;
    lgv_params_t g;
    int err;
    lgv_params_default(&g);
    g.model.L = p->L;
    g.model.N = FX_INT(p->N);
    g.model.Q = p->Q;
    g.model.q = p->q;
    g.model.f = p->f;
    g.gamma = fx_from_e9(p->gamma_e9);
    g.dt = fx_from_e9(p->dt_e9);
    g.seed = p->seed;
    if (!(err = lgv_init(&c->run.lgv.s, &g)))
        lgv_report_start(&c->run.lgv.rep, &c->run.lgv.s);
    return err;
}

/* Up to CON_LGV_STEPS steps, never past the next line or the end. */
static uint64_t lgv_advance(con_t *c)
{
    uint64_t k = CON_LGV_STEPS, t = c->run.lgv.s.t;
    if (k > c->to_line)
        k = c->to_line;
    if (c->p.mcs && k > c->p.mcs - t)
        k = c->p.mcs - t;
    lgv_run(&c->run.lgv.s, k);
    return k;
}

static void lgv_line(con_t *c)
{
    if (c->p.format == CON_FORMAT_TEXT)
        lgv_report_line(&c->run.lgv.rep, &c->run.lgv.s, &c->cks.out);
    else if (c->p.format == CON_FORMAT_CSV)
        sfmt_lgv_line(&c->run.lgv.rep, &c->run.lgv.s, &c->cks.out, false);
    else
        sfmt_lgv_line(&c->run.lgv.rep, &c->run.lgv.s, &c->o, true);
}

static void lgv_end(con_t *c)
{
    if (c->p.format == CON_FORMAT_TEXT)
        lgv_report_summary(&c->run.lgv.s, &c->cks.out);
    else if (c->p.format == CON_FORMAT_CSV)
        sfmt_lgv_end(&c->run.lgv.s, &c->cks.out);
}

static uint64_t lgv_time(const con_t *c)
{
    return c->run.lgv.s.t;
}

#else /* the SCA alone: `set model langevin` is refused, none of this runs */
static void lgv_header(con_t *c) { (void)c; }
static int lgv_start(con_t *c) { (void)c; return AJ_ERR_ARG; }
static uint64_t lgv_advance(con_t *c) { (void)c; return 1; }
static void lgv_line(con_t *c) { (void)c; }
static void lgv_end(con_t *c) { (void)c; }
static uint64_t lgv_time(const con_t *c) { (void)c; return 0; }
#endif

static bool sca_model(const con_t *c)
{
    return !HAVE_LANGEVIN || c->p.model == CON_MODEL_SCA;
}

static uint64_t run_t(const con_t *c)
{
    return sca_model(c) ? eng_sca_const(&c->run.sca.e)->t : lgv_time(c);
}

static void start(con_t *c)
{
    int err = sca_model(c) ? sca_start(c) : lgv_start(c);
    if (err) {
        error(c, E_RUN, err);
        return;
    }
    c->running = true;
    c->to_line = c->p.every;
    ok(c, s_running);
    if (c->p.format == CON_FORMAT_CSV) {
        if (sca_model(c))
            sca_header(c);
        else
            lgv_header(c);
    }
}

/* The end line of the run so far (none in plot format); then idle. */
static void finish(con_t *c)
{
    fresh_line(c);
    if (sca_model(c))
        sca_end(c);
    else
        lgv_end(c);
    c->running = false;
}

bool console_poll(con_t *c)
{
    uint64_t k = 1, t;
    bool end;
    if (!c->running)
        return false;
    if (sca_model(c))
        eng_mcs(&c->run.sca.e);
    else
        k = lgv_advance(c);
    t = run_t(c);
    c->to_line -= k;
    end = c->p.mcs && t >= c->p.mcs;
    if (c->to_line && !end)
        return true;
    /* Output breaks into a half-typed command: that goes on a line of its
     * own and is shown again afterwards. */
    fresh_line(c);
    if (c->to_line == 0) {
        if (sca_model(c))
            sca_line(c);
        else
            lgv_line(c);
        c->to_line = c->p.every;
    }
    if (!end) {
        retype(c);
        return true;
    }
    finish(c);
    ok(c, s_done);
    prompt(c);
    return false;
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

static void execute(con_t *c)
{
    static const uint8_t nargs[C_COUNT] AJ_ROM = {1, 1, 3, 1, 1, 1, 1};
    char *w[4];
    unsigned n, e;
    int cmd;
    c->line[c->len] = '\0';
    n = split(c->line, w);
    if (n == 0)
        return;
    cmd = find(w[0], cmd_name[0], sizeof cmd_name[0], C_COUNT);
    if (cmd < 0) {
        error(c, E_COMMAND, 0);
        return;
    }
    if (c->running && cmd != C_STOP && cmd != C_STATUS && cmd != C_RESET) {
        error(c, E_BUSY, 0);
        return;
    }
    if (n != AJ_ROM_READ_U8(&nargs[cmd])) {
        error(c, E_ARGS, 0);
        return;
    }
    switch (cmd) {
    case C_HELP:
        rom(c, s_help);
        ok(c, 0);
        break;
    case C_SHOW:
        show(c);
        ok(c, 0);
        break;
    case C_SET:
        if ((e = set(c, w[1], w[2])))
            error(c, e, 0);
        else
            ok(c, 0);
        break;
    case C_RUN: start(c); break;
    case C_STOP:
        if (c->running) {
            finish(c);
            ok(c, s_stopped);
        } else {
            ok(c, 0);
        }
        break;
    case C_STATUS:
        if (c->running) {
            rom(c, s_state_t);
            fmt_u64(&c->o, run_t(c));
            newline(c);
        } else {
            rom(c, s_idle);
        }
        ok(c, 0);
        break;
    default: /* C_RESET: a run in progress ends with its end line */
        if (c->running)
            finish(c);
        console_defaults(&c->p);
        ok(c, 0);
        break;
    }
}

/* ---- typing ------------------------------------------------------------------ */

static void forget_line(con_t *c)
{
    c->len = 0;
    c->err = 0;
}

static void line_end(con_t *c)
{
    fresh_line(c); /* the echo of the line end */
    if (c->err)
        error(c, c->err, 0);
    else if (c->len)
        execute(c);
    forget_line(c);
    if (!c->running)
        prompt(c);
}

/* Ctrl-C: the line being typed is dropped, and a run stops at once. */
static void interrupt(con_t *c)
{
    forget_line(c);
    fresh_line(c);
    if (c->running) {
        finish(c);
        ok(c, s_stopped);
    } else {
        ok(c, 0);
    }
    prompt(c);
}

void console_feed(con_t *c, int byte)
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
        if (c->len && c->err != E_LONG) {
            c->len--;
            rom(c, s_rubout);
        }
    } else if (byte < 0x20 || byte > 0x7E) {
        if (!c->err)
            c->err = E_NUMBER;
    } else if (c->err == E_LONG) {
        /* discarded: nothing more is stored or echoed */
    } else if (c->len == CON_LINE_MAX) {
        c->err = E_LONG;
    } else {
        c->line[c->len++] = (char)byte;
        fmt_char(&c->o, (char)byte);
    }
}

void console_init(con_t *c, const aj_out_t *out, const con_board_t *board)
{
    c->down = out;
    c->o.put = track;
    c->o.ctx = c;
    cks_init(&c->cks, &c->o);
    console_defaults(&c->p);
    c->running = false;
    c->mid = false;
    c->last_cr = false;
    forget_line(c);
    rom(c, s_banner);
    fmt_str(&c->o, board->name);
    rom(c, s_clock);
    fmt_u64(&c->o, board->clock_hz);
    rom(c, s_max_l);
    fmt_u64(&c->o, ANTJAM_MAX_L);
    rom(c, s_protocol);
    fmt_u64(&c->o, CON_PROTOCOL);
    newline(c);
    prompt(c);
}
