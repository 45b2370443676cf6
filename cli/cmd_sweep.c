/* cmd_sweep.c - antjam sweep: the SCA, or the reduced model's Langevin run
 * or exact stationary answer, over a grid of (f, N), one CSV row per point,
 * each point seeded on its own so a row never depends on the others. The
 * flags and the grid are sweep_parse's (cli/sweep/sweep_parse.c); here, which
 * items run (--shard, --resume) and where their rows go. */
#include <stdbool.h>
#include <stdio.h>
#include <string.h>
#include "base/aj_err.h"
#include "cli.h"
#include "cmds.h"
#include "sweep/jobs.h"
#include "sweep/shard.h"
#include "sweep/sweep.h"

/* What runs: the sweep's items (points, or multispin words), or the shard's. */
typedef struct {
    sweep_t *w;
    unsigned items;     /* the whole sweep's */
    shard_t sh;         /* 0/1 without --shard */
    unsigned skip;      /* the shard's items already done (--resume) */
} plan_t;

/* The sweep's item of the j-th item this run prints. */
static unsigned plan_item(const plan_t *pl, unsigned j)
{
    return pl->sh.k + (pl->skip + j) * pl->sh.m;
}

/* The items of the shard. */
static unsigned plan_count(const plan_t *pl)
{
    return pl->items > pl->sh.k ? (pl->items - pl->sh.k - 1u) / pl->sh.m + 1u : 0u;
}

static void plan_run(void *ctx, unsigned j, const aj_out_t *out)
{
    const plan_t *pl = ctx;
    sweep_run_item(pl->w, plan_item(pl, j), out);
}

static unsigned plan_rows(void *ctx, unsigned j)
{
    const plan_t *pl = ctx;
    return sweep_item_rows(pl->w, plan_item(pl, j));
}

static bool plan_row_ok(void *ctx, unsigned j, unsigned r, const char *line, size_t len,
                        char *why, size_t size)
{
    const plan_t *pl = ctx;
    return sweep_row_ok(pl->w, plan_item(pl, j), r, line, len, why, size);
}

/* The CSV header, and before it the tag of a shard, into head. */
static int plan_head(const cli_args_t *a, const plan_t *pl, char *head, size_t size)
{
    static char key[SWEEP_KEY_MAX];
    fmt_buf_t b;
    aj_out_t o;
    size_t n = 0;
    unsigned per = sweep_item_rows(pl->w, 0), rows = 0, i;
    if (cli_given(a, "shard")) {
        for (i = 0; i < pl->items; i++)
            rows += sweep_item_rows(pl->w, i);
        if (sweep_key(pl->w, key, sizeof key) ||
            shard_tag(head, size, &pl->sh, pl->items, per, rows, key))
            return cli_fail(a, "shard", "the flags are too long for a shard's tag line");
        n = strlen(head);
    }
    fmt_buf_init(&b, &o, head + n, (unsigned)(size - n));
    sweep_header(pl->w, &o);
    return AJ_OK;
}

/* --shard and --resume into the plan; the head printed unless the resumed
 * file has it. */
static int plan_start(const cli_args_t *a, plan_t *pl)
{
    static char head[SWEEP_KEY_MAX + SHARD_TAG_EXTRA + SHARD_ROW_MAX];
    char msg[160];
    shard_run_t run;
    bool fresh = true;
    int err;
    pl->sh.k = 0;
    pl->sh.m = 1;
    pl->skip = 0;
    if (cli_given(a, "shard") && shard_parse(cli_text(a, "shard"), &pl->sh, msg, sizeof msg))
        return cli_fail(a, "shard", "%s", msg);
    if ((err = plan_head(a, pl, head, sizeof head)))
        return err;
    if (cli_given(a, "resume")) {
        unsigned done;
        run.head = head;
        run.items = plan_count(pl);
        run.rows = plan_rows;
        run.row_ok = plan_row_ok;
        run.ctx = pl;
        if (shard_resume(cli_text(a, "resume"), &run, &done, &fresh))
            return CLI_EXIT_FAIL;
        pl->skip = done;
    }
    if (fresh)
        fputs(head, stdout);
    return AJ_OK;
}

/* antjam sweep, or with lifetimes_cmd antjam lifetimes. */
static int sweep_command(const cli_cmd_t *cmd, int argc, char **argv)
{
    static sweep_t w;
    static plan_t pl;
    cli_args_t a;
    FILE *hist = NULL;
    unsigned n;
    int err = sweep_parse(&a, cmd, argc, argv, &w);
    if (err)
        return err == CLI_HELP ? CLI_OK : err;
    /* --hist (lifetimes) before anything is written: a path it cannot
     * write is bad input */
    if (w.model == MODEL_LIFETIMES && (err = lifetimes_hist(&a, &hist)))
        return err;
    pl.w = &w;
    pl.items = sweep_items(&w);
    if ((err = plan_start(&a, &pl))) {
        if (hist)
            fclose(hist);
        return err;
    }
    /* Fewer multispin words than processes: the spare processes share each
     * word's replicas (the bytes do not change). */
    n = plan_count(&pl) - pl.skip;
    if (w.model == MODEL_LIFETIMES)
        return lifetimes_main(&w, n, plan_item(&pl, 0), pl.sh.m, hist);
    if (w.o.multispin && n && n < w.jobs)
        w.eb.workers = w.jobs / n;
    return jobs_run_rows(n, w.jobs, plan_run, &pl, plan_rows);
}

int cmd_sweep(int argc, char **argv)
{
    return sweep_command(&sweep_cmd, argc, argv);
}

int cmd_lifetimes(int argc, char **argv)
{
    return sweep_command(&lifetimes_cmd, argc, argv);
}
