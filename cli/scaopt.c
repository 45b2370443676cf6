/* scaopt.c - the SCA's common flags, and L and N from --L, --N, --rho, --init. */
#include <stdio.h>
#include <string.h>
#include "base/aj_config.h"
#include "base/aj_err.h"
#include "sca/multispin.h"
#include "text/parse.h"
#include "port.h"
#include "reduced/reduced.h"
#include "scaopt.h"

/* scaopt_N hands the reduced model's L to sca_N_of_rho too. */
typedef char scaopt_red_L_fits[REDUCED_L_MAX <= 32767u ? 1 : -1];

/* One --engine flag for every command that runs the SCA. */
#define SCAOPT_ENGINE_FLAG                                                               \
    {"engine", "name", "sequential",                                                     \
     "sequential (the paper's random-sequential update) or rejection-free (the same "   \
     "chain, skipping the updates that change nothing; its own random stream); sweep "  \
     "also multispin (points in the bit slots of words, " CLI_STR(MULTISPIN_LANE_BITS) " a lane)"}

const cli_flag_t scaopt_flags[] = {
    {"L", "n", NULL,
     "lane length, 2 .. " CLI_STR(ANTJAM_MAX_L) " (default 500, or (N+20)/2 with --init pbc)"},
    SCAOPT_FLAG_Q,
    SCAOPT_FLAG_q,
    {"mcs", "n", "10000", "Monte Carlo steps (2L updates each) in the measurement window"},
    SCAOPT_FLAG_BURN,
    CLI_SEED_FLAG,
    {"init", "name", "random",
     "initial condition: random (N random cells) or pbc (a full middle block)"},
    SCAOPT_ENGINE_FLAG,
    CLI_FLAGS_END};

const cli_flag_t scaopt_engine_flags[] = {SCAOPT_ENGINE_FLAG, CLI_FLAGS_END};

int scaopt_engine(const cli_args_t *a, engine_kind_t *kind)
{
    const char *name = cli_text(a, "engine");
    if (strcmp(name, SCAOPT_MULTISPIN) == 0) {
        if (strcmp(a->cmd->name, "leaving") == 0)
            return cli_fail(a, "engine", "multispin does not measure T_leaving, which leaving "
                                         "needs: use %s or %s",
                            engine_name(ENGINE_SEQUENTIAL), engine_name(ENGINE_RFREE));
        if (strcmp(a->cmd->name, "lifetimes") == 0)
            return cli_fail(a, "engine", "multispin's slots share their lane's stream of "
                                         "picks, so their spells are not independent: use %s or %s",
                            engine_name(ENGINE_SEQUENTIAL), engine_name(ENGINE_RFREE));
        return cli_fail(a, "engine", "multispin is a sweep engine (antjam sweep --engine "
                                     "multispin): use %s or %s here",
                        engine_name(ENGINE_SEQUENTIAL), engine_name(ENGINE_RFREE));
    }
    if (engine_from_name(name, strlen(name), kind) != AJ_OK)
        return cli_fail(a, "engine", "the engine must be %s or %s (got '%s')",
                        engine_name(ENGINE_SEQUENTIAL), engine_name(ENGINE_RFREE), name);
    return AJ_OK;
}

const char *scaopt_init_name(sca_init_t init)
{
    return init == SCA_INIT_PBC ? "pbc" : "random";
}

int scaopt_parse(const cli_args_t *a, scaopt_t *o)
{
    return scaopt_parse_ms(a, o, false);
}

int scaopt_parse_ms(const cli_args_t *a, scaopt_t *o, bool multispin_ok)
{
    const char *init = cli_text(a, "init");
    int err;
    sca_params_default(&o->p);
    o->multispin = multispin_ok && strcmp(cli_text(a, "engine"), SCAOPT_MULTISPIN) == 0;
    o->engine = ENGINE_SEQUENTIAL;
    o->L_given = cli_given(a, "L");
    o->L = 0;
    /* Parsed without a maximum here: the range of L is checked with N, where
     * the message can name the real limit. */
    if (o->L_given && (err = cli_u64(a, "L", cli_text(a, "L"), UINT64_MAX, &o->L)))
        return err;
    if ((err = scaopt_run_flags(a, o)) ||
        (!o->multispin && (err = scaopt_engine(a, &o->engine))) ||
        (err = scaopt_window(a, o)))
        return err;
    if (strcmp(init, "random") == 0)
        o->p.init = SCA_INIT_RANDOM;
    else if (strcmp(init, "pbc") == 0)
        o->p.init = SCA_INIT_PBC;
    else
        return cli_fail(a, "init", "%s (got '%s')", aj_strerror(AJ_ERR_INIT), init);
    return AJ_OK;
}

int scaopt_run_flags(const cli_args_t *a, scaopt_t *o)
{
    int err;
    if ((err = cli_prob(a, "Q", cli_text(a, "Q"), &o->p.Q)) ||
        (err = cli_prob(a, "q", cli_text(a, "q"), &o->p.q)) ||
        (err = cli_u64(a, "mcs", cli_text(a, "mcs"), SCAOPT_MCS_MAX, &o->mcs)) ||
        (err = cli_u64(a, "burn", cli_text(a, "burn"), SCAOPT_MCS_MAX, &o->burn)) ||
        (err = cli_seed(a, "seed", &o->p.seed)))
        return err;
    return AJ_OK;
}

int scaopt_window(const cli_args_t *a, const scaopt_t *o)
{
    if (o->mcs == 0) /* every observable is a ratio over the window's MCS */
        return cli_fail(a, "mcs", "the window needs at least 1 MCS (got '%s')",
                        cli_text(a, "mcs"));
    return AJ_OK;
}

uint64_t scaopt_N(const scaopt_n_t *n, uint64_t L)
{
    /* rho <= 1 was checked by the parser: it fits sca_N_of_rho's uint32_t. */
    return n->is_rho ? sca_N_of_rho((uint32_t)n->value, (uint16_t)L) : n->value;
}

uint64_t scaopt_point_seed(uint64_t seed, unsigned N, uint64_t f)
{
    return rng_derive(seed, N, f) >> 1;
}

int scaopt_f_list(const cli_args_t *a, prob_t *f, unsigned max, unsigned *n)
{
    int err = cli_prob_list(a, "f", f, max, n);
    if (!err && *n == 0)
        return cli_fail(a, "f", "the list is empty");
    return err;
}

int scaopt_point(const cli_args_t *a, scaopt_t *o, const scaopt_n_t *n)
{
    const char *nf = n->is_rho ? "rho" : "N";
    uint64_t L, N;
    int err;

    if (o->L_given) {
        L = o->L;
    } else if (o->p.init == SCA_INIT_PBC) {
        if (n->is_rho)
            return cli_fail(a, "init", "pbc without --L needs --N%s (L is then (N + 20) / 2)",
                            cli_given(a, "rho") ? ", not --rho" : "");
        if (n->value > 2u * ANTJAM_MAX_L - 20u)
            return cli_fail(a, nf, "init pbc makes L = (N + 20) / 2, so N must be at most %u "
                                   "(ANTJAM_MAX_L is %u; got '%s')",
                            2u * ANTJAM_MAX_L - 20u, (unsigned)ANTJAM_MAX_L, n->text);
        L = (n->value + 20u) / 2u;
    } else {
        L = SCAOPT_L_DEFAULT;
    }
    if (L < 2u || L > ANTJAM_MAX_L)
        return cli_fail(a, "L", "%s (got '%s'; ANTJAM_MAX_L is %u)", aj_strerror(AJ_ERR_L),
                        cli_text(a, "L"), (unsigned)ANTJAM_MAX_L);

    N = scaopt_N(n, L);
    if (N < 1u || N >= 2u * L) {
        if (n->is_rho)
            return cli_fail(a, nf, "%s (got '%s', which gives N = %llu at L = %llu)",
                            aj_strerror(AJ_ERR_N), n->text, (unsigned long long)N,
                            (unsigned long long)L);
        return cli_fail(a, nf, "%s (got '%s'; L = %llu)", aj_strerror(AJ_ERR_N), n->text,
                        (unsigned long long)L);
    }
    o->p.L = (uint16_t)L;
    o->p.N = (uint16_t)N;

    err = sca_validate(&o->p);
    switch (err) {
    case AJ_OK:
        return AJ_OK;
    case AJ_ERR_PBC_N:
        if (n->is_rho)
            return cli_fail(a, nf, "%s (got '%s', which gives N = %llu)",
                            aj_strerror(err), n->text, (unsigned long long)N);
        return cli_fail(a, nf, "%s (got '%s')", aj_strerror(err), n->text);
    case AJ_ERR_PBC_L:
        return cli_fail(a, "L", "%s (got '%s'; N = %llu needs L = %llu)", aj_strerror(err),
                        cli_text(a, "L"), (unsigned long long)N,
                        (unsigned long long)((N + 20u) / 2u));
    default:
        return cli_fail(a, NULL, "%s", aj_strerror(err));
    }
}

void scaopt_start(engine_t *e, const scaopt_t *o)
{
    uint64_t k;
    if (engine_init(e, o->engine, &o->p) != AJ_OK) {
        /* scaopt_point validated these parameters: this is a harness bug. */
        fprintf(stderr, "antjam: internal error: engine_init refused validated parameters\n");
        port_exit(CLI_EXIT_FAIL);
    }
    for (k = 0; k < o->burn; k++)
        engine_mcs(e);
    sca_reset_counts(engine_sca(e));
}

void scaopt_point_params(const scaopt_t *o, prob_t f, uint16_t L, uint16_t N, sca_params_t *p)
{
    *p = o->p;
    p->f = f;
    p->L = L;
    p->N = N;
    p->seed = scaopt_point_seed(o->p.seed, N, f);
}

const cli_flag_t scaopt_point_flags[] = {
    {"N", "n", NULL, "number of particles, 1 .. 2L-1 (even for --init pbc)"},
    {"rho", "r", NULL, "density N / (2L) instead of --N: N = round(rho * 2L) "
                       "(default " SCAOPT_RHO_DEFAULT " when --N is not given)"},
    {"f", "p", "0", "evaporation probability of the pheromone of a picked empty cell"},
    CLI_FLAGS_END};

int scaopt_single_point(const cli_args_t *a, scaopt_t *o)
{
    scaopt_n_t n;
    int err;
    if ((err = cli_prob(a, "f", cli_text(a, "f"), &o->p.f)))
        return err;
    if (cli_given(a, "N") && cli_given(a, "rho"))
        return cli_fail(a, "rho", "cannot be used with --N (give one of them)");
    n.is_rho = !cli_given(a, "N");
    n.text = n.is_rho ? (cli_given(a, "rho") ? cli_text(a, "rho") : SCAOPT_RHO_DEFAULT)
                      : cli_text(a, "N");
    err = n.is_rho ? cli_fixed(a, "rho", n.text, 9, PARSE_E9, &n.value)
                   : cli_u64(a, "N", n.text, UINT64_MAX, &n.value);
    return err ? err : scaopt_point(a, o, &n);
}
