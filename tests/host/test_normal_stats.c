/* test_normal_stats.c - the normal generator's distribution: moments, the
 * Kolmogorov-Smirnov distance to the normal CDF, and the tail beyond the
 * ziggurat's base. Host only (doubles, 10^6 and 10^7 draws). Each check is a
 * fixed seed against a tolerance of about 4 standard errors (or the KS
 * distance's 0.1% point), so a pass is reproducible and a fail a real bias.
 */
#include <math.h>
#include <stdlib.h>
#include "reduced/normal.h"
#include "unit.h"

#define DRAWS 1000000u
#define Q32 4294967296.0

static double g[DRAWS];

static void draw_all(uint64_t seed)
{
    rng_t r;
    unsigned i;
    rng_seed(&r, seed);
    for (i = 0; i < DRAWS; i++)
        g[i] = (double)normal_draw(&r) / Q32;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

UT_TEST(mean_variance_skewness_and_kurtosis_of_a_million_draws_are_within_4_standard_errors)
{
    double n = DRAWS, s1 = 0, s2 = 0, s3 = 0, s4 = 0, mean, var;
    unsigned i;
    draw_all(31);
    for (i = 0; i < DRAWS; i++)
        s1 += g[i];
    mean = s1 / n;
    for (i = 0; i < DRAWS; i++) {
        double d = g[i] - mean, d2 = d * d;
        s2 += d2;
        s3 += d2 * d;
        s4 += d2 * d2;
    }
    var = s2 / n;
    /* Standard errors for a normal sample: 1/sqrt(n), sqrt(2/n), sqrt(6/n), sqrt(24/n). */
    UT_CHECK(fabs(mean) < 4 * sqrt(1 / n));
    UT_CHECK(fabs(var - 1) < 4 * sqrt(2 / n));
    UT_CHECK(fabs(s3 / n / pow(var, 1.5)) < 4 * sqrt(6 / n));
    UT_CHECK(fabs(s4 / n / (var * var) - 3) < 4 * sqrt(24 / n));
}

UT_TEST(the_kolmogorov_smirnov_distance_to_the_normal_cdf_is_below_its_0_1_percent_point)
{
    double worst = 0;
    unsigned i;
    draw_all(32);
    qsort(g, DRAWS, sizeof g[0], cmp);
    for (i = 0; i < DRAWS; i++) {
        double F = 0.5 * erfc(-g[i] / sqrt(2.0));
        double lo = F - (double)i / DRAWS, hi = (double)(i + 1u) / DRAWS - F;
        if (lo > worst)
            worst = lo;
        if (hi > worst)
            worst = hi;
    }
    /* sqrt(n) D exceeds 1.949 with probability 0.001 (Kolmogorov). */
    UT_CHECK(sqrt((double)DRAWS) * worst < 1.949);
}

UT_TEST(the_tail_beyond_the_base_and_beyond_4_holds_its_share_of_ten_million_draws)
{
    /* |g| > r = 3.4426 takes the tail algorithm (or the base layer's edge). */
    const double r_edge = 3.442619855896652, n = 1e7;
    double p1 = erfc(r_edge / sqrt(2.0)), p2 = erfc(4 / sqrt(2.0)), c1 = 0, c2 = 0;
    rng_t r;
    unsigned i;
    rng_seed(&r, 33);
    for (i = 0; i < 10000000u; i++) {
        double x = fabs((double)normal_draw(&r) / Q32);
        c1 += x > r_edge;
        c2 += x > 4;
    }
    UT_CHECK(fabs(c1 - n * p1) < 4 * sqrt(n * p1));
    UT_CHECK(fabs(c2 - n * p2) < 4 * sqrt(n * p2));
}

static const ut_case_t cases[] = {
    UT_CASE(mean_variance_skewness_and_kurtosis_of_a_million_draws_are_within_4_standard_errors),
    UT_CASE(the_kolmogorov_smirnov_distance_to_the_normal_cdf_is_below_its_0_1_percent_point),
    UT_CASE(the_tail_beyond_the_base_and_beyond_4_holds_its_share_of_ten_million_draws),
};
UT_SUITE(suite_normal_stats, "normal_stats", cases);
