/* console_param.c - the console's parameters (docs/protocol.md): their
 * names, defaults and ranges, how `set` parses each and how `show` prints
 * it. */
#include "console_priv.h"
#include "aj_config.h"
#include "aj_err.h"
#include "parse.h"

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

static void show_e9(console_t *c, uint64_t v)
{
    fmt_ratio_trim(&c->o, v, PARSE_E9, 9);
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
        case P_INIT: console_rom(c, word[W_INIT + p->init]); break;
        case P_ENGINE: console_rom(c, eng_name((eng_kind_t)p->engine)); break;
        case P_GAMMA: show_e9(c, p->gamma_e9); break;
        case P_DT: show_e9(c, p->dt_e9); break;
        case P_FORMAT: console_rom(c, word[W_FORMAT + p->format]); break;
        default: console_rom(c, word[W_COLOR + p->color]); break;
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

/* A whole number in lo .. hi. */
static unsigned whole(const char *s, uint64_t lo, uint64_t hi, uint64_t *out)
{
    uint64_t v;
    int err = parse_u64(s, hi, &v);
    if (err)
        return refused(err);
    if (v < lo)
        return CONSOLE_ERR_RANGE;
    *out = v;
    return 0;
}

/* A decimal in units of 1e-9, above lo_e9 - 1 and at most hi_e9. */
static unsigned decimal(const char *s, uint64_t lo_e9, uint64_t hi_e9, uint64_t *out)
{
    uint64_t v;
    int err = parse_fixed(s, 9, hi_e9, false, &v);
    if (err)
        return refused(err);
    if (v < lo_e9)
        return CONSOLE_ERR_RANGE;
    *out = v;
    return 0;
}

/* A probability, [0, 1]. */
static unsigned probability(const char *s, prob_t *out)
{
    prob_t v;
    int err = parse_prob(s, &v);
    if (err)
        return refused(err);
    *out = v;
    return 0;
}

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
    eng_kind_t k;
    while (s[n] != '\0')
        n++;
    if (eng_from_name(s, n, &k))
        return CONSOLE_ERR_RANGE;
    *out = (uint8_t)k;
    return 0;
}

/* set <name> <value>: a parameter changes only when its value is accepted,
 * so a refused set changes nothing. L and rho also move N (N = round(rho *
 * 2L) when rho was set last): a value that would put N outside 1 .. 2L-1
 * is refused with CONSOLE_ERR_RUN, whose reason is then AJ_ERR_N. */
unsigned console_set(console_t *c, const char *name, const char *val)
{
    console_params_t *p = &c->p;
    unsigned e;
    uint64_t v;
    int i = console_find(name, par_name[0], sizeof par_name[0], P_COUNT);
    switch (i) {
    case P_MODEL: return choice(val, W_MODEL, HAVE_LANGEVIN ? 2 : 1, &p->model);
    case P_INIT: return choice(val, W_INIT, 2, &p->init);
    case P_ENGINE: return engine(val, &p->engine);
    case P_FORMAT: return choice(val, W_FORMAT, 4, &p->format);
    case P_COLOR: return choice(val, W_COLOR, 2, &p->color);
    case P_L:
    case P_RHO: {
        uint16_t L = p->L, n;
        uint32_t rho = p->rho_e9;
        uint8_t by_rho = p->by_rho;
        if (i == P_L) {
            if ((e = whole(val, 2, ANTJAM_MAX_L, &v)))
                return e;
            L = (uint16_t)v;
        } else {
            /* 0 < rho < 1: 1 (or what rounds to it) is out of range */
            if ((e = decimal(val, 1, PARSE_E9 - 1u, &v)))
                return e;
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
        if ((e = whole(val, 1, 2u * (uint32_t)p->L - 1u, &v)))
            return e;
        p->N = (uint16_t)v;
        p->by_rho = 0;
        return 0;
    case P_F: return probability(val, &p->f);
    case P_Q: return probability(val, &p->Q);
    case P_QL: return probability(val, &p->q);
    case P_SEED: return whole(val, 0, SEED_MAX, &p->seed);
    case P_MCS: return whole(val, 0, MCS_MAX, &p->mcs);
    case P_EVERY: return whole(val, 1, MCS_MAX, &p->every);
    case P_GAMMA: return decimal(val, PARSE_E9 / 1000u, 1000ull * PARSE_E9, &p->gamma_e9);
    case P_DT: return decimal(val, 1, 100ull * PARSE_E9, &p->dt_e9);
    default: return CONSOLE_ERR_NAME;
    }
}
