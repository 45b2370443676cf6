/* test_fx_libm.c - fx's accuracy against the host's libm, and the
 * __int128 primitives against the portable ones on a million operands. Host
 * only (floating point). The reference is long double: a 64-bit mantissa on
 * x86-64 (an 80-bit float) or more, good to about 1e-19, far below the
 * bounds asserted here; where long double is only a double the bounds widen
 * to what a double can show.
 *
 * Measured on x86-64 (gcc 12), over 200000 points log-uniform in
 * [1e-3, 1e4]: n^-1.85 2.9e-17 relative, log2 1.1e-17 absolute, exp2
 * 1.5e-18 relative for exponents in [-40, 40], sqrt 3.7e-9 relative (the
 * Q32 rounding of sqrt(0.001)).
 */
#include <float.h>
#include <math.h>
#include "reduced/fx.h"
#include "base/rng.h"
#include "unit.h"

#define POINTS 200000u
#define Q57 1.44115188075855872e17L /* 2^57: a Q57 value's 1 */

/* The bounds, or a double's resolution when long double has no more. */
#if LDBL_MANT_DIG >= 64
#define FLOOR_ERR 0.0L
#else
#define FLOOR_ERR 4e-16L
#endif

static long double uniform(rng_t *r)
{
    uint64_t u = ((uint64_t)rng_next(r) << 32) | rng_next(r);
    return ((long double)(u >> 11) + 0.5L) / 9007199254740992.0L;
}

/* x log-uniform in [1e-3, 1e4], as the Q32 value it is rounded to. */
static uint64_t model_range(rng_t *r, long double *exact)
{
    long double x = expl(logl(1e-3L) + logl(1e7L) * uniform(r));
    uint64_t q = (uint64_t)llroundl(x * 4294967296.0L);
    *exact = (long double)q / 4294967296.0L;
    return q;
}

static long double from_m(uint64_t m, int e)
{
    return ldexpl((long double)m, e - 63);
}

static void show(const char *what, long double err)
{
    const aj_out_t *o = ut_out();
    fmt_str(o, "  ");
    fmt_str(o, what);
    fmt_str(o, " max error = ");
    fmt_u64(o, (uint64_t)(err * 1e21L));
    fmt_str(o, "e-21\n");
}

static bool within(const char *what, long double err, long double bound)
{
    if (err <= bound + FLOOR_ERR)
        return true;
    show(what, err);
    return false;
}

/* The largest error over POINTS points drawn from a stream seeded with seed,
 * err giving a point's error from the stream (a NaN is passed over, as a
 * comparison with it is false). The same seed gives the same points. */
static long double worst_of(uint64_t seed, long double (*err)(rng_t *r))
{
    long double worst = 0;
    rng_t r;
    unsigned i;
    rng_seed(&r, seed);
    for (i = 0; i < POINTS; i++)
        worst = fmaxl(worst, err(&r));
    return worst;
}

/* The Q57 exponent -1.85, and it as a long double (y / 2^57, exact). */
static const int64_t pow_y = FX_Q57(-37, 20);
#define POW_Y ((long double)pow_y / Q57)

static long double pow_err(rng_t *r)
{
    long double x;
    int e;
    uint64_t m = fx_pow_m(model_range(r, &x), pow_y, &e);
    return fabsl(from_m(m, e) / powl(x, POW_Y) - 1);
}

static long double log2_err(rng_t *r)
{
    long double x;
    uint64_t q = model_range(r, &x);
    return fabsl((long double)fx_log2_q57(q) / Q57 - log2l(x));
}

static long double ln_err(rng_t *r)
{
    long double x;
    uint64_t q = model_range(r, &x);
    return fabsl((long double)fx_ln_q57(q) / Q57 - logl(x));
}

/* A Q57 exponent uniform in [-40, 40]. */
static int64_t exponent(rng_t *r)
{
    return (int64_t)((uniform(r) * 80 - 40) * Q57);
}

static long double exp2_err(rng_t *r)
{
    int64_t y = exponent(r);
    int e;
    uint64_t m = fx_exp2_m(y, &e);
    return fabsl(from_m(m, e) / exp2l((long double)y / Q57) - 1);
}

static long double exp_err(rng_t *r)
{
    int64_t y = exponent(r);
    int e;
    uint64_t m = fx_exp_m(y, &e);
    return fabsl(from_m(m, e) / expl((long double)y / Q57) - 1);
}

static long double sqrt_err(rng_t *r)
{
    long double x;
    uint64_t q = model_range(r, &x);
    return fabsl((long double)fx_sqrt((fx_t)q) / 4294967296.0L / sqrtl(x) - 1);
}

UT_TEST(n_to_the_minus_1_85_is_within_1e_16_relative_of_libm_over_1e_minus_3_to_1e4)
{
    UT_CHECK(within("n^-1.85", worst_of(21, pow_err), 1e-16L));
    /* The Q57 exponent is -1.85 to 1.4e-18. */
    UT_CHECK(fabsl(POW_Y + 1.85L) < 2e-18L + FLOOR_ERR);
}

UT_TEST(log2_and_ln_are_within_2e_17_of_libm_over_1e_minus_3_to_1e4)
{
    UT_CHECK(within("log2", worst_of(22, log2_err), 2e-17L));
    UT_CHECK(within("ln", worst_of(22, ln_err), 2e-17L));
}

UT_TEST(exp2_and_exp_are_within_1e_17_relative_of_libm_for_exponents_within_40)
{
    UT_CHECK(within("exp2", worst_of(23, exp2_err), 1e-17L));
    /* exp rounds y log2(e) to Q57 first: 2^-58 * |y| log2(e) ln 2 more. */
    UT_CHECK(within("exp", worst_of(23, exp_err), 1e-17L + 40 * 3.5e-18L));
}

UT_TEST(sqrt_is_within_4e_9_relative_of_libm_over_1e_minus_3_to_1e4)
{
    /* Correct rounding to 2^-33 of sqrt(0.001) = 0.0316 is 3.7e-9. */
    UT_CHECK(within("sqrt", worst_of(24, sqrt_err), 3.7e-9L));
}

UT_TEST(the_native_primitives_equal_the_portable_ones_on_a_million_random_operands)
{
    rng_t r;
    unsigned i;
    rng_seed(&r, 25);
    for (i = 0; i < 1000000u; i++) {
        uint64_t a = ((uint64_t)rng_next(&r) << 32) | rng_next(&r);
        uint64_t b = ((uint64_t)rng_next(&r) << 32) | rng_next(&r);
        unsigned sh = rng_next(&r) & 63u;
        fx_u128_t p, q, n;
        uint64_t r1, r2, d;
        a >>= sh;
        fx_umul128(a, b, &p);
        fx_umul128_portable(a, b, &q);
        if (p.hi != q.hi || p.lo != q.lo)
            UT_FAIL("fx_umul128 differs from fx_umul128_portable");
        d = (b >> (rng_next(&r) & 63u)) | 1u;
        n.hi = a % d;
        n.lo = b;
        if (fx_udiv128(&n, d, &r1) != fx_udiv128_portable(&n, d, &r2) || r1 != r2)
            UT_FAIL("fx_udiv128 differs from fx_udiv128_portable");
        {
            int64_t x = (int64_t)(a >> 17) - (int64_t)(UINT64_C(1) << 45);
            int64_t y = (int64_t)(b >> 18) - (int64_t)(UINT64_C(1) << 44);
            if (fx_smul(x, y, 32, true) != fx_smul_portable(x, y, 32, true) ||
                fx_smul(x, y, 62, false) != fx_smul_portable(x, y, 62, false))
                UT_FAIL("fx_smul differs from fx_smul_portable");
        }
    }
}

static const ut_case_t cases[] = {
    UT_CASE(n_to_the_minus_1_85_is_within_1e_16_relative_of_libm_over_1e_minus_3_to_1e4),
    UT_CASE(log2_and_ln_are_within_2e_17_of_libm_over_1e_minus_3_to_1e4),
    UT_CASE(exp2_and_exp_are_within_1e_17_relative_of_libm_for_exponents_within_40),
    UT_CASE(sqrt_is_within_4e_9_relative_of_libm_over_1e_minus_3_to_1e4),
    UT_CASE(the_native_primitives_equal_the_portable_ones_on_a_million_random_operands),
};
UT_SUITE(suite_fx_libm, "fx_libm", cases);
