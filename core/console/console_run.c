/* console_run.c - the console's run driver: start a run of the SCA or the
 * Langevin model, step it from console_poll, stream its stats lines and
 * end line, and end it on stop, Ctrl-C or reset. What differs between the
 * models is one row of the table `models`; the driver never asks which
 * model runs. */
#include "console/console_priv.h"
#include "base/aj_config.h"
#include "base/aj_err.h"
#include "text/statfmt.h"
#include "base/u64.h"

static const char s_running[] ANTJAM_ROM = " running";
static const char s_done[] ANTJAM_ROM = " done";
static const char s_stopped[] ANTJAM_ROM = " stopped";

/* A model's part of a run. o is the checksummed output, or for plot rows
 * the plain one; the driver picks which line or end the format wants. */
typedef int (*start_fn)(console_t *c);
typedef uint64_t (*advance_fn)(console_t *c);
typedef uint64_t (*time_fn)(const console_t *c);
typedef unsigned (*pbc_fn)(const console_t *c);
typedef void (*line_fn)(console_t *c, const aj_out_t *o);
typedef void (*row_fn)(console_t *c, const aj_out_t *o, bool plot);
typedef void (*end_fn)(const console_t *c, const aj_out_t *o);
typedef void (*header_fn)(const aj_out_t *o);
typedef struct {
    /* Check the whole parameter set, then set the run up in c->run:
     * AJ_OK or the reason (an AJ_ERR_ code) it makes no run. */
    start_fn start;
    /* Advance by one poll's worth, never past the next stats line or the
     * end (c->to_line, c->p.mcs): how many MCS (steps) that was. */
    advance_fn advance;
    /* MCS (steps) since the start. */
    time_fn time;
    /* Particles in the PBC now (Langevin: n's whole part), for the jam. */
    pbc_fn pbc_n;
    line_fn text_line;
    row_fn row; /* csv, or plot */
    /* The view line (the Langevin model has no lattice: its text line). */
    line_fn view_line;
    end_fn text_end;
    end_fn csv_end;
    header_fn csv_header;
} model_t;

/* The function f of a row of models (an ANTJAM_ROM table), of type t. */
#define FN(m, f, t) ANTJAM_ROM_READ_FN(t, &(m)->f)

/* ---- the demo's parameters --------------------------------------------------- */

/* The demo runs its own parameters (console.h, CONSOLE_DEMO_*) without
 * setting them: c->p stays the person's, of which the demo takes format
 * (text as view lines) and color. What a run reads of the rest comes
 * through here and sca_start. */
static inline bool demo(const console_t *c)
{
    return c->running == CONSOLE_DEMO;
}

/* MCS (steps) to the next stats line: every. */
static void line_due(console_t *c)
{
    u64_copy(&c->to_line, &c->p.every);
    if (demo(c))
        c->to_line = CONSOLE_DEMO_EVERY;
}

/* ---- the SCA ----------------------------------------------------------------- */

/* The parameters', or the demo's: every one at its default but L, N and
 * seed. */
static int sca_start(console_t *c)
{
    const console_params_t *p = &c->p;
    engine_kind_t kind = ENGINE_SEQUENTIAL;
    sca_params_t s;
    int err;
    if (demo(c)) {
        sca_params_default(&s);
        s.L = CONSOLE_DEMO_L;
        s.N = CONSOLE_DEMO_N;
        s.seed = CONSOLE_DEMO_SEED;
    } else {
        s.L = p->L;
        s.N = p->N;
        s.Q = p->Q;
        s.q = p->q;
        s.f = p->f;
        u64_copy(&s.seed, &p->seed);
        s.init = (sca_init_t)p->init;
        kind = (engine_kind_t)p->engine;
    }
    if (!(err = engine_init(&c->run.sca.e, kind, &s)))
        report_start(&c->run.sca.rep, engine_sca(&c->run.sca.e));
    return err;
}

/* One MCS: a stats line or the end is at least one MCS away. */
static uint64_t sca_advance(console_t *c)
{
    engine_mcs(&c->run.sca.e);
    return 1;
}

static uint64_t sca_time(const console_t *c)
{
    return engine_sca_const(&c->run.sca.e)->t;
}

static unsigned sca_pbc_n(const console_t *c)
{
    return engine_sca_const(&c->run.sca.e)->n_now;
}

static void sca_text_line(console_t *c, const aj_out_t *o)
{
    report_line(&c->run.sca.rep, engine_sca(&c->run.sca.e), o);
}

static void sca_view_line(console_t *c, const aj_out_t *o)
{
    statfmt_sca_view(&c->run.sca.rep, engine_sca(&c->run.sca.e), o, CONSOLE_VIEW_COLS,
                     c->p.color != 0);
}

static void sca_row(console_t *c, const aj_out_t *o, bool plot)
{
    statfmt_sca_line(&c->run.sca.rep, engine_sca(&c->run.sca.e), o, plot);
}

static void sca_text_end(const console_t *c, const aj_out_t *o)
{
    report_summary(engine_sca_const(&c->run.sca.e), o);
}

static void sca_csv_end(const console_t *c, const aj_out_t *o)
{
    statfmt_sca_end(engine_sca_const(&c->run.sca.e), o);
}

/* ---- the Langevin model ------------------------------------------------------ */

#if HAVE_LANGEVIN
static int langevin_start(console_t *c)
{
    const console_params_t *p = &c->p;
    langevin_params_t g;
    int err;
    langevin_params_default(&g);
    g.model.L = p->L;
    g.model.N = FX_INT(p->N);
    g.model.Q = p->Q;
    g.model.q = p->q;
    g.model.f = p->f;
    g.gamma = fx_from_e9(p->gamma_e9);
    g.dt = fx_from_e9(p->dt_e9);
    u64_copy(&g.seed, &p->seed);
    if (!(err = langevin_init(&c->run.lgv.s, &g)))
        langevin_report_start(&c->run.lgv.rep, &c->run.lgv.s);
    return err;
}

/* Up to CONSOLE_LANGEVIN_STEPS steps, so that stop is seen between them. */
static uint64_t langevin_advance(console_t *c)
{
    unsigned k = CONSOLE_LANGEVIN_STEPS;
    uint64_t left = c->p.mcs - c->run.lgv.s.t;
    if (c->to_line < k)
        k = (unsigned)c->to_line;
    if (c->p.mcs && left < k)
        k = (unsigned)left;
    langevin_run(&c->run.lgv.s, k);
    return k;
}

static uint64_t langevin_time(const console_t *c)
{
    return c->run.lgv.s.t;
}

static unsigned langevin_pbc_n(const console_t *c)
{
    return (unsigned)(c->run.lgv.s.n >> FX_FRAC); /* n >= 0 */
}

static void langevin_text_line(console_t *c, const aj_out_t *o)
{
    langevin_report_line(&c->run.lgv.rep, &c->run.lgv.s, o);
}

static void langevin_row(console_t *c, const aj_out_t *o, bool plot)
{
    statfmt_langevin_line(&c->run.lgv.rep, &c->run.lgv.s, o, plot);
}

static void langevin_text_end(const console_t *c, const aj_out_t *o)
{
    langevin_report_summary(&c->run.lgv.s, o);
}

static void langevin_csv_end(const console_t *c, const aj_out_t *o)
{
    statfmt_langevin_end(&c->run.lgv.s, o);
}
#endif

/* Indexed by console_params_t.model. */
static const model_t models[] ANTJAM_ROM = {
    {sca_start, sca_advance, sca_time, sca_pbc_n, sca_text_line, sca_row, sca_view_line,
     sca_text_end, sca_csv_end, statfmt_sca_header},
#if HAVE_LANGEVIN
    {langevin_start, langevin_advance, langevin_time, langevin_pbc_n, langevin_text_line, langevin_row, langevin_text_line,
     langevin_text_end, langevin_csv_end, statfmt_langevin_header},
#endif
};

/* The running model: the demo's is the SCA. Built with the SCA alone, `set
 * model` takes nothing else and the index is a constant, so the compiler
 * calls the SCA's functions directly. */
static const model_t *model(const console_t *c)
{
#if HAVE_LANGEVIN
    return &models[demo(c) ? CONSOLE_MODEL_SCA : c->p.model];
#else
    (void)c;
    return &models[0];
#endif
}

/* ---- the driver -------------------------------------------------------------- */

uint64_t console_run_t(const console_t *c)
{
    return FN(model(c), time, time_fn)(c);
}

void console_run(console_t *c, bool demo_run)
{
    const model_t *m;
    int err;
    c->running = (uint8_t)(CONSOLE_RUN + demo_run); /* CONSOLE_DEMO: the demo */
    m = model(c);
    if ((err = FN(m, start, start_fn)(c))) {
        c->running = CONSOLE_IDLE;
        console_error(c, CONSOLE_ERR_RUN, err);
        return;
    }
    c->jam = false;
    line_due(c);
    console_ok(c, s_running);
    if (c->p.format == CONSOLE_FORMAT_CSV)
        FN(m, csv_header, header_fn)(&c->cks.out);
}

/* The end line of the run so far (none in plot format; the text one in
 * view format); then idle. */
void console_finish(console_t *c)
{
    const model_t *m = model(c);
    console_fresh_line(c);
    if (c->p.format == CONSOLE_FORMAT_CSV)
        FN(m, csv_end, end_fn)(c, &c->cks.out);
    else if (c->p.format != CONSOLE_FORMAT_PLOT)
        FN(m, text_end, end_fn)(c, &c->cks.out);
    c->running = CONSOLE_IDLE;
    c->jam = false;
}

/* The demo's text format is view lines. */
static void stats_line(console_t *c, const model_t *m)
{
    switch (c->p.format) {
    case CONSOLE_FORMAT_CSV: FN(m, row, row_fn)(c, &c->cks.out, false); break;
    case CONSOLE_FORMAT_PLOT: FN(m, row, row_fn)(c, &c->o, true); break;
    case CONSOLE_FORMAT_TEXT:
        if (!demo(c)) {
            FN(m, text_line, line_fn)(c, &c->cks.out);
            break;
        }
        /* fall through */
    default: FN(m, view_line, line_fn)(c, &c->cks.out); break;
    }
}

/* console_jam's rule, at the end of each poll's MCS (steps). */
static void update_jam(console_t *c, const model_t *m)
{
    unsigned n = FN(m, pbc_n, pbc_fn)(c), N = demo(c) ? CONSOLE_DEMO_N : c->p.N;
    if (4u * n >= 3u * N)
        c->jam = true;
    else if (3u * n < N)
        c->jam = false;
}

bool console_poll(console_t *c)
{
    const model_t *m;
    uint64_t k, t;
    bool end;
    if (!c->running)
        return false;
    m = model(c);
    k = FN(m, advance, advance_fn)(c);
    t = FN(m, time, time_fn)(c);
    update_jam(c, m);
    c->to_line -= k;
    end = !demo(c) && c->p.mcs && t >= c->p.mcs;
    if (c->to_line && !end)
        return true;
    /* Output breaks into a half-typed command: that goes on a line of its
     * own and is shown again afterwards. */
    console_fresh_line(c);
    if (c->to_line == 0) {
        stats_line(c, m);
        line_due(c);
    }
    if (!end) {
        console_retype(c);
        return true;
    }
    console_finish(c);
    console_ok(c, s_done);
    console_prompt(c);
    return false;
}

void console_stop(console_t *c)
{
    if (c->running) {
        console_finish(c);
        console_ok(c, s_stopped);
    } else {
        console_ok(c, 0);
    }
}
