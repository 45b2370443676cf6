/* console_param.c - the console's parameters (docs/protocol.md): their
 * names, defaults, ranges and words, how `set` parses each, how `show`
 * prints it and how `help <name>` describes it. */
#include "console/console_priv.h"
#include "base/aj_config.h"
#include "base/aj_err.h"
#include "text/parse.h"

enum {
    P_MODEL, P_L, P_N, P_RHO, P_F, P_Q, P_QL, P_SEED, P_MCS, P_EVERY, P_INIT, P_ENGINE, P_GAMMA,
    P_DT, P_FORMAT, P_COLOR, P_COUNT
};
/* The names, in the order of P_* (a list: console_nth). */
static const char par_name[] ANTJAM_ROM =
    "model\0L\0N\0rho\0f\0Q\0q\0seed\0mcs\0every\0init\0engine\0Gamma\0dt\0format\0color";

#define MCS_MAX 10000000000ull  /* mcs and every: at most 1e10 */
#define SEED_MAX 9999999999999999999ull
#define AT(field) (uint8_t)offsetof(console_params_t, field)

/* The defaults: the paper's SCA (sca_params_default, which a test holds
 * them to), 10^4 MCS with a line every 100, the Langevin model's Gamma
 * and dt. An image in ANTJAM_ROM copied whole: on AVR a store of each
 * 64-bit constant would take more flash than the image. */
#define DEFAULT_L (ANTJAM_MAX_L < 500 ? ANTJAM_MAX_L : 500)
#define DEFAULT_N2 ((DEFAULT_L * 150ul + 500ul) / 1000ul) /* round(0.075 * 2L) */
static const console_params_t defaults ANTJAM_ROM = {
    .model = CONSOLE_MODEL_SCA,
    .format = CONSOLE_FORMAT_TEXT,
    .color = 0,
    .init = SCA_INIT_RANDOM,
    .engine = ENGINE_SEQUENTIAL,
    .by_rho = 1,
    .L = DEFAULT_L,
    .N = DEFAULT_N2 ? DEFAULT_N2 : 1u,
    .rho_e9 = 75000000u,
    .f = 0,
    .Q = (prob_t)((RNG_PROB_ONE * 95ull + 50u) / 100u), /* 0.95, rounded */
    .q = (prob_t)(RNG_PROB_ONE / 4u),
    .seed = 1,
    .mcs = 10000u,
    .every = 100u,
    .gamma_e9 = 245000000u,
    .dt_e9 = PARSE_E9,
};

/* n bytes from ANTJAM_ROM at src to dst: the same words on every target. */
static void rom_read(void *dst, const void *src, unsigned n)
{
    unsigned char *d = (unsigned char *)dst;
    const char *s = (const char *)src;
    while (n--)
        *d++ = (unsigned char)ANTJAM_ROM_READ_U8(s++);
}

void console_defaults(console_params_t *p)
{
    rom_read(p, &defaults, sizeof *p);
}

/* The word-valued parameters: which (P_*), their field, and where their
 * words start in `word` and how many this build takes (the models and the
 * SCA's engines it has: a value is the index of its word, and engine.h's
 * engine_kind_t is such an index). */
typedef struct {
    uint8_t par, at, first, n;
} words_t;
static const char word[] ANTJAM_ROM = "sca\0langevin\0random\0pbc\0sequential\0rejection-free\0"
                                      "text\0csv\0plot\0view\0off\0on";
static const words_t words[] ANTJAM_ROM = {
    {P_MODEL, AT(model), 0, HAVE_LANGEVIN ? 2 : 1},
    {P_INIT, AT(init), 2, 2},
#ifdef ANTJAM_NO_RFREE
    {P_ENGINE, AT(engine), 4, 1},
#else
    {P_ENGINE, AT(engine), 4, 2},
#endif
    {P_FORMAT, AT(format), 6, 4},
    {P_COLOR, AT(color), 10, 2},
};
typedef char engine_words_in_engine_kind_order[ENGINE_SEQUENTIAL == 0 && ENGINE_RFREE == 1 ? 1 : -1];

/* Whether parameter i takes words, and then its row of `words` in w. */
static bool words_of(unsigned i, words_t *w)
{
    unsigned k;
    for (k = 0; k < sizeof words / sizeof words[0]; k++) {
        rom_read(w, &words[k], sizeof *w);
        if (w->par == i)
            return true;
    }
    return false;
}

/* The numeric parameters, L .. dt in the order of P_* (init and engine,
 * which take words, have no row): the greatest and the least value, the
 * decimals (0: whole numbers, 9: units of 1e-9) and the field (L and N
 * uint16_t, rho_e9 uint32_t, f, Q and q prob_t, seed .. dt uint64_t), for
 * `set`, `show` and `help`: one table, not a call with its two 64-bit
 * constants for each. N's greatest is 2L - 1. */
typedef struct {
    uint64_t hi;
    uint32_t lo;
    uint8_t scale, at;
} range_t;
static const range_t range[] ANTJAM_ROM = {
    {ANTJAM_MAX_L, 2, 0, AT(L)},
    {0, 1, 0, AT(N)},
    {PARSE_E9 - 1u, 1, 9, AT(rho_e9)}, /* 0 < rho < 1 */
    {PARSE_E9, 0, 9, AT(f)},
    {PARSE_E9, 0, 9, AT(Q)},
    {PARSE_E9, 0, 9, AT(q)},
    {SEED_MAX, 0, 0, AT(seed)},
    {MCS_MAX, 0, 0, AT(mcs)},
    {MCS_MAX, 1, 0, AT(every)},
    {1000ull * PARSE_E9, PARSE_E9 / 1000u, 9, AT(gamma_e9)},
    {100ull * PARSE_E9, 1, 9, AT(dt_e9)},
};

/* Numeric parameter i's row of the range table. */
static void row(unsigned i, range_t *r)
{
    rom_read(r, &range[i - (i > P_ENGINE ? P_L + 2 : P_L)], sizeof *r);
}

/* Numeric parameter i's value, its field at `at` of p, a probability as
 * round(p * 1e9). */
static uint64_t value(const console_params_t *p, unsigned i, unsigned at)
{
    const void *f = (const char *)p + at;
    if (i <= P_N)
        return *(const uint16_t *)f;
    if (i == P_RHO)
        return *(const uint32_t *)f;
    if (i <= P_QL)
        return parse_prob_e9(*(const prob_t *)f);
    return *(const uint64_t *)f;
}

/* A number of the range table's kind: whole, or in units of 1e-9. */
static void number_out(console_t *c, uint64_t v, unsigned scale)
{
    if (scale)
        fmt_ratio_trim(&c->o, v, PARSE_E9, 9);
    else
        fmt_u64(&c->o, v);
}

/* Parameter i's value in p, as show prints it. */
static void value_out(console_t *c, const console_params_t *p, unsigned i)
{
    words_t w;
    range_t r;
    if (words_of(i, &w)) {
        console_rom(c, console_nth(word, w.first + *((const uint8_t *)p + w.at)));
    } else if (i == P_RHO && !p->by_rho) {
        fmt_ratio_trim(&c->o, p->N, 2u * (uint32_t)p->L, 6);
    } else {
        row(i, &r);
        number_out(c, value(p, i, r.at), r.scale);
    }
}

static const char s_bar[] ANTJAM_ROM = "|";
static const char s_colon[] ANTJAM_ROM = ": ";
static const char s_dots[] ANTJAM_ROM = "..";
static const char s_2l[] ANTJAM_ROM = "2L-1";
static const char s_default[] ANTJAM_ROM = ", default ";

/* What parameter i takes: its words ("text|csv|plot|view"), or its least
 * and greatest value ("2..500"; N's greatest is 2L-1). */
static void values_out(console_t *c, unsigned i)
{
    words_t w;
    range_t r;
    unsigned k;
    if (words_of(i, &w)) {
        for (k = 0; k < w.n; k++) {
            if (k)
                console_rom(c, s_bar);
            console_rom(c, console_nth(word, w.first + k));
        }
        return;
    }
    row(i, &r);
    number_out(c, r.lo, r.scale);
    console_rom(c, s_dots);
    if (i == P_N)
        console_rom(c, s_2l);
    else
        number_out(c, r.hi, r.scale);
}

void console_show(console_t *c)
{
    unsigned i;
    for (i = 0; i < P_COUNT; i++) {
        console_rom(c, console_nth(par_name, i));
        fmt_char(&c->o, '=');
        value_out(c, &c->p, i);
        console_newline(c);
    }
}

/* The index of a parameter's name, or -1 after ERR 3. */
static int find(console_t *c, const char *name)
{
    int i = console_find(name, par_name, P_COUNT);
    if (i < 0)
        console_error(c, CONSOLE_ERR_NAME, 0);
    return i;
}

/* help <name>: "L: 2..500, default 500", then OK. */
void console_describe(console_t *c, const char *name)
{
    console_params_t d;
    int i = find(c, name);
    if (i < 0)
        return;
    console_defaults(&d);
    console_rom(c, console_nth(par_name, (unsigned)i));
    console_rom(c, s_colon);
    values_out(c, (unsigned)i);
    console_rom(c, s_default);
    value_out(c, &d, (unsigned)i);
    console_newline(c);
    console_ok(c, 0);
}

/* A parser's refusal as a reply code: text that is no number, or a number
 * that is not allowed (too big, negative, a fraction where a whole number is
 * needed, a probability above 1). */
static unsigned refused(int err)
{
    return err == AJ_ERR_SYNTAX ? CONSOLE_ERR_NUMBER : CONSOLE_ERR_RANGE;
}

/* Each parser below stores into *out only what it accepts: 0, or the reply
 * code and *out as it was. */

/* The value of numeric parameter i as its row of the table says, N at
 * most 2L - 1. */
static unsigned number(const console_params_t *p, unsigned i, const char *s, uint64_t *out,
                       range_t *r)
{
    uint64_t v;
    int err;
    row(i, r);
    if (i == P_N)
        r->hi = 2u * (uint32_t)p->L - 1u;
    err = parse_fixed(s, r->scale, r->hi, r->scale == 0, &v);
    if (err)
        return refused(err);
    if (v < r->lo)
        return CONSOLE_ERR_RANGE;
    *out = v;
    return 0;
}

/* Parameter i set to val: 0, or the reply code. A parameter changes only
 * when its value is accepted, so a refused set changes nothing. L and rho
 * also move N (N = round(rho * 2L) when rho was set last): a value that
 * would put N outside 1 .. 2L-1 is refused with CONSOLE_ERR_RUN, whose
 * reason is then AJ_ERR_N. */
static unsigned set(console_params_t *p, unsigned i, const char *val)
{
    words_t w;
    range_t r;
    unsigned e;
    uint64_t v;
    int k;
    if (words_of(i, &w)) {
        if ((k = console_find(val, console_nth(word, w.first), w.n)) < 0)
            return CONSOLE_ERR_RANGE;
        *((uint8_t *)p + w.at) = (uint8_t)k;
        return 0;
    }
    if ((e = number(p, i, val, &v, &r)))
        return e;
    switch (i) {
    case P_L:
    case P_RHO: {
        uint16_t L = p->L, n;
        uint32_t rho = p->rho_e9;
        uint8_t by_rho = p->by_rho;
        if (i == P_L) {
            L = (uint16_t)v;
        } else {
            rho = (uint32_t)v;
            by_rho = 1;
        }
        n = by_rho ? sca_N_of_rho(rho, L) : p->N;
        if (n < 1u || n >= 2u * (uint32_t)L)
            return CONSOLE_ERR_RUN;
        p->L = L;
        p->N = n;
        p->rho_e9 = rho;
        p->by_rho = by_rho;
        return 0;
    }
    case P_N:
        p->N = (uint16_t)v;
        p->by_rho = 0;
        return 0;
    default:
        if (i <= P_QL)
            *(prob_t *)(void *)((char *)p + r.at) = parse_prob_of_e9(v);
        else
            *(uint64_t *)(void *)((char *)p + r.at) = v;
        return 0;
    }
}

/* set <name> <value>, and its reply: a word not among a parameter's words
 * gets them after the ERR 5 ("ERR 5 out of range: text|csv|plot|view"). */
void console_set_reply(console_t *c, const char *name, const char *val)
{
    words_t w;
    unsigned e;
    int i = find(c, name);
    if (i < 0)
        return;
    if (!(e = set(&c->p, (unsigned)i, val))) {
        console_ok(c, 0);
        return;
    }
    console_error_start(c, e, AJ_ERR_N); /* the reason of an ERR 8 */
    if (words_of((unsigned)i, &w)) {
        console_rom(c, s_colon);
        values_out(c, (unsigned)i);
    }
    console_newline(c);
}
