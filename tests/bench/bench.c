/* bench.c - ns per elementary update of the packed engine and of the naive
 * reference (tests/ref_engine.c), measured in one run from the same state.
 *
 * For each point both engines start from the same lattice and random stream
 * (the packed engine's state after a burn-in, copied into the reference), so
 * they run the very same trajectory and do the very same work per update;
 * the packed engine simply runs longer so that its time is well above the
 * clock's resolution. The target is a ratio of at least 2 at every point.
 */
#include <stdio.h>
#include "port.h"
#include "ref_engine.h"
#include "sca.h"

#define BURN_MCS 2000u
#define TARGET_RATIO 2.0

static sca_t start, packed;
static ref_t naive;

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
    return worst_ok ? 0 : 1;
}
