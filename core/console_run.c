/* console_run.c - the console's run driver: start a run of the SCA or the
 * Langevin model, step it from console_poll, stream its stats lines and
 * end line, and end it on stop, Ctrl-C or reset. */
#include "console_priv.h"
#include "aj_config.h"
#include "aj_err.h"
#include "statfmt.h"

static const char s_running[] AJ_ROM = " running";
static const char s_done[] AJ_ROM = " done";
static const char s_stopped[] AJ_ROM = " stopped";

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

uint64_t con_run_t(const con_t *c)
{
    return sca_model(c) ? eng_sca_const(&c->run.sca.e)->t : lgv_time(c);
}

void con_run(con_t *c)
{
    int err = sca_model(c) ? sca_start(c) : lgv_start(c);
    if (err) {
        con_error(c, E_RUN, err);
        return;
    }
    c->running = true;
    c->to_line = c->p.every;
    con_ok(c, s_running);
    if (c->p.format == CON_FORMAT_CSV) {
        if (sca_model(c))
            sca_header(c);
        else
            lgv_header(c);
    }
}

/* The end line of the run so far (none in plot format); then idle. */
void con_finish(con_t *c)
{
    con_fresh_line(c);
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
    t = con_run_t(c);
    c->to_line -= k;
    end = c->p.mcs && t >= c->p.mcs;
    if (c->to_line && !end)
        return true;
    /* Output breaks into a half-typed command: that goes on a line of its
     * own and is shown again afterwards. */
    con_fresh_line(c);
    if (c->to_line == 0) {
        if (sca_model(c))
            sca_line(c);
        else
            lgv_line(c);
        c->to_line = c->p.every;
    }
    if (!end) {
        con_retype(c);
        return true;
    }
    con_finish(c);
    con_ok(c, s_done);
    con_prompt(c);
    return false;
}

void con_stop(con_t *c)
{
    if (c->running) {
        con_finish(c);
        con_ok(c, s_stopped);
    } else {
        con_ok(c, 0);
    }
}
