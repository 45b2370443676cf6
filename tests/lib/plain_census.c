/* plain_census.c - the census column by column (plain_census.h). */
#include "plain_census.h"

/* A finished run of columns start .. last holding count particles: it is a
 * cluster when it holds more than one particle. A strictly larger count
 * replaces the PBC, so among equals the leftmost (found first) stays; of the
 * two, the one that is not the PBC now may be the runner-up. */
static void close_run(cluster_census_t *out, int start, int last, unsigned count)
{
    unsigned other = count;
    if (count < 2)
        return;
    out->clusters++;
    out->size_sum = (uint16_t)(out->size_sum + last - start + 1);
    if (count > out->pbc.count) {
        other = out->pbc.count;
        cluster_set(&out->pbc, (int16_t)start, (int16_t)last, (uint16_t)count);
    }
    if (other > out->second)
        out->second = (uint16_t)other;
}

void plain_census(plain_column_t column, const void *ctx, int L, cluster_census_t *out)
{
    int x, start = -1, last = -1;
    unsigned count = 0;
    static const cluster_census_t none; /* no cluster */
    *out = none;
    for (x = 0; x < L; x++) {
        unsigned here = column(ctx, x);
        if (!here)
            continue;
        /* x - last - 1 empty columns lie between this column and the last
         * occupied one; two or more of them separate clusters. */
        if (start >= 0 && x - last - 1 >= 2) {
            close_run(out, start, last, count);
            start = -1;
        }
        if (start < 0) {
            start = x;
            count = 0;
        }
        last = x;
        count += here;
    }
    if (start >= 0)
        close_run(out, start, last, count);
}
