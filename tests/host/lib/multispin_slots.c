/* multispin_slots.c - reading a multispin word slot by slot (multispin_slots.h). */
#include "multispin_slots.h"
#include "base/aj_err.h"

multispin_t multispin_a, multispin_b;

bool slots_same_lattice(const lattice_t *a, const lattice_t *b, unsigned L)
{
    unsigned y, x;
    for (y = 0; y < 2u; y++)
        for (x = 0; x < L; x++) {
            bool oa = lattice_get(a, LATTICE_OCC, (int)y, (int)x), ob = lattice_get(b, LATTICE_OCC, (int)y, (int)x);
            if (oa != ob)
                return false;
            if (oa && lattice_get(a, LATTICE_DIR, (int)y, (int)x) != lattice_get(b, LATTICE_DIR, (int)y, (int)x))
                return false;
            if (lattice_get(a, LATTICE_PHE, (int)y, (int)x) != lattice_get(b, LATTICE_PHE, (int)y, (int)x))
                return false;
        }
    return true;
}

bool slots_bit(const multispin_t *m, int plane, unsigned s, unsigned y, unsigned x)
{
    return multispin_bit(multispin_get(m, plane, y, x + 1u), s) != 0;
}

bool slots_same_counts(const sca_counts_t *a, const sca_counts_t *b)
{
    return a->mcs == b->mcs && a->moves == b->moves && a->flux_events == b->flux_events &&
           a->leaving_events == b->leaving_events && a->n_sum == b->n_sum &&
           a->s_sum == b->s_sum && a->cluster_sum == b->cluster_sum && a->size_sum == b->size_sum;
}

bool slots_chi_square(const uint32_t *hist, const double *law, unsigned ns, unsigned runs,
                      double *x2, unsigned *df)
{
    double pool_e = 0, pool_o = 0, sum = 0, small_e = 1e300, small_o = 0;
    unsigned bins = 0, st;
    for (st = 0; st < ns; st++) {
        double e = law[st] * runs;
        if (hist[st] && law[st] <= 0)
            return false;
        if (e >= 5.0) {
            sum += (hist[st] - e) * (hist[st] - e) / e;
            bins++;
            if (e < small_e)
                small_e = e, small_o = hist[st];
        } else {
            pool_e += e;
            pool_o += hist[st];
        }
    }
    if (pool_e > 0 && pool_e < 5.0 && bins > 0) {
        /* merge the pool with the smallest cell */
        sum -= (small_o - small_e) * (small_o - small_e) / small_e;
        pool_e += small_e;
        pool_o += small_o;
        bins--;
    }
    if (pool_e > 0) {
        sum += (pool_o - pool_e) * (pool_o - pool_e) / pool_e;
        bins++;
    }
    *x2 = sum;
    *df = bins > 1 ? bins - 1u : 0u;
    return true;
}

int slots_run(multispin_t *m, uint16_t L, uint64_t seed, const sca_params_t *p, unsigned nslots,
              uint32_t mcs)
{
    uint32_t t;
    int err = multispin_init(m, L, seed, p, nslots);
    if (err != AJ_OK)
        return err;
    for (t = 0; t < mcs; t++)
        multispin_mcs(m);
    return AJ_OK;
}
