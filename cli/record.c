/* record.c - the columns of a run's record, printed as CSV or JSON. */
#include <stdbool.h>
#include "text/parse.h"
#include "record.h"
#include "text/report.h"
#include "scaopt.h"

#define DECIMALS 9u

typedef enum {
    COL_L, COL_N, COL_RHO, COL_F, COL_Q, COL_QL, COL_MCS, COL_BURN, COL_SEED, COL_INIT,
    COL_ENGINE,
    COL_J, COL_V, COL_S, COL_N_BAR, COL_T_LEAVING, COL_FLUX, COL_MOVES, COL_LEAVING,
    COL_CLUSTER_SUM, COL_SIZE_SUM, COL_N_SUM, COL_S_SUM, COL_UPDATES
} col_t;

static const struct {
    const char *name;
    col_t col;
    bool csv; /* in the CSV too, not only in the JSON */
} cols[] = {
    {"L", COL_L, true},
    {"N", COL_N, true},
    {"rho", COL_RHO, true},
    {"f", COL_F, true},
    {"Q", COL_Q, true},
    {"q", COL_QL, true},
    {"mcs", COL_MCS, true},
    {"burn", COL_BURN, true},
    {"seed", COL_SEED, true},
    {"init", COL_INIT, true},
    {"engine", COL_ENGINE, true},
    {"J", COL_J, true},
    {"v", COL_V, true},
    {"S", COL_S, true},
    {"n_bar", COL_N_BAR, true},
    {"T_leaving", COL_T_LEAVING, true},
    {"flux_events", COL_FLUX, true},
    {"moves", COL_MOVES, true},
    {"leaving_events", COL_LEAVING, true},
    {"cluster_sum", COL_CLUSTER_SUM, false},
    {"size_sum", COL_SIZE_SUM, false},
    {"n_sum", COL_N_SUM, false},
    {"s_sum", COL_S_SUM, false},
    {"updates", COL_UPDATES, false},
};
#define NCOLS (sizeof cols / sizeof cols[0])

static void ratio(const aj_out_t *o, const aj_ratio_t *r, bool json)
{
    if (r->den)
        fmt_ratio_trim(o, r->num, r->den, DECIMALS);
    else if (json)
        fmt_str(o, "null"); /* CSV leaves the field empty */
}

void record_e9(const aj_out_t *o, uint64_t v)
{
    fmt_ratio_trim(o, v, PARSE_E9, DECIMALS);
}

void record_prob(const aj_out_t *o, prob_t p)
{
    record_e9(o, parse_prob_e9(p));
}

void record_key(const aj_out_t *o, const char *sep, const char *name)
{
    fmt_str(o, sep);
    fmt_char(o, '"');
    fmt_str(o, name);
    fmt_str(o, "\":");
}

/* A word, quoted in JSON. */
static void word(const aj_out_t *o, const char *w, bool json)
{
    if (json)
        fmt_char(o, '"');
    fmt_str(o, w);
    if (json)
        fmt_char(o, '"');
}

/* What one record is of. */
typedef struct {
    const sca_params_t *p;
    engine_kind_t eng;
    uint64_t burn;
    const sca_counts_t *c;
    const char *engine_text; /* the engine column instead of engine_name(eng), or NULL */
    bool no_leaving;      /* T_leaving and leaving_events were not measured: empty */
} run_t;

static void value(const aj_out_t *o, col_t col, const run_t *run, bool json)
{
    const sca_params_t *p = run->p;
    const sca_counts_t *c = run->c;
    aj_ratio_t r;
    switch (col) {
    case COL_L: fmt_u64(o, p->L); break;
    case COL_N: fmt_u64(o, p->N); break;
    case COL_RHO: fmt_ratio_trim(o, p->N, 2u * (uint64_t)p->L, DECIMALS); break;
    case COL_F: record_prob(o, p->f); break;
    case COL_Q: record_prob(o, p->Q); break;
    case COL_QL: record_prob(o, p->q); break;
    case COL_MCS: fmt_u64(o, c->mcs); break;
    case COL_BURN: fmt_u64(o, run->burn); break;
    case COL_SEED: fmt_u64(o, p->seed); break;
    case COL_INIT: word(o, scaopt_init_name(p->init), json); break;
    case COL_ENGINE: word(o, run->engine_text ? run->engine_text : engine_name(run->eng), json); break;
    case COL_J: sca_J(c, &r); ratio(o, &r, json); break;
    case COL_V: sca_v(c, p->N, &r); ratio(o, &r, json); break;
    case COL_S: sca_S(c, &r); ratio(o, &r, json); break;
    case COL_N_BAR: sca_n_bar(c, &r); ratio(o, &r, json); break;
    case COL_T_LEAVING:
        sca_T_leaving(c, &r);
        if (run->no_leaving)
            r.den = 0;
        ratio(o, &r, json);
        break;
    case COL_FLUX: fmt_u64(o, c->flux_events); break;
    case COL_MOVES: fmt_u64(o, c->moves); break;
    case COL_LEAVING:
        if (!run->no_leaving)
            fmt_u64(o, c->leaving_events);
        else if (json)
            fmt_str(o, "null");
        break;
    case COL_CLUSTER_SUM: fmt_u64(o, c->cluster_sum); break;
    case COL_SIZE_SUM: fmt_u64(o, c->size_sum); break;
    case COL_N_SUM: fmt_u64(o, c->n_sum); break;
    case COL_S_SUM: fmt_u64(o, c->s_sum); break;
    case COL_UPDATES: fmt_u64(o, c->mcs * 2u * p->L); break;
    }
}

void record_csv_names(const aj_out_t *o)
{
    unsigned i;
    const char *sep = "";
    for (i = 0; i < NCOLS; i++)
        if (cols[i].csv) {
            fmt_str(o, sep);
            fmt_str(o, cols[i].name);
            sep = ",";
        }
}

void record_csv_header(const aj_out_t *o)
{
    record_csv_names(o);
    fmt_char(o, '\n');
}

static void csv_values(const aj_out_t *o, const run_t *r)
{
    unsigned i;
    const char *sep = "";
    for (i = 0; i < NCOLS; i++)
        if (cols[i].csv) {
            fmt_str(o, sep);
            value(o, cols[i].col, r, false);
            sep = ",";
        }
}

void record_csv_values(const aj_out_t *o, const sca_params_t *p, engine_kind_t eng, bool ms,
                    uint64_t burn, const sca_counts_t *c)
{
    run_t run = {p, eng, burn, c, ms ? "multispin" : NULL, ms};
    csv_values(o, &run);
}

void record_csv_row_ms(const aj_out_t *o, const sca_params_t *p, uint64_t burn,
                    const sca_counts_t *c)
{
    record_csv_values(o, p, ENGINE_SEQUENTIAL, true, burn, c);
    fmt_char(o, '\n');
}

void record_csv_row(const aj_out_t *o, const sca_params_t *p, engine_kind_t eng, uint64_t burn,
                 const sca_counts_t *c)
{
    record_csv_values(o, p, eng, false, burn, c);
    fmt_char(o, '\n');
}

void record_json_open(const aj_out_t *o, const sca_params_t *p, engine_kind_t eng, uint64_t burn,
                      const sca_counts_t *c)
{
    run_t run = {p, eng, burn, c, NULL, false};
    unsigned i;
    fmt_char(o, '{');
    for (i = 0; i < NCOLS; i++) {
        record_key(o, i ? "," : "", cols[i].name);
        value(o, cols[i].col, &run, true);
    }
}

void record_json(const aj_out_t *o, const sca_params_t *p, engine_kind_t eng, uint64_t burn,
              const sca_counts_t *c)
{
    record_json_open(o, p, eng, burn, c);
    fmt_str(o, "}\n");
}

void record_json_line(const aj_out_t *o, uint64_t t, unsigned N, const sca_counts_t *d)
{
    aj_ratio_t r;
    record_key(o, "{", "t");
    fmt_u64(o, t);
    /* The decimals of report_line: 4 for J and v, 2 for S, 1 for n. */
    sca_J(d, &r);
    record_key(o, ",", "J");
    fmt_ratio(o, r.num, r.den, 4);
    sca_v(d, N, &r);
    record_key(o, ",", "v");
    fmt_ratio(o, r.num, r.den, 4);
    sca_S(d, &r);
    record_key(o, ",", "S");
    fmt_ratio(o, r.num, r.den, 2);
    sca_n_bar(d, &r);
    record_key(o, ",", "n");
    fmt_ratio(o, r.num, r.den, 1);
    fmt_str(o, "}\n");
}

