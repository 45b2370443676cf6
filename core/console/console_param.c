/* console_param.c - the console's parameters (docs/protocol.md): their
 * names, defaults and ranges, how `set` parses each and how `show` prints
 * it. */
#include "console/console_priv.h"
#include "base/aj_config.h"
#include "base/aj_err.h"
#include "text/parse.h"

enum {
    P_MODEL, P_L, P_N, P_RHO, P_F, P_Q, P_QL, P_SEED, P_MCS, P_EVERY, P_INIT, P_ENGINE, P_GAMMA,
    P_DT, P_FORMAT, P_COLOR, P_COUNT
};
static const char par_name[P_COUNT][7] ANTJAM_ROM = {"model", "L",      "N",     "rho",  "f",
                                                 "Q",     "q",      "seed",  "mcs",  "every",
                                                 "init",  "engine", "Gamma", "dt",   "format",
                                                 "color"};

/* The words of the word-valued parameters: model, init, format, color. */
enum { W_MODEL = 0, W_INIT = 2, W_FORMAT = 4, W_COLOR = 8, W_COUNT = 10 };
static const char word[W_COUNT][9] ANTJAM_ROM = {"sca",  "langevin", "random", "pbc", "text",
                                             "csv",  "plot",     "view",   "off", "on"};

#define MCS_MAX 10000000000ull  /* mcs and every: at most 1e10 */
#define SEED_MAX 9999999999999999999ull

void console_defaults(console_params_t *p)
{
    sca_params_t s;
    sca_params_default(&s);
    p->model = CONSOLE_MODEL_SCA;
    p->format = CONSOLE_FORMAT_TEXT;
    p->color = 0;
    p->init = (uint8_t)s.init;
    p->engine = ENGINE_SEQUENTIAL;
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
    p->dt_e9 = PARSE_E9;
}

void console_demo_params(console_params_t *p)
{
    uint8_t color = p->color;
    console_defaults(p);
    p->color = color;
    p->format = CONSOLE_FORMAT_VIEW;
    p->L = CONSOLE_DEMO_L;
    p->N = CONSOLE_DEMO_N;
#ifdef CONSOLE_DEMO_RHO_E9
    p->rho_e9 = CONSOLE_DEMO_RHO_E9;
#else
    p->by_rho = 0;
#endif
    p->seed = CONSOLE_DEMO_SEED;
    p->every = CONSOLE_DEMO_EVERY;
    p->mcs = 0;
}

/* The numeric parameters, L .. dt in the order of P_*: the greatest and the
 * least value, the decimals (0: whole numbers, 9: units of 1e-9) and the
 * field (offsetof in console_params_t: L and N uint16_t, rho_e9 uint32_t,
 * f, Q and q prob_t, seed .. dt uint64_t), for `set` and `show`: one table,
 * not a call with its two 64-bit constants for each. N's greatest is 2L - 1,
 * and init and engine take words. */
typedef struct {
    uint64_t hi;
    uint32_t lo;
    uint8_t scale, at;
} range_t;
#define AT(field) (uint8_t)offsetof(console_params_t, field)
static const range_t range[P_DT - P_L + 1] ANTJAM_ROM = {
    [P_L - P_L] = {ANTJAM_MAX_L, 2, 0, AT(L)},
    [P_N - P_L] = {0, 1, 0, AT(N)},
    [P_RHO - P_L] = {PARSE_E9 - 1u, 1, 9, AT(rho_e9)}, /* 0 < rho < 1 */
    [P_F - P_L] = {PARSE_E9, 0, 9, AT(f)},
    [P_Q - P_L] = {PARSE_E9, 0, 9, AT(Q)},
    [P_QL - P_L] = {PARSE_E9, 0, 9, AT(q)},
    [P_SEED - P_L] = {SEED_MAX, 0, 0, AT(seed)},
    [P_MCS - P_L] = {MCS_MAX, 0, 0, AT(mcs)},
    [P_EVERY - P_L] = {MCS_MAX, 1, 0, AT(every)},
    [P_GAMMA - P_L] = {1000ull * PARSE_E9, PARSE_E9 / 1000u, 9, AT(gamma_e9)},
    [P_DT - P_L] = {100ull * PARSE_E9, 1, 9, AT(dt_e9)},
};

/* Numeric parameter i's value (L .. dt, not init or engine), a probability
 * as round(p * 1e9). */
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

void console_show(console_t *c)
{
    const console_params_t *p = &c->p;
    unsigned i;
    for (i = 0; i < P_COUNT; i++) {
        console_rom(c, par_name[i]);
        fmt_char(&c->o, '=');
        switch (i) {
        case P_MODEL: console_rom(c, word[W_MODEL + p->model]); break;
        case P_INIT: console_rom(c, word[W_INIT + p->init]); break;
        case P_ENGINE: console_rom(c, engine_name((engine_kind_t)p->engine)); break;
        case P_FORMAT: console_rom(c, word[W_FORMAT + p->format]); break;
        case P_COLOR: console_rom(c, word[W_COLOR + p->color]); break;
        case P_RHO:
            if (!p->by_rho) {
                fmt_ratio_trim(&c->o, p->N, 2u * (uint32_t)p->L, 6);
                break;
            }
            /* fall through */
        default: {
            const range_t *r = &range[i - P_L];
            uint64_t v = value(p, i, ANTJAM_ROM_READ_U8(&r->at));
            if (ANTJAM_ROM_READ_U8(&r->scale))
                fmt_ratio_trim(&c->o, v, PARSE_E9, 9);
            else
                fmt_u64(&c->o, v);
        }
        }
        console_newline(c);
    }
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

/* One of n words starting at index first of the word table. */
static unsigned choice(const char *s, unsigned first, unsigned n, uint8_t *out)
{
    int i = console_find(s, word[first], sizeof word[0], n);
    if (i < 0)
        return CONSOLE_ERR_RANGE;
    *out = (uint8_t)i;
    return 0;
}

/* An engine this build has, by the name engine.h gives it. */
static unsigned engine(const char *s, uint8_t *out)
{
    size_t n = 0;
    engine_kind_t k;
    while (s[n] != '\0')
        n++;
    if (engine_from_name(s, n, &k))
        return CONSOLE_ERR_RANGE;
    *out = (uint8_t)k;
    return 0;
}

/* The value of numeric parameter i (L .. dt, not init or engine) as its
 * row of the table says, N at most 2L - 1. The row is read into RAM whole,
 * byte by byte: the same words on every target. */
static unsigned number(const console_params_t *p, int i, const char *s, uint64_t *out)
{
    range_t r;
    unsigned char *d = (unsigned char *)&r;
    const char *src = (const char *)&range[i - P_L];
    uint64_t v;
    unsigned k;
    int err;
    for (k = 0; k < sizeof r; k++)
        d[k] = (unsigned char)ANTJAM_ROM_READ_U8(src + k);
    if (i == P_N)
        r.hi = 2u * (uint32_t)p->L - 1u;
    /* Every byte of r was read above; cppcheck cannot see it through d. */
    /* cppcheck-suppress uninitvar */
    err = parse_fixed(s, r.scale, r.hi, r.scale == 0, &v);
    if (err)
        return refused(err);
    if (v < r.lo)
        return CONSOLE_ERR_RANGE;
    *out = v;
    return 0;
}

/* set <name> <value>: a parameter changes only when its value is accepted,
 * so a refused set changes nothing. L and rho also move N (N = round(rho *
 * 2L) when rho was set last): a value that would put N outside 1 .. 2L-1
 * is refused with CONSOLE_ERR_RUN, whose reason is then AJ_ERR_N. */
unsigned console_set(console_t *c, const char *name, const char *val)
{
    console_params_t *p = &c->p;
    unsigned e, at;
    uint64_t v;
    int i = console_find(name, par_name[0], sizeof par_name[0], P_COUNT);
    switch (i) {
    case -1: return CONSOLE_ERR_NAME;
    case P_MODEL: return choice(val, W_MODEL, HAVE_LANGEVIN ? 2 : 1, &p->model);
    case P_INIT: return choice(val, W_INIT, 2, &p->init);
    case P_ENGINE: return engine(val, &p->engine);
    case P_FORMAT: return choice(val, W_FORMAT, 4, &p->format);
    case P_COLOR: return choice(val, W_COLOR, 2, &p->color);
    default: break;
    }
    if ((e = number(p, i, val, &v)))
        return e;
    at = ANTJAM_ROM_READ_U8(&range[i - P_L].at);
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
            *(prob_t *)(void *)((char *)p + at) = parse_prob_of_e9(v);
        else
            *(uint64_t *)(void *)((char *)p + at) = v;
        return 0;
    }
}
