/* bench.c - ns per elementary update of the plain-C baseline
 * (tests/bench/baseline.c), the sequential engine (core/sca/sca.c) and the
 * rejection-free engine (core/sca/rfree.c), measured in one run; then ns per step
 * of the reduced model's Langevin integrator (core/reduced/langevin.h).
 *
 * First the baseline is shown to be a baseline: at every bench point it and
 * the sequential engine each run SEEDS independent seeds from the random
 * initial condition (the same burn-in and window), and their mean J and S
 * must agree within AGREE_Z standard errors of the difference (each engine's
 * error estimated from the spread of its seeds).
 *
 * Then the timing. At each point the sequential engine runs a burn-in from
 * seed 1, and all three engines start from that state: the rejection-free
 * engine from a copy of it (its classes rebuilt), the baseline from the same
 * lattice with its own generator. They run in ROUNDS rounds, one chunk of
 * CHUNK_MCS MCS per engine and round, in turn, every chunk from that same
 * state (the engines' trajectories part at once, and where the state itself
 * wanders, as at f = 0.01, where jams form and dissolve over thousands of
 * MCS, chunks that went on from where the last one ended would time each
 * engine in a state of its own), and each engine's fastest chunk is
 * reported (the machine is shared; slower chunks are other work). Ratios
 * are of times: sequential / baseline must be at most 0.8 at
 * the three points below, and the rejection-free engine never more than
 * 1.1 times the sequential one's time anywhere.
 *
 * A Langevin step is one normal draw, the drift D(n) (a 128/64-bit division
 * and n^-1.85 through log2 and exp2 in fixed point), two Q32 products and the
 * reflection. Each point runs LANGEVIN_CHUNKS chunks of LANGEVIN_STEPS steps after a
 * burn-in, and the fastest chunk is reported. The target is under 10 ns per
 * step.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <time.h>
#include "baseline.h"
#include "sca/engine.h"
#include "reduced/langevin.h"
#include "sca/multispin.h"
#include "sweep/widths.h"
#include "port.h"
#include "sample.h"
#include "sca/sca.h"

#define L_BENCH 500
#define P_095 ((prob_t)2040109466u) /* round(0.95 * 2^31) */
#define P_025 ((prob_t)536870912u)  /* 0.25 */
#define P_030 ((prob_t)644245094u)  /* round(0.3 * 2^31) */
#define P_001 ((prob_t)21474836u)   /* round(0.01 * 2^31) */

#define SEEDS 8u
#define AGREE_BURN 2000u
#define AGREE_MCS 5000u
#define AGREE_Z 4.0

#define ROUNDS 15u
#define CHUNK_MCS 1000u

#define SEQ_OVER_BASE 0.8
#define RFREE_SLOWER_MAX 1.1

#define LANGEVIN_STEPS 4000000u
#define LANGEVIN_CHUNKS 5u
#define LANGEVIN_TARGET_NS 10.0

typedef struct {
    const char *name, *rho, *f;
    uint16_t N;
    prob_t f_prob;
    double f_dbl;
    unsigned burn;    /* MCS before the timing */
    bool seq_target;  /* sequential / baseline <= SEQ_OVER_BASE here */
} point_t;

static const point_t pts[] = {
    {"free", "0.075", "0", 75, 0, 0.0, 2000, true},
    {"free", "0.1", "0.3", 100, P_030, 0.3, 2000, true},
    {"jammed", "0.3", "0.3", 300, P_030, 0.3, 2000, true},
    {"jam", "0.3", "0", 300, 0, 0.0, 20000, false},
    {"f=0.01", "0.075", "0.01", 75, P_001, 0.01, 2000, false},
};
#define N_PTS (sizeof pts / sizeof pts[0])

static sca_t start, seq;
static engine_t rf;
static base_t base;
static langevin_t lgv;

static double cpu_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static void params_at(sca_params_t *p, const point_t *pt, uint64_t seed)
{
    sca_params_default(p);
    p->L = L_BENCH;
    p->N = pt->N;
    p->Q = P_095;
    p->q = P_025;
    p->f = pt->f_prob;
    p->seed = seed;
}

static double z_of(double ma, double sa, double mb, double sb)
{
    double s = sqrt(sa * sa + sb * sb);
    return s > 0 ? (ma - mb) / s : (ma == mb ? 0.0 : 1e9);
}

/* J and S of the sequential engine and of the baseline over SEEDS seeds
 * each: 1 when they agree at every point. */
static int bench_agreement(void)
{
    unsigned i, k, m;
    int ok = 1;
    printf("baseline against the sequential engine: %u seeds each, %u MCS of burn-in, "
           "then %u MCS\n", SEEDS, AGREE_BURN, AGREE_MCS);
    printf("%-8s %-6s %-5s %19s %19s %6s %15s %15s %6s\n", "point", "rho", "f",
           "J sequential", "J baseline", "z", "S sequential", "S baseline", "z");
    for (i = 0; i < N_PTS; i++) {
        double js[SEEDS], jb[SEEDS], ss[SEEDS], sb[SEEDS];
        double mjs, ejs, mjb, ejb, mss, ess, msb, esb, zj, zs;
        for (k = 0; k < SEEDS; k++) {
            sca_params_t p;
            params_at(&p, &pts[i], 1000u + k);
            sca_init(&seq, &p);
            for (m = 0; m < AGREE_BURN; m++)
                sca_mcs(&seq);
            sca_reset_counts(&seq);
            for (m = 0; m < AGREE_MCS; m++)
                sca_mcs(&seq);
            js[k] = (double)seq.c.flux_events / (double)seq.c.mcs;
            ss[k] = (double)seq.c.s_sum / 65536.0 / (double)seq.c.mcs;

            base_init(&base, L_BENCH, pts[i].N, 0.95, 0.25, pts[i].f_dbl, 1000u + k);
            base_place_random(&base);
            for (m = 0; m < AGREE_BURN; m++)
                base_mcs(&base);
            base_reset(&base);
            for (m = 0; m < AGREE_MCS; m++)
                base_mcs(&base);
            jb[k] = (double)base.flux / (double)base.mcs;
            sb[k] = base.s_sum / (double)base.mcs;
        }
        sample_mean_se(js, SEEDS, &mjs, &ejs);
        sample_mean_se(jb, SEEDS, &mjb, &ejb);
        sample_mean_se(ss, SEEDS, &mss, &ess);
        sample_mean_se(sb, SEEDS, &msb, &esb);
        zj = z_of(mjs, ejs, mjb, ejb);
        zs = z_of(mss, ess, msb, esb);
        if (fabs(zj) > AGREE_Z || fabs(zs) > AGREE_Z)
            ok = 0;
        printf("%-8s %-6s %-5s %9.5f+-%.5f %9.5f+-%.5f %6.2f %7.2f+-%5.2f %7.2f+-%5.2f %6.2f\n",
               pts[i].name, pts[i].rho, pts[i].f, mjs, ejs, mjb, ejb, zj, mss, ess, msb, esb, zs);
    }
    printf("agreement: J and S within %.0f standard errors at every point: %s\n\n", AGREE_Z,
           ok ? "met" : "NOT MET");
    return ok;
}

/* The baseline, set to the sequential engine's lattice (its own stream). */
static void base_from_sca(base_t *b, const sca_t *s, double f)
{
    int y, x;
    base_init(b, s->p.L, s->p.N, 0.95, 0.25, f, 1);
    for (y = 0; y < 2; y++)
        for (x = 0; x < s->p.L; x++) {
            uint8_t c = 0;
            if (lattice_get(&s->lat, LATTICE_OCC, y, x))
                c = (uint8_t)(BASE_ANT | (lattice_get(&s->lat, LATTICE_DIR, y, x) ? BASE_RIGHT : 0));
            if (lattice_get(&s->lat, LATTICE_PHE, y, x))
                c |= BASE_PHE;
            b->cell[y][x] = c;
        }
}

enum { E_BASE = 0, E_SEQ = 1, E_RF = 2, E_COUNT = 3 };

/* One chunk of engine e from the state start (the baseline from start's
 * lattice, the rejection-free engine with its classes rebuilt): CHUNK_MCS
 * MCS; returns ns per elementary update. The set-up is not timed. */
static double chunk(int e, const sca_params_t *p, double f)
{
    double t0, t;
    unsigned k;
    if (e == E_BASE) {
        base_from_sca(&base, &start, f);
    } else if (e == E_SEQ) {
        seq = start;
    } else {
        engine_init(&rf, ENGINE_RFREE, p);
        *engine_sca(&rf) = start;
        rfree_rebuild(&rf.rf);
    }
    t0 = cpu_ns();
    for (k = 0; k < CHUNK_MCS; k++) {
        if (e == E_BASE)
            base_mcs(&base);
        else if (e == E_SEQ)
            sca_mcs(&seq);
        else
            engine_mcs(&rf);
    }
    t = cpu_ns() - t0;
    return t / ((double)CHUNK_MCS * 2.0 * L_BENCH);
}

static const char *verdict(bool ok)
{
    return ok ? "met" : "NOT MET";
}

/* The timing table: 1 when every target holds. */
static int bench_engines(void)
{
    double ns[N_PTS][E_COUNT];
    unsigned i, k, r;
    int e;
    bool seq_ok = true, rfree_slow_ok = true;
    printf("elementary updates, L = %u, Q = 0.95, q = 0.25, seed 1; ns per update, the fastest "
           "of %u chunks of %u MCS each, every chunk from the state after the burn-in\n",
           (unsigned)L_BENCH, ROUNDS, CHUNK_MCS);
    printf("%-8s %-6s %-5s %6s %10s %10s %10s %9s %9s %9s\n", "point", "rho", "f", "burn",
           "baseline", "sequential", "rej-free", "seq/base", "rf/base", "seq/rf");
    for (i = 0; i < N_PTS; i++) {
        sca_params_t p;
        params_at(&p, &pts[i], 1);
        sca_init(&start, &p);
        for (k = 0; k < pts[i].burn; k++)
            sca_mcs(&start);

        for (e = 0; e < E_COUNT; e++)
            ns[i][e] = 1e30;
        for (r = 0; r < ROUNDS; r++)
            for (e = 0; e < E_COUNT; e++) {
                double v = chunk(e, &p, pts[i].f_dbl);
                if (v < ns[i][e])
                    ns[i][e] = v;
            }
        printf("%-8s %-6s %-5s %6u %10.2f %10.2f %10.2f %8.2fx %8.2fx %8.2fx\n", pts[i].name,
               pts[i].rho, pts[i].f, pts[i].burn, ns[i][E_BASE], ns[i][E_SEQ], ns[i][E_RF],
               ns[i][E_SEQ] / ns[i][E_BASE], ns[i][E_RF] / ns[i][E_BASE],
               ns[i][E_SEQ] / ns[i][E_RF]);
    }
    for (i = 0; i < N_PTS; i++) {
        if (pts[i].seq_target && ns[i][E_SEQ] / ns[i][E_BASE] > SEQ_OVER_BASE)
            seq_ok = false;
        if (ns[i][E_RF] / ns[i][E_SEQ] > RFREE_SLOWER_MAX)
            rfree_slow_ok = false;
    }
    printf("target: sequential at most %.1fx the baseline's time at the first three points: %s\n",
           SEQ_OVER_BASE, verdict(seq_ok));
    printf("target: rejection-free at most %.1fx the sequential engine's time at every point: %s\n",
           RFREE_SLOWER_MAX, verdict(rfree_slow_ok));
    return seq_ok && rfree_slow_ok;
}

/* The Langevin table: 1 when every point is under the target. */
static int bench_langevin(void)
{
    static const struct {
        const char *what;
        uint16_t N;
        prob_t f;
    } lp[] = {
        {"free flow", 20, 0},
        {"jam", 100, 0},
        {"jam", 150, P_030},
    };
    unsigned i, k, ok = 1;
    printf("\nLangevin steps, L = 500, Gamma = 0.245, dt = 1, seed 1, fastest of %u x %u steps\n",
           LANGEVIN_CHUNKS, LANGEVIN_STEPS);
    printf("%-10s %-5s %-5s %12s %10s\n", "state", "N", "f", "ns/step", "n_bar");
    for (i = 0; i < sizeof lp / sizeof lp[0]; i++) {
        langevin_params_t p;
        double best = 1e30;
        langevin_params_default(&p);
        p.model.N = FX_INT(lp[i].N);
        p.model.f = lp[i].f;
        langevin_init(&lgv, &p);
        langevin_run(&lgv, LANGEVIN_STEPS / 4u);
        for (k = 0; k < LANGEVIN_CHUNKS; k++) {
            uint64_t t0 = port_cycles(), t1;
            double ns;
            langevin_run(&lgv, LANGEVIN_STEPS);
            t1 = port_cycles();
            ns = (double)(t1 - t0) / LANGEVIN_STEPS;
            if (ns < best)
                best = ns;
        }
        if (best >= LANGEVIN_TARGET_NS)
            ok = 0;
        printf("%-10s %-5u %-5s %12.2f %10.3f\n", lp[i].what, (unsigned)lp[i].N,
               lp[i].f ? "0.3" : "0", best, (double)langevin_n_bar(&lgv) / 4294967296.0);
    }
    printf("target: under %.0f ns per Langevin step: %s\n", LANGEVIN_TARGET_NS, ok ? "met" : "NOT MET");
    return (int)ok;
}

/* The multispin engine at every width usable here (cli/sweep/widths.h), in
 * ns per slot-update: each lane of a word holds the 64 mixed points (16
 * densities x 4 f at L = 500), every copy from its own random start and
 * with its own pick stream, after MULTISPIN_BURN MCS; the fastest of
 * MULTISPIN_ROUNDS rounds of MULTISPIN_MCS MCS, the widths in turn within
 * each round (so a busy spell of the machine slows them alike), beside
 * the sequential engine on the same points in the same run. The target
 * is the widest width's. */
#define MULTISPIN_BURN 200u
#define MULTISPIN_MCS 200u
#define MULTISPIN_ROUNDS 3u
#define MULTISPIN_TARGET_NS 0.12
#define MS_WIDTHS 4u
static int bench_multispin(void)
{
    static const prob_t fs[4] = {0, 21474836u, 644245094u, RNG_PROB_ONE}; /* 0, 0.01, 0.3, 1 */
    static const unsigned bits[MS_WIDTHS] = {64, 128, 256, 512};
    static sca_params_t mp[WIDTHS_MAX_LANES][64];
    const widths_engine_t *we[MS_WIDTHS];
    void *word[MS_WIDTHS];
    double best[MS_WIDTHS], best_seq = 1e30;
    unsigned n, i, k, r, l, wi, widest = 0;
    for (l = 0; l < WIDTHS_MAX_LANES; l++)
        for (n = 0; n < 64u; n++) {
            i = (n / 4u) % 16u;
            k = n % 4u;
            sca_params_default(&mp[l][n]);
            mp[l][n].L = L_BENCH;
            mp[l][n].N = (uint16_t)(L_BENCH * 2u * (2u + 2u * i) / 100u); /* rho 0.02 .. 0.32 */
            mp[l][n].f = fs[k];
            mp[l][n].seed = 100u + 64u * l + n;
        }
    for (wi = 0; wi < MS_WIDTHS; wi++) {
        const sca_params_t *lp[WIDTHS_MAX_LANES];
        uint64_t seeds[WIDTHS_MAX_LANES];
        unsigned ns[WIDTHS_MAX_LANES];
        best[wi] = 1e30;
        we[wi] = widths_get(bits[wi]);
        if (!we[wi] || we[wi]->lane_bits != 64u)
            continue;
        for (l = 0; l < we[wi]->lanes; l++) {
            lp[l] = mp[l];
            ns[l] = 64u;
            seeds[l] = 7u + l;
        }
        word[wi] = we[wi]->word();
        if (we[wi]->init_lanes(word[wi], L_BENCH, seeds, lp, ns) != 0)
            return 0;
        for (k = 0; k < MULTISPIN_BURN; k++)
            we[wi]->mcs(word[wi]);
        widest = wi;
    }
    for (r = 0; r < MULTISPIN_ROUNDS; r++)
        for (wi = 0; wi < MS_WIDTHS; wi++) {
            double t0, t;
            if (!we[wi] || we[wi]->lane_bits != 64u)
                continue;
            t0 = cpu_ns();
            for (k = 0; k < MULTISPIN_MCS; k++)
                we[wi]->mcs(word[wi]);
            t = (cpu_ns() - t0) / ((double)MULTISPIN_MCS * 2.0 * L_BENCH * we[wi]->bits);
            if (t < best[wi])
                best[wi] = t;
        }
    for (r = 0; r < MULTISPIN_ROUNDS; r++) {
        double total = 0;
        for (i = 0; i < 64u; i++) {
            double t0;
            sca_init(&seq, &mp[0][i]);
            for (k = 0; k < MULTISPIN_BURN; k++)
                sca_mcs(&seq);
            t0 = cpu_ns();
            for (k = 0; k < MULTISPIN_MCS / 4u; k++)
                sca_mcs(&seq);
            total += cpu_ns() - t0;
        }
        total /= (double)(MULTISPIN_MCS / 4u) * 2.0 * L_BENCH * 64u;
        if (total < best_seq)
            best_seq = total;
    }
    printf("\nmultispin, L = 500, each 64-slot lane the 64 points rho 0.02 .. 0.32 x f 0, 0.01, 0.3, 1 "
           "(its own starts and picks), after %u MCS, fastest of %u x %u MCS; the sequential engine "
           "at the same 64 points: %.3f ns per update\n",
           MULTISPIN_BURN, MULTISPIN_ROUNDS, MULTISPIN_MCS, best_seq);
    printf("%-10s %6s %16s %18s\n", "word_bits", "lanes", "ns/slot-update", "sequential/this");
    for (wi = 0; wi < MS_WIDTHS; wi++) {
        if (!we[wi] || we[wi]->lane_bits != 64u) {
            printf("%-10u %6s %16s %18s\n", bits[wi], "-", "(not-here)", "-");
            continue;
        }
        printf("%-10u %6u %16.3f %17.1fx\n", bits[wi], we[wi]->lanes, best[wi], best_seq / best[wi]);
    }
    printf("target: at most %.2f ns per slot-update at the widest width (%u bits): %s\n",
           MULTISPIN_TARGET_NS, bits[widest], verdict(best[widest] <= MULTISPIN_TARGET_NS));
    return best[widest] <= MULTISPIN_TARGET_NS;
}

int main(void)
{
    int agree, engines, multi, langevin;
    port_init();
    agree = bench_agreement();
    engines = bench_engines();
    multi = bench_multispin();
    langevin = bench_langevin();
    fflush(stdout);
    return agree && engines && multi && langevin ? 0 : 1;
}
