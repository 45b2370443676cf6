/* test_exact_chain.c - every engine runs the Markov chain of docs/model.md
 * section 1, checked exactly on lattices small enough to enumerate (host only:
 * doubles, libm, and some 10^7 updates).
 *
 * On L = 2, 3 and 4 a state is each cell's occupancy, its particle's
 * direction and its pheromone: 6 values per cell. On L <= 3 every particle
 * is in the one run of columns, so L = 4 is where a cluster can split and a
 * leaving event can happen. The
 * one-update transition law is built here straight from docs/model.md (pick a
 * cell with chance 1/(2L); the first free candidate in the priority order;
 * move with chance Q or q by the target's pheromone, deposit, turn at the
 * ends, count flux and leaving events; then evaporation at the picked cell if
 * it is empty), with the probabilities the engines use (prob_t / 2^31), and
 * the exact law of the state after k updates is propagated from the start:
 * the `random` initial condition's law (N distinct cells uniformly, each
 * direction with chance 1/2, no pheromone) or a fixed state written into the
 * engine's lattice.
 *
 * Each engine (sequential, naive reference, rejection-free) then runs many
 * independent times (one seed per run) for k updates, some through whole
 * MCS first (the snapshots must not change the state, and a rejection-free
 * skip must stop at every MCS boundary), some in pieces. The histogram of the
 * final states is compared with the exact law by Pearson's chi-square: cells
 * expecting fewer than 5 runs are pooled into one (with the smallest of the
 * others until it expects 5), and the test fails when the upper-tail p-value
 * of X^2 with (bins - 1) degrees of freedom is below 1e-6: X^2 above about
 * df + 4.75 sqrt(2 df) + 15 (182 for df = 100, 1227 for df = 1000). A state
 * the chain cannot reach fails at once. The mean counts of moves, flux
 * events and leaving events, and of n(t) and S(t) summed over the snapshots,
 * must lie within 5 standard errors (from the runs' spread) of their exact
 * expectations.
 * The seeds are fixed, so a pass is reproducible.
 */
#include <math.h>
#include <stdlib.h>
#include "aj_err.h"
#include "exact_chain.h"
#include "sample.h"
#include "ref_engine.h"
#include "rfree.h"
#include "sca.h"
#include "unit.h"

#define P_095 ((prob_t)2040109466u) /* round(0.95 * 2^31) */
#define P_025 ((prob_t)536870912u)  /* 0.25 */
#define P_030 ((prob_t)644245094u)  /* round(0.3 * 2^31) */
#define ONE RNG_PROB_ONE
#define HALF RNG_PROB_HALF

#define POOL (1u << 19)  /* the final laws of all configurations, kept */
#define MIN_EXPECTED 5.0 /* chi-square cells expecting fewer runs are pooled */
#define P_MIN 1e-6       /* the chi-square test fails below this p-value */
#define SIGMAS 5.0       /* mean counts: within this many standard errors */

/* ---- The configurations ---- */

/* How the k updates are made. */
typedef enum {
    BY_UPDATES, /* k single updates (rf_updates(rf, k) in one call) */
    BY_MCS,     /* k / 2L whole MCS with their snapshots, then the rest */
    BY_PIECES   /* rejection-free: rf_updates in pieces of 1, 2, 3, ... */
} path_t;

typedef struct {
    uint16_t L, N;
    prob_t Q, q, f;
    const char *start; /* a fixed state (ch_from_text), or 0 for `random` */
    unsigned k;        /* updates */
    unsigned runs;     /* per engine and path */
} chain_cfg_t;

static const chain_cfg_t cfgs[] = {
    /* The initial condition alone. */
    {3, 3, P_095, P_025, P_030, 0, 0, 40000},
    /* L = 2: one particle, half full, N = 2L - 1; k across MCS boundaries. */
    {2, 1, P_095, P_025, P_030, 0, 9, 60000},
    {2, 2, P_095, P_025, P_030, 0, 5, 100000},
    {2, 2, P_095, P_025, 0, 0, 6, 100000},
    {2, 3, P_095, P_025, ONE, 0, 9, 100000},
    /* L = 3, the three f, from `random`. */
    {3, 2, P_095, P_025, P_030, 0, 7, 150000},
    {3, 3, P_095, P_025, 0, 0, 13, 150000},
    {3, 3, P_095, P_025, ONE, 0, 8, 150000},
    {3, 5, P_095, P_025, P_030, 0, 7, 150000},
    /* Fixed states with pheromone: all three classes present at once. */
    {3, 4, P_095, P_025, P_030, "r.L" "*lR", 3, 100000},
    {3, 3, P_095, P_025, P_030, "*R*" "l.L", 14, 150000},
    {2, 2, P_095, P_025, ONE, "R*" "*l", 5, 100000},
    /* Corners: moves only onto pheromone (q = 0), only off it (Q = 0),
     * every move certain, Q = q, and a frozen lattice (q = 0, f = 1). */
    {3, 3, ONE, 0, HALF, "r*L" ".l*", 8, 100000},
    {3, 3, 0, ONE, P_030, "R.*" "l*r", 8, 100000},
    {3, 3, ONE, ONE, HALF, 0, 7, 100000},
    {3, 2, P_025, P_025, P_030, "*r." "L.*", 9, 100000},
    {2, 2, ONE, 0, ONE, 0, 6, 20000},
    /* L = 4: clusters split, so leaving events happen. */
    {4, 2, P_095, P_025, P_030, 0, 9, 100000},
    {4, 3, P_095, P_025, ONE, 0, 10, 100000},
    {4, 3, P_095, P_025, P_030, "R.r*" "L..*", 6, 100000},
};
#define N_CFGS (sizeof cfgs / sizeof cfgs[0])

/* ---- The engines ---- */

/* ENG_RF: by events alone (RF_EVENTS_ONLY); ENG_RF_FLIP: switching between
 * events and sweeping at every MCS boundary; ENG_RF_AUTO: the default policy,
 * as antjam runs it. */
typedef enum { ENG_SEQ = 0, ENG_REF = 1, ENG_RF = 2, ENG_RF_FLIP = 3, ENG_RF_AUTO = 4 } which_t;

static sca_t seq;
static ref_t ref;
static rf_t rf;

/* What one run leaves. */
typedef struct {
    uint32_t state;
    sca_counts_t c;
} result_t;

static void params_of(const chain_cfg_t *g, uint64_t seed, sca_params_t *p)
{
    sca_params_default(p);
    p->L = g->L;
    p->N = g->N;
    p->Q = g->Q;
    p->q = g->q;
    p->f = g->f;
    p->seed = seed;
    p->init = SCA_INIT_RANDOM;
}

/* Write t into a packed lattice. */
static void to_lattice(lat_t *lat, const ch_state_t *t)
{
    int c;
    lat_clear(lat, (uint16_t)t->L);
    for (c = 0; c < t->cells; c++) {
        int y = c / t->L, x = c % t->L;
        if (t->occ[c])
            lat_set(lat, LAT_OCC, y, x);
        if (t->right[c])
            lat_set(lat, LAT_DIR, y, x);
        if (t->phe[c])
            lat_set(lat, LAT_PHE, y, x);
    }
}

static uint32_t from_lattice(const lat_t *lat, int L)
{
    ch_state_t t;
    int c;
    t.L = L;
    t.cells = 2 * L;
    for (c = 0; c < t.cells; c++) {
        int y = c / L, x = c % L;
        t.occ[c] = lat_get(lat, LAT_OCC, y, x);
        t.right[c] = t.occ[c] && lat_get(lat, LAT_DIR, y, x);
        t.phe[c] = lat_get(lat, LAT_PHE, y, x);
    }
    return ch_index_of(&t);
}

static uint32_t from_ref(const ref_t *r)
{
    ch_state_t t;
    int c;
    t.L = r->L;
    t.cells = 2 * r->L;
    for (c = 0; c < t.cells; c++) {
        int y = c / r->L, x = c % r->L;
        t.occ[c] = r->occ[y][x];
        t.right[c] = r->occ[y][x] && r->dir[y][x];
        t.phe[c] = r->phe[y][x];
    }
    return ch_index_of(&t);
}

static void copy_counts(sca_counts_t *d, const sca_counts_t *s)
{
    sca_counts_copy(d, s);
}

/* One run of engine w from a fresh seed: the start (the engine's own
 * `random` placement, or the fixed state written in), then k updates. */
static void run_once(which_t w, const chain_cfg_t *g, const ch_state_t *start, path_t path,
                     uint64_t seed, result_t *out)
{
    sca_params_t p;
    unsigned cells = 2u * g->L, mcs = path == BY_MCS ? g->k / cells : 0;
    unsigned rest = g->k - mcs * cells, i;
    params_of(g, seed, &p);
    switch (w) {
    case ENG_SEQ:
        (void)sca_init(&seq, &p);
        if (start) {
            to_lattice(&seq.lat, start);
            clu_pbc_rescan(&seq.lat, &seq.pbc);
        }
        for (i = 0; i < mcs; i++)
            sca_mcs(&seq);
        for (i = 0; i < rest; i++)
            sca_update(&seq);
        out->state = from_lattice(&seq.lat, g->L);
        copy_counts(&out->c, &seq.c);
        break;
    case ENG_REF: {
        int y, x;
        (void)ref_init(&ref, &p);
        if (start)
            for (y = 0; y < 2; y++)
                for (x = 0; x < g->L; x++) {
                    int c = y * g->L + x;
                    ref.occ[y][x] = start->occ[c];
                    ref.dir[y][x] = start->occ[c] && start->right[c];
                    ref.phe[y][x] = start->phe[c];
                }
        for (i = 0; i < mcs; i++)
            ref_mcs(&ref);
        for (i = 0; i < rest; i++)
            ref_update(&ref);
        out->state = from_ref(&ref);
        copy_counts(&out->c, &ref.c);
        break;
    }
    case ENG_RF:
    case ENG_RF_FLIP:
    case ENG_RF_AUTO:
        (void)rf_init(&rf, &p);
        if (start) {
            to_lattice(&rf.s.lat, start);
            clu_pbc_rescan(&rf.s.lat, &rf.s.pbc);
            rf_rebuild(&rf);
        }
        rf_set_policy(&rf, w == ENG_RF ? RF_EVENTS_ONLY : w == ENG_RF_FLIP ? RF_FLIP : RF_AUTO);
        for (i = 0; i < mcs; i++)
            rf_mcs(&rf);
        if (path == BY_PIECES) {
            unsigned piece = 1;
            while (rest) {
                unsigned now = piece < rest ? piece : rest;
                rf_updates(&rf, now);
                rest -= now;
                piece++;
            }
        } else {
            rf_updates(&rf, rest);
        }
        out->state = from_lattice(&rf.s.lat, g->L);
        copy_counts(&out->c, &rf.s.c);
        break;
    }
}

/* ---- The comparison ---- */

/* The law after k updates of every configuration, computed once: the
 * states of chance > 0 sorted by index in pool_key[first .. first + n), their
 * chances in pool_p, and the runs that ended there in pool_hist. */
typedef struct {
    bool done;
    uint32_t first, n;
    ch_expect_t e;
} kept_t;

static uint32_t pool_key[POOL], pool_hist[POOL], pool_n;
static double pool_p[POOL];

/* A value on a line of its own, under a failing configuration's line. */
static void show(const char *name, double v)
{
    sample_show(ut_out(), "  ", name, v);
    fmt_char(ut_out(), '\n');
}

static void show_cfg(unsigned ci, which_t w, path_t path)
{
    static const char *const names[] = {"sequential", "reference", "rejection-free",
                                        "rejection-free, switching", "rejection-free, auto"};
    static const char *const paths[] = {"updates", "mcs", "pieces"};
    const aj_out_t *o = ut_out();
    fmt_str(o, "  configuration ");
    fmt_u64(o, ci);
    fmt_str(o, ", ");
    fmt_str(o, names[w]);
    fmt_str(o, " engine, by ");
    fmt_str(o, paths[path]);
    fmt_char(o, '\n');
}

/* The upper tail of the chi-square law with df degrees of freedom at x: the
 * regularized incomplete gamma Q(df/2, x/2), by its power series below
 * a + 1 and its continued fraction (modified Lentz) above. */
static double chi2_upper(double x, double df)
{
    double a = df / 2, z = x / 2, lead;
    int n;
    if (z <= 0)
        return 1.0;
    lead = exp(a * log(z) - z - lgamma(a));
    if (z < a + 1) {
        double term = 1.0 / a, sum = term;
        for (n = 1; n < 100000; n++) {
            term *= z / (a + n);
            sum += term;
            if (term < sum * 1e-16)
                break;
        }
        return 1.0 - lead * sum;
    } else {
        const double tiny = 1e-300;
        double b = z + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
        for (n = 1; n < 100000; n++) {
            double an = -n * (n - a), delta;
            b += 2;
            d = an * d + b;
            if (fabs(d) < tiny)
                d = tiny;
            c = b + an / c;
            if (fabs(c) < tiny)
                c = tiny;
            d = 1 / d;
            delta = d * c;
            h *= delta;
            if (fabs(delta - 1) < 1e-16)
                break;
        }
        return lead * h;
    }
}

/* Pearson's X^2 of the runs (runs in all) against the law kept in k, cells
 * expecting fewer than MIN_EXPECTED pooled. */
static void chi_square(const kept_t *k, unsigned runs, double *x2, unsigned *df)
{
    double pool_e = 0, pool_o = 0, x = 0;
    unsigned bins = 0;
    uint32_t i, end = k->first + k->n;
    static uint8_t pooled[POOL];
    for (i = k->first; i < end; i++) {
        double e = pool_p[i] * runs;
        pooled[i] = e < MIN_EXPECTED;
        if (pooled[i]) {
            pool_e += e;
            pool_o += pool_hist[i];
        }
    }
    /* Too little in the pool: move the smallest other cells into it. */
    while (pool_e > 0 && pool_e < MIN_EXPECTED) {
        uint32_t at = end;
        for (i = k->first; i < end; i++)
            if (!pooled[i] && (at == end || pool_p[i] < pool_p[at]))
                at = i;
        if (at == end)
            break;
        pooled[at] = 1;
        pool_e += pool_p[at] * runs;
        pool_o += pool_hist[at];
    }
    for (i = k->first; i < end; i++)
        if (!pooled[i]) {
            double e = pool_p[i] * runs;
            x += (pool_hist[i] - e) * (pool_hist[i] - e) / e;
            bins++;
        }
    if (pool_e > 0) {
        x += (pool_o - pool_e) * (pool_o - pool_e) / pool_e;
        bins++;
    }
    *x2 = x;
    *df = bins > 1 ? bins - 1 : 0;
}

static int by_key(const void *a, const void *b)
{
    uint32_t x = pool_key[*(const uint32_t *)a], y = pool_key[*(const uint32_t *)b];
    return x < y ? -1 : x > y;
}

/* The kept-law index of a state, or k->first + k->n when its chance is 0. */
static uint32_t kept_index(const kept_t *k, uint32_t key)
{
    uint32_t lo = k->first, hi = k->first + k->n;
    while (lo < hi) {
        uint32_t mid = lo + (hi - lo) / 2u;
        if (pool_key[mid] < key)
            lo = mid + 1u;
        else
            hi = mid;
    }
    return lo < k->first + k->n && pool_key[lo] == key ? lo : k->first + k->n;
}

/* A mean count over the runs against its exact expectation. */
static bool mean_agrees(const char *what, double sum, double sum_sq, unsigned runs, double want)
{
    double mean = sum / runs, var = sum_sq / runs - mean * mean, se;
    if (var < 0)
        var = 0;
    se = sqrt(var / (runs - 1.0));
    if (fabs(mean - want) <= SIGMAS * se + 1e-9 * (1 + fabs(want)))
        return true;
    fmt_str(ut_out(), "  ");
    fmt_str(ut_out(), what);
    fmt_str(ut_out(), ": mean off its exact expectation\n");
    show("mean", mean);
    show("exact", want);
    show("standard error", se);
    return false;
}

static kept_t kept[N_CFGS];

/* A configuration's fixed start into *t; false (and a failure) when it does
 * not hold N particles. */
static bool fixed_start(const chain_cfg_t *g, ch_state_t *t)
{
    ch_from_text(t, g->L, g->start);
    if (ch_particles_of(t) == g->N)
        return true;
    UT_FAIL_SOFT("a fixed start holds other than N particles");
    return false;
}

/* The exact law of the state after cfgs[ci].k updates and the expectations,
 * computed on first use and kept. NULL on a failure. */
static const kept_t *exact(unsigned ci)
{
    const chain_cfg_t *g = &cfgs[ci];
    kept_t *k = &kept[ci];
    ch_model_t m;
    unsigned j, cells = 2u * g->L;
    uint32_t i;
    static uint32_t order[CAP];
    if (k->done)
        return k;
    m.L = g->L;
    m.Q = ch_prob(g->Q);
    m.q = ch_prob(g->q);
    m.f = ch_prob(g->f);
    k->e.moves = k->e.flux = k->e.leaving = k->e.n_sum = k->e.s_sum = 0;
    if (g->start) {
        ch_state_t t;
        if (!fixed_start(g, &t))
            return NULL;
        ch_law_clear();
        ch_slot_p[ch_slot_of(ch_index_of(&t))] = 1;
    } else {
        ch_random_start_law(g->L, g->N);
    }
    for (j = 1; j <= g->k; j++) {
        ch_propagate(&m, &k->e);
        if (ch_n_used > CAP / 10u * 7u) {
            UT_FAIL_SOFT("more states than the hash table holds");
            return NULL;
        }
        if (j % cells == 0)
            for (i = 0; i < ch_n_used; i++) {
                uint32_t h = ch_used[i];
                ch_state_t t;
                double nn, s16;
                ch_from_index(&t, g->L, ch_slot_key[h] - 1u);
                ch_snapshot_of(&t, &nn, &s16);
                k->e.n_sum += ch_slot_p[h] * nn;
                k->e.s_sum += ch_slot_p[h] * s16;
            }
    }
    k->first = pool_n;
    for (i = 0; i < ch_n_used; i++) {
        uint32_t h = ch_used[i];
        if (ch_slot_p[h] <= 0)
            continue;
        if (pool_n == POOL) {
            UT_FAIL_SOFT("the kept laws fill the pool");
            return NULL;
        }
        pool_key[pool_n] = ch_slot_key[h] - 1u;
        pool_p[pool_n++] = ch_slot_p[h];
    }
    k->n = pool_n - k->first;
    /* Sort the new entries by state index, through an order array. */
    for (i = 0; i < k->n; i++)
        order[i] = k->first + i;
    qsort(order, k->n, sizeof order[0], by_key);
    {
        static uint32_t key_tmp[CAP];
        static double p_tmp[CAP];
        for (i = 0; i < k->n; i++) {
            key_tmp[i] = pool_key[order[i]];
            p_tmp[i] = pool_p[order[i]];
        }
        for (i = 0; i < k->n; i++) {
            pool_key[k->first + i] = key_tmp[i];
            pool_p[k->first + i] = p_tmp[i];
        }
    }
    k->done = true;
    return k;
}

/* Engine w by `path` on configuration ci against the exact chain; false (with
 * the reason printed) when they disagree. */
static bool agrees(which_t w, path_t path, unsigned ci)
{
    const chain_cfg_t *g = &cfgs[ci];
    const kept_t *k;
    ch_state_t fixed;
    double sums[5] = {0, 0, 0, 0, 0}, sq[5] = {0, 0, 0, 0, 0}, x2 = 0, p;
    unsigned r, df = 0, mcs = path == BY_MCS ? g->k / (2u * g->L) : 0, unreachable = 0;
    uint32_t i;
    bool ok;
    k = exact(ci);
    if (!k || (g->start && !fixed_start(g, &fixed))) {
        show_cfg(ci, w, path);
        return false;
    }
    for (i = k->first; i < k->first + k->n; i++)
        pool_hist[i] = 0;
    for (r = 0; r < g->runs; r++) {
        result_t res;
        double v[5];
        unsigned j;
        uint64_t seed = ((uint64_t)(ci + 1) << 40) + ((uint64_t)w << 36) +
                        ((uint64_t)path << 32) + r;
        run_once(w, g, g->start ? &fixed : NULL, path, seed, &res);
        i = kept_index(k, res.state);
        if (i < k->first + k->n)
            pool_hist[i]++;
        else
            unreachable++;
        v[0] = (double)res.c.moves;
        v[1] = (double)res.c.flux_events;
        v[2] = (double)res.c.leaving_events;
        v[3] = (double)res.c.n_sum;
        v[4] = (double)res.c.s_sum;
        for (j = 0; j < 5; j++) {
            sums[j] += v[j];
            sq[j] += v[j] * v[j];
        }
        if (res.c.mcs != mcs) {
            show_cfg(ci, w, path);
            UT_FAIL_SOFT("the counters hold other than the MCS made");
            return false;
        }
    }
    if (unreachable) {
        show_cfg(ci, w, path);
        show("runs in states the chain cannot reach", unreachable);
        UT_FAIL_SOFT("the engine reached a state of chance 0");
        return false;
    }
    chi_square(k, g->runs, &x2, &df);
    p = chi2_upper(x2, df);
    if (p < P_MIN) {
        show_cfg(ci, w, path);
        show("X^2", x2);
        show("df", df);
        show("p", p);
        UT_FAIL_SOFT("the final state's law is not the exact chain's");
        return false;
    }
    ok = mean_agrees("moves", sums[0], sq[0], g->runs, k->e.moves) &&
         mean_agrees("flux events", sums[1], sq[1], g->runs, k->e.flux) &&
         mean_agrees("leaving events", sums[2], sq[2], g->runs, k->e.leaving);
    if (ok && path == BY_MCS)
        ok = mean_agrees("n_sum", sums[3], sq[3], g->runs, k->e.n_sum) &&
             mean_agrees("s_sum", sums[4], sq[4], g->runs, k->e.s_sum);
    if (!ok) {
        show_cfg(ci, w, path);
        UT_FAIL_SOFT("a mean count is off the exact chain's");
    }
    return ok;
}

/* Engine w by `path` on every configuration (all of them, so that a failure
 * shows every configuration it breaks). */
static void check_engine(which_t w, path_t path)
{
    unsigned ci;
    for (ci = 0; ci < N_CFGS; ci++)
        (void)agrees(w, path, ci);
}

UT_TEST(the_exact_law_keeps_its_mass_and_the_particle_number)
{
    unsigned ci;
    for (ci = 0; ci < N_CFGS; ci++) {
        const chain_cfg_t *g = &cfgs[ci];
        const kept_t *k = exact(ci);
        double mass = 0;
        uint32_t i;
        UT_CHECK(k != NULL);
        for (i = k->first; i < k->first + k->n; i++) {
            ch_state_t t;
            ch_from_index(&t, g->L, pool_key[i]);
            UT_EQ(ch_particles_of(&t), g->N);
            mass += pool_p[i];
        }
        UT_CHECK(fabs(mass - 1) < 1e-12);
    }
}

UT_TEST(leaving_events_happen_on_L_4_so_the_counts_are_tested)
{
    unsigned ci;
    double most = 0;
    for (ci = 0; ci < N_CFGS; ci++) {
        const kept_t *k = exact(ci);
        UT_CHECK(k != NULL);
        if (cfgs[ci].L <= 3)
            UT_CHECK(k->e.leaving == 0);
        else if (k->e.leaving > most)
            most = k->e.leaving;
    }
    UT_CHECK(most > 0.05);
}

/* The chi-square tail in closed form: erfc(sqrt(x / 2)) for df = 1, and
 * the sum of e^(-x/2) (x/2)^j / j! over j < df / 2 for an even df. */
static double chi2_upper_closed(double x, unsigned df)
{
    double sum = 0;
    unsigned j;
    if (df == 1)
        return erfc(sqrt(x / 2));
    for (j = 0; j < df / 2; j++)
        sum += exp(-x / 2 + j * log(x / 2) - lgamma(j + 1.0));
    return sum;
}

UT_TEST(the_chi_square_tail_agrees_with_its_closed_forms)
{
    static const unsigned dfs[] = {1, 2, 10, 100, 1000, 4000};
    unsigned i, j;
    for (i = 0; i < sizeof dfs / sizeof dfs[0]; i++)
        for (j = 0; j < 8; j++) {
            /* From well below the mean to past the 1e-6 quantile. */
            double x = dfs[i] * (0.5 + 0.25 * j) + 6.0 * j, want = chi2_upper_closed(x, dfs[i]);
            UT_CHECK(fabs(chi2_upper(x, dfs[i]) - want) <= 1e-9 * want + 1e-13);
        }
}

UT_TEST(the_sequential_engine_after_k_updates_has_the_exact_chain_s_law)
{
    check_engine(ENG_SEQ, BY_UPDATES);
}

UT_TEST(the_sequential_engine_after_whole_mcs_and_the_rest_has_the_exact_chain_s_law)
{
    check_engine(ENG_SEQ, BY_MCS);
}

UT_TEST(the_reference_engine_after_k_updates_has_the_exact_chain_s_law)
{
    check_engine(ENG_REF, BY_UPDATES);
}

UT_TEST(the_reference_engine_after_whole_mcs_and_the_rest_has_the_exact_chain_s_law)
{
    check_engine(ENG_REF, BY_MCS);
}

UT_TEST(the_rejection_free_engine_after_k_updates_has_the_exact_chain_s_law)
{
    check_engine(ENG_RF, BY_UPDATES);
}

UT_TEST(the_rejection_free_engine_after_whole_mcs_and_the_rest_has_the_exact_chain_s_law)
{
    check_engine(ENG_RF, BY_MCS);
}

UT_TEST(the_rejection_free_engine_with_updates_in_pieces_has_the_exact_chain_s_law)
{
    check_engine(ENG_RF, BY_PIECES);
}

UT_TEST(the_rejection_free_engine_switching_at_every_mcs_has_the_exact_chain_s_law)
{
    check_engine(ENG_RF_FLIP, BY_MCS);
}

UT_TEST(the_rejection_free_engine_by_its_default_policy_has_the_exact_chain_s_law)
{
    check_engine(ENG_RF_AUTO, BY_MCS);
}

static const ut_case_t cases[] = {
    UT_CASE(the_exact_law_keeps_its_mass_and_the_particle_number),
    UT_CASE(leaving_events_happen_on_L_4_so_the_counts_are_tested),
    UT_CASE(the_chi_square_tail_agrees_with_its_closed_forms),
    UT_CASE(the_sequential_engine_after_k_updates_has_the_exact_chain_s_law),
    UT_CASE(the_sequential_engine_after_whole_mcs_and_the_rest_has_the_exact_chain_s_law),
    UT_CASE(the_reference_engine_after_k_updates_has_the_exact_chain_s_law),
    UT_CASE(the_reference_engine_after_whole_mcs_and_the_rest_has_the_exact_chain_s_law),
    UT_CASE(the_rejection_free_engine_after_k_updates_has_the_exact_chain_s_law),
    UT_CASE(the_rejection_free_engine_after_whole_mcs_and_the_rest_has_the_exact_chain_s_law),
    UT_CASE(the_rejection_free_engine_with_updates_in_pieces_has_the_exact_chain_s_law),
    UT_CASE(the_rejection_free_engine_switching_at_every_mcs_has_the_exact_chain_s_law),
    UT_CASE(the_rejection_free_engine_by_its_default_policy_has_the_exact_chain_s_law),
};
UT_SUITE(suite_exact_chain, "exact_chain", cases, true);
