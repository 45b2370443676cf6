/* test_fx.c - the fixed-point arithmetic, exactly: the 128-bit
 * primitives against each other and against their definitions, the exact
 * cases of each function, and golden values that every target must reproduce
 * bit for bit (computed once on the host). Integers only, so the suite runs on
 * the boards too; test_fx_libm.c measures the accuracy against libm. */
#include <stddef.h>
#include "reduced/fx.h"
#include "base/rng.h"
#include "unit.h"

static uint64_t next64(rng_t *r)
{
    uint64_t h = rng_next(r);
    return (h << 32) | rng_next(r);
}

/* A random operand with a random number of significant bits, so that small
 * and large values both occur. */
static uint64_t operand(rng_t *r)
{
    uint64_t x = next64(r);
    return x >> (rng_next(r) & 63u);
}

UT_TEST(the_portable_128_bit_product_matches_the_native_one_and_its_low_word)
{
    rng_t r;
    unsigned i;
    fx_u128_t p, q;
    rng_seed(&r, 11);
    for (i = 0; i < 1000; i++) {
        uint64_t a = operand(&r), b = operand(&r);
        fx_umul128(a, b, &p);
        fx_umul128_portable(a, b, &q);
        UT_EQ(p.hi, q.hi);
        UT_EQ(p.lo, q.lo);
        UT_EQ(p.lo, a * b);
    }
    fx_umul128_portable(UINT64_MAX, UINT64_MAX, &p); /* (2^64 - 1)^2 */
    UT_EQ(p.hi, UINT64_MAX - 1u);
    UT_EQ(p.lo, 1u);
}

UT_TEST(the_portable_128_by_64_division_matches_the_native_one_and_n_equals_q_d_plus_r)
{
    rng_t r;
    unsigned i;
    rng_seed(&r, 12);
    for (i = 0; i < 1000; i++) {
        fx_u128_t n, back;
        uint64_t d = operand(&r) | 1u, q, q2, rem, rem2;
        n.hi = d > 1u ? next64(&r) % d : 0u;
        n.lo = next64(&r);
        if (i == 0) { /* the largest quotient */
            d = UINT64_MAX;
            n.hi = d - 1u;
            n.lo = UINT64_MAX;
        }
        q = fx_udiv128(&n, d, &rem);
        q2 = fx_udiv128_portable(&n, d, &rem2);
        UT_EQ(q, q2);
        UT_EQ(rem, rem2);
        UT_CHECK(rem < d);
        fx_umul128(q, d, &back);
        fx_u128_add64(&back, rem);
        UT_EQ(back.hi, n.hi);
        UT_EQ(back.lo, n.lo);
    }
}

UT_TEST(signed_products_round_or_floor_alike_on_the_native_and_portable_paths)
{
    static const unsigned ks[3] = {32, 57, 62};
    rng_t r;
    unsigned i, j;
    rng_seed(&r, 13);
    for (i = 0; i < 600; i++) {
        unsigned k = ks[i % 3u];
        /* |a|, |b| < 2^((126 - k) / 2 + k / 2) keeps |a b| / 2^k below 2^62. */
        uint64_t lim = UINT64_C(1) << (31u + k / 2u);
        int64_t a = (int64_t)(next64(&r) % lim), b = (int64_t)(next64(&r) % lim);
        if (rng_next(&r) & 1u)
            a = -a;
        if (rng_next(&r) & 1u)
            b = -b;
        for (j = 0; j < 2; j++)
            UT_EQ_INT(fx_smul(a, b, k, j == 1u), fx_smul_portable(a, b, k, j == 1u));
    }
    /* Ties go up; the floor goes down. */
    UT_EQ_INT(fx_smul(1, 1, 1, true), 1);
    UT_EQ_INT(fx_smul(-1, 1, 1, true), 0);
    UT_EQ_INT(fx_smul(-1, 1, 1, false), -1);
    UT_EQ_INT(fx_smul(-3, 1, 1, true), -1);
    UT_EQ_INT(fx_mul(FX_INT(3), FX_INT(-5)), FX_INT(-15));
    UT_EQ_INT(fx_mul(FX_ONE / 2, 1), 1);
    UT_EQ_INT(fx_mul(-(FX_ONE / 2), 1), 0);
}

UT_TEST(quotients_and_decimals_are_correctly_rounded)
{
    UT_EQ_INT(fx_div(FX_ONE, FX_INT(3)), 1431655765);  /* 2^32 / 3 = 1431655765.33 */
    UT_EQ_INT(fx_div(FX_INT(2), FX_INT(3)), 2863311531); /* 2863311530.67 */
    UT_EQ_INT(fx_div(FX_INT(7), FX_INT(2)), FX_INT(7) / 2);
    UT_EQ(fx_muldiv(3, 5, 2), 8u); /* 7.5 rounds up */
    UT_EQ(fx_muldiv(UINT64_MAX, UINT64_MAX, UINT64_MAX), UINT64_MAX);
    UT_EQ_INT(fx_from_e9(245000000u), 1052266988); /* 0.245 * 2^32 = 1052266987.52 */
    UT_EQ_INT(fx_from_e9(1000000000u), FX_ONE);
    UT_EQ_INT(fx_from_e9(50000000u), 214748365);   /* 0.05: 214748364.8 */
}

UT_TEST(the_square_root_is_the_nearest_q32_value)
{
    static const fx_t xs[] = {1, 2, 3, 4294967, FX_ONE, 2 * FX_ONE, FX_INT(490), FX_INT(2000000000),
                              INT64_MAX};
    rng_t r;
    unsigned i;
    rng_seed(&r, 14);
    for (i = 0; i < 200; i++) {
        fx_t x = i < sizeof xs / sizeof xs[0] ? xs[i] : (fx_t)((operand(&r) >> 1) | 1u);
        uint64_t s = (uint64_t)fx_sqrt(x);
        fx_u128_t X, lo, hi;
        X.hi = (uint64_t)x >> 32;
        X.lo = (uint64_t)x << 32;
        /* s is nearest to sqrt(X) iff s^2 - s < X <= s^2 + s (X is whole). */
        fx_umul128(s, s, &hi);
        lo = hi;
        fx_u128_add64(&hi, s);
        lo.hi -= lo.lo < s;
        lo.lo -= s;
        UT_CHECK(fx_u128_lt(&lo, &X));
        UT_CHECK(!fx_u128_lt(&hi, &X));
    }
    UT_EQ_INT(fx_sqrt(0), 0);
    UT_EQ_INT(fx_sqrt(FX_INT(9)), FX_INT(3));
}

UT_TEST(log2_of_powers_of_two_and_exp2_of_whole_numbers_are_exact)
{
    int i, e;
    for (i = 0; i < 64; i++) {
        UT_EQ_INT(fx_log2_q57(UINT64_C(1) << i), (int64_t)(i - 32) * ((int64_t)1 << 57));
        UT_EQ_INT(fx_log2(UINT64_C(1) << i), FX_INT(i - 32));
    }
    for (i = -40; i <= 40; i++) {
        UT_EQ(fx_exp2_m((int64_t)i * ((int64_t)1 << 57), &e), UINT64_C(1) << 63);
        UT_EQ_INT(e, i);
    }
    UT_EQ_INT(fx_log2_q57(0), INT64_MIN);
}

UT_TEST(exp2_undoes_log2_to_within_two_units_of_2_to_the_minus_55)
{
    rng_t r;
    unsigned i;
    rng_seed(&r, 15);
    for (i = 0; i < 200; i++) {
        uint64_t x = (operand(&r) >> 9) | 1u, back; /* below 2^55 */
        int e;
        uint64_t m = fx_exp2_m(fx_log2_q57(x), &e);
        unsigned k = 64u - fx_clz64(x);
        /* x and the round trip, both scaled to 55 significant bits. */
        back = fx_m_to_fixed(m, e, 32u + 55u - k);
        {
            uint64_t want = x << (55u - k);
            uint64_t diff = back > want ? back - want : want - back;
            UT_CHECK(diff <= 2u);
        }
    }
}

UT_TEST(log_exp_and_power_give_the_golden_bits_on_every_target)
{
    int e;
    uint64_t m;
    UT_EQ_INT(fx_log2_q57(UINT64_C(3) << 32), INT64_C(228417168884608271));
    UT_EQ_INT(fx_log2_q57((UINT64_C(10) << 32) + 12345u), INT64_C(478740351929832439));
    UT_EQ_INT(fx_ln_q57(30064771u), INT64_C(-715077244447805021));
    m = fx_pow_m(UINT64_C(10) << 32, FX_Q57(-37, 20), &e); /* 10^-1.85 */
    UT_EQ(m, UINT64_C(16676299891303701954));
    UT_EQ_INT(e, -7);
    m = fx_pow_m(UINT64_C(12345678901), FX_Q57(-37, 20), &e);
    UT_EQ(m, UINT64_C(10462916256311730733));
    UT_EQ_INT(e, -3);
    m = fx_exp_m(-FX_Q57(7, 3), &e);
    UT_EQ(m, UINT64_C(14310536588149337376));
    UT_EQ_INT(e, -4);
    m = fx_exp2_m(FX_Q57(-37, 20) * 5, &e);
    UT_EQ(m, UINT64_C(15511800964685065022));
    UT_EQ_INT(e, -10);
    UT_EQ_INT(fx_sqrt(2 * FX_ONE), 6074001000);
    UT_EQ_INT(fx_sqrt(fx_from_e9(490000000u)), 3006477107);
}

UT_TEST(scaling_by_a_mantissa_and_exponent_rounds_once_and_saturates)
{
    /* m = 2^63 stands for 2^e. */
    const uint64_t one = UINT64_C(1) << 63;
    UT_EQ_INT(fx_mul_m(FX_INT(3), one, 0), FX_INT(3));
    UT_EQ_INT(fx_mul_m(FX_INT(3), one, -1), FX_INT(3) / 2);
    UT_EQ_INT(fx_mul_m(3, one, -1), 2); /* 1.5 rounds up */
    UT_EQ_INT(fx_mul_m(3, one, -2), 1); /* 0.75 */
    UT_EQ_INT(fx_mul_m(FX_INT(3), one, 40), INT64_MAX);
    UT_EQ_INT(fx_mul_m(FX_INT(3), one, -100), 0);
    UT_EQ(fx_m_to_fixed(one, 0, 32), (uint64_t)FX_ONE);
    UT_EQ(fx_m_to_fixed(one, -33, 32), 1u); /* 2^-33 in Q32 is a half: up */
    UT_EQ(fx_m_to_fixed(one, 40, 32), UINT64_MAX);
}

UT_TEST(shifts_sums_and_comparisons_of_128_bit_values_carry_across_the_words)
{
    fx_u128_t a, b, c;
    a.hi = 0;
    a.lo = UINT64_MAX;
    b.hi = 0;
    b.lo = 1;
    fx_u128_add(&c, &a, &b);
    UT_EQ(c.hi, 1u);
    UT_EQ(c.lo, 0u);
    fx_u128_sub(&c, &c, &b);
    UT_EQ(c.hi, 0u);
    UT_EQ(c.lo, UINT64_MAX);
    fx_u128_shl(&c, &b, 100);
    UT_EQ(c.hi, UINT64_C(1) << 36);
    fx_u128_shr(&c, &c, 99);
    UT_EQ(c.lo, 2u);
    UT_CHECK(fx_u128_lt(&b, &a));
    UT_CHECK(!fx_u128_lt(&a, &a));
    a.hi = 5;
    a.lo = UINT64_C(1) << 63;
    UT_EQ(fx_u128_round_shr(&a, 64), 6u);
    UT_EQ(fx_u128_round_shr(&a, 65), 3u);
    UT_EQ(fx_clz64(1), 63u);
    UT_EQ(fx_clz64(0), 64u);
}

static const ut_case_t cases[] = {
    UT_CASE(the_portable_128_bit_product_matches_the_native_one_and_its_low_word),
    UT_CASE(the_portable_128_by_64_division_matches_the_native_one_and_n_equals_q_d_plus_r),
    UT_CASE(signed_products_round_or_floor_alike_on_the_native_and_portable_paths),
    UT_CASE(quotients_and_decimals_are_correctly_rounded),
    UT_CASE(the_square_root_is_the_nearest_q32_value),
    UT_CASE(log2_of_powers_of_two_and_exp2_of_whole_numbers_are_exact),
    UT_CASE(exp2_undoes_log2_to_within_two_units_of_2_to_the_minus_55),
    UT_CASE(log_exp_and_power_give_the_golden_bits_on_every_target),
    UT_CASE(scaling_by_a_mantissa_and_exponent_rounds_once_and_saturates),
    UT_CASE(shifts_sums_and_comparisons_of_128_bit_values_carry_across_the_words),
};
UT_SUITE(suite_fx, "fx", cases);
