/* bench.c - ns per elementary update of the packed engine and of the naive
 * reference (tests/ref_engine.c), measured in one run from the same state;
 * then ns per step of the reduced model's Langevin integrator (core/langevin.h).
 *
 * For each point both engines start from the same lattice and random stream
 * (the packed engine's state after a burn-in, copied into the reference), so
 * they run the very same trajectory and do the very same work per update;
 * the packed engine simply runs longer so that its time is well above the
 * clock's resolution. The target is a ratio of at least 2 at every point.
 *
 * A Langevin step is one normal draw, the drift D(n) (a 128/64-bit division
 * and n^-1.85 through log2 and exp2 in fixed point), two Q32 products and the
 * reflection. Each point runs LGV_CHUNKS chunks of LGV_STEPS steps after a
 * burn-in, and the fastest chunk is reported (the machine is shared; the
 * slow chunks are other work). The target is under 10 ns per step.
 */
#include <stdio.h>
#include "langevin.h"
#include "port.h"
#include "ref_engine.h"
#include "sca.h"

#define BURN_MCS 2000u
#define TARGET_RATIO 2.0
#define LGV_STEPS 4000000u
#define LGV_CHUNKS 5u
#define LGV_TARGET_NS 10.0

static sca_t start, packed;
static ref_t naive;
static lgv_t lgv;

/* The reference, set to exactly the packed engine's state. */
static void ref_from_sca(ref_t *r, const sca_t *s)
{
    int y, x;
    ref_init(r, &s->p);
    r->rng = s->rng;
    r->t = s->t;
    for (y = 0; y < 2; y++)
        for (x = 0; x < s->p.L; x++) {
            r->occ[y][x] = lat_get(&s->lat, LAT_OCC, y, x);
            r->dir[y][x] = r->occ[y][x] && lat_get(&s->lat, LAT_DIR, y, x);
            r->phe[y][x] = lat_get(&s->lat, LAT_PHE, y, x);
        }
}

static double ns_per_update(uint64_t t0, uint64_t t1, unsigned mcs, unsigned L)
{
    return (double)(t1 - t0) / ((double)mcs * 2.0 * L);
}

/* The Langevin table: 1 when every point is under the target. */
static int bench_langevin(void)
{
    static const struct {
        const char *what;
        uint16_t N;
        prob_t f;
    } pts[] = {
        {"free flow", 20, 0},
        {"jam", 100, 0},
        {"jam", 150, 644245094u}, /* f = 0.3 */
    };
    unsigned i, k, ok = 1;
    printf("\nLangevin steps, L = 500, Gamma = 0.245, dt = 1, seed 1, fastest of %u x %u steps\n",
           LGV_CHUNKS, LGV_STEPS);
    printf("%-10s %-5s %-5s %12s %10s\n", "state", "N", "f", "ns/step", "n_bar");
    for (i = 0; i < sizeof pts / sizeof pts[0]; i++) {
        lgv_params_t p;
        double best = 1e30;
        lgv_params_default(&p);
        p.model.N = FX_INT(pts[i].N);
        p.model.f = pts[i].f;
        lgv_init(&lgv, &p);
        lgv_run(&lgv, LGV_STEPS / 4u);
        for (k = 0; k < LGV_CHUNKS; k++) {
            uint64_t t0 = port_cycles(), t1;
            double ns;
            lgv_run(&lgv, LGV_STEPS);
            t1 = port_cycles();
            ns = (double)(t1 - t0) / LGV_STEPS;
            if (ns < best)
                best = ns;
        }
        if (best >= LGV_TARGET_NS)
            ok = 0;
        printf("%-10s %-5u %-5s %12.2f %10.3f\n", pts[i].what, (unsigned)pts[i].N,
               pts[i].f ? "0.3" : "0", best, (double)lgv_n_bar(&lgv) / 4294967296.0);
    }
    printf("target: under %.0f ns per Langevin step: %s\n", LGV_TARGET_NS, ok ? "met" : "NOT MET");
    return (int)ok;
}

int main(void)
{
    static const struct {
        const char *rho, *f;
        uint16_t N;
        prob_t f_prob;
        unsigned packed_mcs, naive_mcs;
    } pts[] = {
        {"0.075", "0", 75, 0, 40000, 400},
        {"0.1", "0.3", 100, 644245094u, 40000, 400}, /* round(0.3 * 2^31) */
        {"0.3", "0.3", 300, 644245094u, 40000, 400},
    };
    unsigned i, k, worst_ok = 1;
    port_init();
    printf("elementary updates, L = 500, Q = 0.95, q = 0.25, seed 1, after %u MCS of burn-in\n",
           BURN_MCS);
    printf("%-8s %-5s %16s %16s %8s\n", "rho", "f", "packed ns/upd", "naive ns/upd", "ratio");
    for (i = 0; i < sizeof pts / sizeof pts[0]; i++) {
        sca_params_t p;
        uint64_t t0, t1;
        double np, nn, ratio;
        sca_params_default(&p);
        p.L = 500;
        p.N = pts[i].N;
        p.f = pts[i].f_prob;
        sca_init(&start, &p);
        for (k = 0; k < BURN_MCS; k++)
            sca_mcs(&start);

        packed = start;
        t0 = port_cycles();
        for (k = 0; k < pts[i].packed_mcs; k++)
            sca_mcs(&packed);
        t1 = port_cycles();
        np = ns_per_update(t0, t1, pts[i].packed_mcs, p.L);

        ref_from_sca(&naive, &start);
        t0 = port_cycles();
        for (k = 0; k < pts[i].naive_mcs; k++)
            ref_mcs(&naive);
        t1 = port_cycles();
        nn = ns_per_update(t0, t1, pts[i].naive_mcs, p.L);

        ratio = nn / np;
        if (ratio < TARGET_RATIO)
            worst_ok = 0;
        printf("%-8s %-5s %16.2f %16.2f %7.1fx\n", pts[i].rho, pts[i].f, np, nn, ratio);
    }
    printf("target: packed at least %.0fx faster at every point: %s\n", TARGET_RATIO,
           worst_ok ? "met" : "NOT MET");
    return bench_langevin() && worst_ok ? 0 : 1;
}
