/* redopt.c - the reduced model's common flags, parsed and validated. */
#include <stdio.h>
#include "base/aj_err.h"
#include "text/parse.h"
#include "record.h"
#include "redopt.h"
#include "scaopt.h"

typedef char redopt_l_max_text[REDUCED_L_MAX == 32767u ? 1 : -1];

const cli_flag_t redopt_model_flags[] = {
    REDOPT_FLAG_L,
    {"f", "p", "0", "evaporation probability: c = q + (Q - q)(1 - f)^3, v = Q if f = 0 else q"},
    /* The cellular automaton's Q and q, which c(f) and v are made of. */
    SCAOPT_FLAG_Q,
    SCAOPT_FLAG_q,
    CLI_FLAGS_END};

const cli_flag_t redopt_n_flag[] = {
    {"N", "n", NULL, "number of particles, 1 <= N < 2L, need not be whole (required)"},
    CLI_FLAGS_END};

const cli_flag_t redopt_gamma_flag[] = {
    {"Gamma", "g", "0.245", "noise strength, 0.001 .. 1000: <xi(t) xi(s)> = 2 Gamma delta(t-s)"},
    CLI_FLAGS_END};

const cli_flag_t redopt_sweep_flags[] = {
    {"Gamma", "g", "0.245", "langevin, stationary: noise strength, 0.001 .. 1000"},
    {"dt", "t", "1", "langevin: time step, above 0 and at most 100"},
    {"steps", "n", "1e8", "langevin: steps of each run"},
    CLI_FLAGS_END};

/* --L, --f (with_f), --Q, --q, then --L's range and --Gamma. */
static int parse(const cli_args_t *a, redopt_t *o, bool with_f)
{
    uint64_t L;
    int err;
    reduced_params_default(&o->p);
    o->p.N = FX_ONE;
    o->N_e9 = PARSE_E9;
    o->gamma_e9 = 0;
    o->gamma = 0;
    if ((err = cli_u64(a, "L", cli_text(a, "L"), UINT64_MAX, &L)) ||
        (with_f && (err = cli_prob(a, "f", cli_text(a, "f"), &o->p.f))) ||
        (err = cli_prob(a, "Q", cli_text(a, "Q"), &o->p.Q)) ||
        (err = cli_prob(a, "q", cli_text(a, "q"), &o->p.q)))
        return err;
    if (L < 1u || L > REDUCED_L_MAX)
        return cli_fail(a, "L", "%s (got '%s')", aj_strerror(AJ_ERR_RED_L), cli_text(a, "L"));
    o->p.L = (uint32_t)L;
    if (cli_has(a, "Gamma")) {
        if ((err = redopt_gamma(a, &o->gamma_e9)))
            return err;
        o->gamma = fx_from_e9(o->gamma_e9);
    }
    return AJ_OK;
}

int redopt_parse(const cli_args_t *a, redopt_t *o)
{
    return parse(a, o, true);
}

int redopt_parse_no_f(const cli_args_t *a, redopt_t *o)
{
    return parse(a, o, false);
}

int redopt_gamma(const cli_args_t *a, uint64_t *e9)
{
    int err = cli_fixed(a, "Gamma", cli_text(a, "Gamma"), 9, 1000u * (uint64_t)PARSE_E9, e9);
    if (err)
        return err;
    if (*e9 < PARSE_E9 / 1000u)
        return cli_fail(a, "Gamma", "%s (got '%s')", aj_strerror(AJ_ERR_GAMMA),
                        cli_text(a, "Gamma"));
    return AJ_OK;
}

int redopt_run(const cli_args_t *a, uint64_t *dt_e9, uint64_t *steps)
{
    int err;
    if ((err = cli_fixed(a, "dt", cli_text(a, "dt"), 9, 100u * (uint64_t)PARSE_E9, dt_e9)) ||
        (err = cli_u64(a, "steps", cli_text(a, "steps"), REDOPT_STEPS_MAX, steps)))
        return err;
    if (*dt_e9 == 0)
        return cli_fail(a, "dt", "%s (got '%s')", aj_strerror(AJ_ERR_DT), cli_text(a, "dt"));
    if (*steps == 0)
        return cli_fail(a, "steps", "n_bar needs at least 1 step (got '%s')",
                        cli_text(a, "steps"));
    return AJ_OK;
}

int redopt_n(const cli_args_t *a, const char *name, const char *text, uint64_t *e9)
{
    /* Anything above 2 * REDUCED_L_MAX is refused with the L-dependent message. */
    int err = parse_fixed(text, 9, UINT64_MAX, false, e9);
    if (err == AJ_ERR_RANGE)
        return cli_fail(a, name, "%s (got '%s')", aj_strerror(AJ_ERR_RED_N), text);
    return err ? cli_fixed(a, name, text, 9, UINT64_MAX, e9) : AJ_OK;
}

int redopt_model(const cli_args_t *a, redopt_t *o, uint64_t N_e9, const char *text,
                 reduced_model_t *m)
{
    int err;
    if (N_e9 < PARSE_E9 || N_e9 >= 2u * (uint64_t)o->p.L * PARSE_E9)
        return cli_fail(a, "N", "%s (got '%s'; L = %u)", aj_strerror(AJ_ERR_RED_N), text,
                        (unsigned)o->p.L);
    o->N_e9 = N_e9;
    o->p.N = fx_from_e9(N_e9);
    err = reduced_init(m, &o->p);
    if (err)
        return cli_fail(a, err == AJ_ERR_RED_N ? "N" : NULL, "%s (got '%s')", aj_strerror(err),
                        text);
    return AJ_OK;
}

int redopt_one(const cli_args_t *a, redopt_t *o, reduced_model_t *m)
{
    uint64_t N_e9;
    int err;
    if (!cli_given(a, "N"))
        return cli_fail(a, "N", "required (the number of particles)");
    if ((err = redopt_parse(a, o)) || (err = redopt_n(a, "N", cli_text(a, "N"), &N_e9)))
        return err;
    return redopt_model(a, o, N_e9, cli_text(a, "N"), m);
}

void redopt_json_inputs(const aj_out_t *o, const redopt_t *r, bool with_N)
{
    record_key(o, "", "L");
    fmt_u64(o, r->p.L);
    if (with_N) {
        record_key(o, ",", "N");
        record_e9(o, r->N_e9);
    }
    record_key(o, ",", "f");
    record_prob(o, r->p.f);
    record_key(o, ",", "Q");
    record_prob(o, r->p.Q);
    record_key(o, ",", "q");
    record_prob(o, r->p.q);
    if (r->gamma_e9) {
        record_key(o, ",", "Gamma");
        record_e9(o, r->gamma_e9);
    }
}
