/* test_reduced_host.c - the reduced model against a long double reference:
 * fixed points are roots with the right stability and none is missed, the
 * jump at n = 10 is never a root, the saddle-node point to 1e-6 relative
 * (and what happens on either side of it), the map's convergence, the
 * potential, and the stationary mean within its stated bound. Host only.
 *
 * The reference uses the model's own rounded constants (c, v, c/2, 20c as the
 * Q32 values reduced_init derived), so it tests the arithmetic, not the rounding
 * of 0.95 to 2^-31.
 */
#include <math.h>
#include "fixture.h"
#include "reduced/langevin.h"
#include "reduced/normal.h"
#include "reduced/reduced.h"
#include "text/fmt.h"
#include "unit.h"

#define Q32 4294967296.0L

static const prob_t fs[4] = {0, P_001, P_030, RNG_PROB_ONE};

typedef struct {
    long double L2, N, v, A, al;
} ref_t;

static void model(reduced_model_t *m, ref_t *r, uint32_t L, fx_t N, prob_t f)
{
    fixture_reduced(m, L, N, f);
    r->L2 = 2.0L * L;
    r->N = (long double)N / Q32;
    r->v = (long double)m->v / Q32;
    r->A = (long double)m->A / Q32;
    r->al = (long double)m->alpha_low / Q32;
}

static long double alpha_ref(const ref_t *r, long double n)
{
    return n > 10 ? r->A * powl(n, -1.85L) : r->al;
}

static long double drift_ref(const ref_t *r, long double n)
{
    return 2 * r->v * (r->N - n) / (r->L2 - n) - alpha_ref(r, n);
}

static long double fx(fx_t x)
{
    return (long double)x / Q32;
}

UT_TEST(every_fixed_point_is_a_root_to_1e_9_with_the_stability_of_the_signs_around_it_and_none_is_missed)
{
    unsigned fi;
    for (fi = 0; fi < 4; fi++) {
        fx_t N;
        for (N = FX_ONE; N < FX_INT(999); N += FX_INT(73) / 10) {
            reduced_model_t m;
            ref_t r;
            reduced_fp_t fp[REDUCED_FP_MAX];
            unsigned k, i, scan = 0;
            long double prev;
            int x;
            model(&m, &r, 500, N, fs[fi]);
            reduced_fixed_points(&m, fp, &k);
            for (i = 0; i < k; i++) {
                long double n = fx(fp[i].n), gap = 1e-6L;
                if (fp[i].stab == REDUCED_FREE_FLOW) {
                    UT_CHECK(fp[i].n == 0 && drift_ref(&r, 0) <= 1e-9L);
                    continue;
                }
                UT_CHECK(fabsl(drift_ref(&r, n)) < 1e-9L);
                UT_CHECK(fabsl(fx(reduced_drift(&m, fp[i].n))) < 1e-9L);
                if (i > 0 && n - fx(fp[i - 1].n) < 3 * gap)
                    gap = (n - fx(fp[i - 1].n)) / 3;
                if (i + 1 < k && fx(fp[i + 1].n) - n < 3 * gap)
                    gap = (fx(fp[i + 1].n) - n) / 3;
                if (fabsl(n - 10) < 2 * gap)
                    continue; /* the sides would straddle the jump */
                if (fp[i].stab == REDUCED_STABLE)
                    UT_CHECK(drift_ref(&r, n - gap) > 0 && drift_ref(&r, n + gap) < 0);
                else
                    UT_CHECK(drift_ref(&r, n - gap) < 0 && drift_ref(&r, n + gap) > 0);
            }
            /* A scan of D's sign in steps of 1/16 finds no root the list lacks
             * (the step across 10 is the jump, not a root). */
            prev = drift_ref(&r, 0);
            for (x = 1; x <= (int)(r.N * 16); x++) {
                long double n = x / 16.0L, d = drift_ref(&r, n);
                if ((d > 0) != (prev > 0) && !(n > 10 && n - 1 / 16.0L <= 10)) {
                    bool found = false;
                    for (i = 0; i < k; i++)
                        found = found || fabsl(fx(fp[i].n) - n) < 1 / 8.0L;
                    UT_CHECK(found);
                    scan++;
                }
                prev = d;
            }
            UT_CHECK(scan <= k);
        }
    }
}

UT_TEST(a_sign_change_of_the_drift_across_the_jump_at_10_is_never_reported)
{
    unsigned N;
    for (N = 150; N <= 257; N++) {
        reduced_model_t m;
        ref_t r;
        reduced_fp_t fp[REDUCED_FP_MAX];
        unsigned k, i;
        model(&m, &r, 500, FX_INT(N), 0);
        UT_CHECK(drift_ref(&r, 10) < 0 && drift_ref(&r, 10.000001L) > 0);
        reduced_fixed_points(&m, fp, &k);
        for (i = 0; i < k; i++)
            UT_CHECK(fabsl(fx(fp[i].n) - 10) > 0.01L);
    }
}

/* The reference saddle-node point: g'(n) = 0 by bisection, N_c = g(n_c). */
static void saddle_ref(const ref_t *r, long double *Nc, long double *nc)
{
    long double lo = 10, hi = r->L2;
    int i;
    for (i = 0; i < 200; i++) {
        long double mid = (lo + hi) / 2;
        long double h = r->A * powl(mid, -1.85L) * (1 + 1.85L * (r->L2 - mid) / mid) / (2 * r->v);
        if (h > 1)
            lo = mid;
        else
            hi = mid;
    }
    *nc = lo;
    *Nc = lo + r->A * powl(lo, -1.85L) * (r->L2 - lo) / (2 * r->v);
}

UT_TEST(the_saddle_node_point_and_its_n_c_are_within_1e_6_relative_of_the_reference)
{
    static const uint32_t Ls[3] = {100, 500, 1000};
    unsigned fi, li;
    for (fi = 0; fi < 4; fi++)
        for (li = 0; li < 3; li++) {
            reduced_model_t m;
            ref_t r;
            fx_t Nc, nc;
            long double Nr, nr;
            model(&m, &r, Ls[li], FX_INT(2), fs[fi]);
            UT_CHECK(reduced_saddle_node(&m, &Nc, &nc));
            saddle_ref(&r, &Nr, &nr);
            UT_CHECK(fabsl(fx(Nc) / Nr - 1) < 1e-6L);
            UT_CHECK(fabsl(fx(nc) / nr - 1) < 1e-6L);
            UT_CHECK(fx(nc) > 10 && fx(nc) < fx(Nc));
        }
}

static unsigned interior_roots(uint32_t L, fx_t N, prob_t f)
{
    reduced_model_t m;
    ref_t r;
    reduced_fp_t fp[REDUCED_FP_MAX];
    unsigned k, i, n = 0;
    model(&m, &r, L, N, f);
    reduced_fixed_points(&m, fp, &k);
    for (i = 0; i < k; i++)
        n += fp[i].n > FX_INT(10);
    return n;
}

UT_TEST(just_below_the_saddle_node_there_is_no_interior_pair_and_just_above_there_are_two)
{
    unsigned fi;
    for (fi = 0; fi < 4; fi++) {
        reduced_model_t m;
        ref_t r;
        fx_t Nc, nc, d;
        model(&m, &r, 500, FX_INT(2), fs[fi]);
        UT_CHECK(reduced_saddle_node(&m, &Nc, &nc));
        d = Nc / 1000000; /* 1e-6 relative */
        UT_EQ(interior_roots(500, Nc - d, fs[fi]), 0u);
        UT_EQ(interior_roots(500, Nc + d, fs[fi]), 2u);
        UT_EQ(interior_roots(500, Nc + 100 * d, fs[fi]), 2u);
    }
}

/* The map stops where |D| rounds to zero, within 2^-32 / |D'(n*)| of n*
 * (4e-7 at the flattest point here, D' = -5.7e-4), and it gets there at the
 * rate 1 + D'(n*) per step. */
UT_TEST(the_map_started_near_a_stable_fixed_point_converges_to_it)
{
    static const struct {
        uint32_t L;
        unsigned N;
        prob_t f;
    } pts[3] = {{500, 60, 0}, {500, 150, 644245094u}, {100, 35, 0}};
    unsigned i, j, s;
    for (i = 0; i < 3; i++) {
        reduced_model_t m;
        ref_t r;
        reduced_fp_t fp[REDUCED_FP_MAX];
        unsigned k;
        model(&m, &r, pts[i].L, FX_INT(pts[i].N), pts[i].f);
        reduced_fixed_points(&m, fp, &k);
        UT_CHECK(k > 0 && fp[k - 1].stab == REDUCED_STABLE);
        for (s = 0; s < 2; s++) {
            fx_t n = fp[k - 1].n + (s ? FX_INT(2) : -FX_INT(2));
            for (j = 0; j < 100000u; j++)
                n = reduced_map(&m, n);
            UT_CHECK(fabsl(fx(n - fp[k - 1].n)) < 1e-6L);
        }
    }
}

/* The stated bound of reduced.h: D(n) within 2.5e-10 of the drift of the
 * rounded parameters, over the whole of [0, N] (a grid with random offsets,
 * and both sides of 10 and the ends), at points from L = 1 to the largest L,
 * N from just above 1 to just below 2L, the four f and Q above, below or
 * equal to q. The Langevin step's own drift (langevin.c) is checked to be
 * the same value at each n: one step with dt = 1, less its noise. */
#define DRIFT_BOUND 2.5e-10L
#define DRIFT_GRID 1500u

static const prob_t qs[4][2] = {
    {2040109466u, 536870912u}, {536870912u, 2040109466u}, {RNG_PROB_ONE, 0}, {1073741824u, 1073741824u}};

static bool step_drift_is(langevin_t *g, fx_t n, fx_t d)
{
    rng_t r = g->rng;
    fx_t want = langevin_reflect(n + d + fx_mul(g->sdev, normal_draw(&r)), g->m.N);
    g->n = n;
    langevin_run(g, 1);
    return g->n == want;
}

/* The largest |D(n) - reference| over the grid of one parameter point, and
 * whether every Langevin step's drift was reduced_drift's. */
static long double drift_worst(langevin_t *g, const ref_t *r, rng_t *jit, bool *same)
{
    const reduced_model_t *m = &g->m;
    long double worst = 0;
    unsigned i;
    for (i = 0; i < DRIFT_GRID + 6u; i++) {
        fx_t n;
        long double e;
        if (i < DRIFT_GRID)
            n = (fx_t)(((uint64_t)m->N / DRIFT_GRID) * i + rng_next(jit) % ((uint64_t)m->N / DRIFT_GRID));
        else
            n = (fx_t[6]){0, FX_INT(10) - 1, FX_INT(10), FX_INT(10) + 1, m->N - 1, m->N}[i - DRIFT_GRID];
        if (n < 0 || n > m->N)
            continue;
        e = fabsl(fx(reduced_drift(m, n)) - drift_ref(r, fx(n)));
        if (!(e <= worst)) /* NaN too */
            worst = e;
        if (!step_drift_is(g, n, reduced_drift(m, n)))
            *same = false;
    }
    return worst;
}

UT_TEST(the_drift_is_within_its_stated_bound_of_the_exact_formula_over_all_n_and_parameters)
{
    static const uint32_t Ls[7] = {1, 2, 7, 60, 500, 4096, REDUCED_L_MAX};
    static const unsigned Nq[5] = {1, 37, 500, 900, 999}; /* N = 2L Nq / 1000 */
    rng_t jit;
    langevin_t g;
    long double worst = 0;
    unsigned a, b, c, d, points = 0;
    bool same = true;
    rng_seed(&jit, 7);
    for (a = 0; a < 7; a++)
        for (b = 0; b < 5; b++)
            for (c = 0; c < 4; c++)
                for (d = 0; d < 4; d++) {
                    langevin_params_t p;
                    ref_t r;
                    long double w;
                    langevin_params_default(&p);
                    p.model.L = Ls[a];
                    p.model.N = (fx_t)((uint64_t)FX_INT(2u * Ls[a]) / 1000u * Nq[b]);
                    if (p.model.N < FX_ONE)
                        p.model.N = FX_ONE + (Ls[a] > 1u ? FX_ONE / 3 : 0);
                    p.model.f = fs[c];
                    p.model.Q = qs[d][0];
                    p.model.q = qs[d][1];
                    if (langevin_init(&g, &p) != 0) {
                        UT_FAIL("langevin_init refused a parameter point");
                        return;
                    }
                    r.L2 = 2.0L * Ls[a];
                    r.N = fx(g.m.N);
                    r.v = fx(g.m.v);
                    r.A = fx((fx_t)g.m.A);
                    r.al = fx(g.m.alpha_low);
                    w = drift_worst(&g, &r, &jit, &same);
                    if (!(w <= worst))
                        worst = w;
                    points++;
                }
    fmt_str(ut_out(), "# worst |D - exact| over ");
    fmt_u64(ut_out(), points);
    fmt_str(ut_out(), " parameter points: ");
    fmt_ratio(ut_out(), (uint64_t)(worst * 1e15L + 0.5L), 1000u, 3);
    fmt_str(ut_out(), "e-12\n");
    UT_CHECK(worst <= DRIFT_BOUND); /* false for NaN */
    UT_CHECK(same);
}

/* U(n) in closed form, with the model's constants. */
static long double potential_ref(const ref_t *r, long double n)
{
    long double a = n <= 10 ? r->al * n
                            : 10 * r->al + r->A / 0.85L * (powl(10, -0.85L) - powl(n, -0.85L));
    return 2 * r->v * (n + (r->L2 - r->N) * log1pl(-n / r->L2)) - a;
}

UT_TEST(the_potential_is_within_2_to_the_minus_37_of_the_closed_form)
{
    unsigned fi, i;
    for (fi = 0; fi < 4; fi++) {
        reduced_model_t m;
        ref_t r;
        model(&m, &r, 500, FX_INT(300), fs[fi]);
        for (i = 0; i <= 3000; i++) {
            fx_t n = (fx_t)i * FX_ONE / 10 - (fx_t)i * 7919; /* off the grid, up to N */
            long double u = (long double)reduced_potential_q40(&m, n) / 1099511627776.0L;
            UT_CHECK(fabsl(u - potential_ref(&r, fx(n))) < 7.3e-12L); /* 2^-37 */
        }
    }
}

/* The stationary mean by Simpson's rule in long double, h about 2^-10 on
 * each piece: its error, (h / scale)^4 / 180 with scale = Gamma / |D| at
 * least 0.1, is below 1e-10 relative, far below the bounds checked. */
static long double stationary_ref(const ref_t *r, long double gamma)
{
    long double ends[3] = {0, r->N < 10 ? r->N : 10, r->N}, umax = -1e300L, s0 = 0, s1 = 0;
    int piece, pass;
    for (pass = 0; pass < 2; pass++)
        for (piece = 0; piece < (r->N > 10 ? 2 : 1); piece++) {
            long double a = ends[piece], b = ends[piece + 1];
            long m = (long)ceill((b - a) * 1024 / 2) * 2, j;
            for (j = 0; j <= m; j++) {
                long double x = a + (b - a) * j / m, u = potential_ref(r, x);
                long double w = (j == 0 || j == m ? 1 : j % 2 ? 4 : 2) * (b - a) / m;
                if (pass == 0) {
                    if (u > umax)
                        umax = u;
                } else {
                    long double p = expl((u - umax) / gamma);
                    s0 += w * p;
                    s1 += w * x * p;
                }
            }
        }
    return s1 / s0;
}

UT_TEST(the_stationary_mean_is_within_its_stated_bound_of_a_fine_long_double_quadrature)
{
    static const struct {
        uint32_t L;
        unsigned N;
        prob_t f;
        uint64_t gamma_e9;
    } pts[5] = {{500, 100, 0, 245000000u},         {500, 60, 644245094u, 245000000u},
                {100, 35, 0, 2000000000u},          {500, 20, RNG_PROB_ONE, 245000000u},
                {50, 7, 644245094u, 1000000000u}};
    unsigned i;
    for (i = 0; i < 5; i++) {
        reduced_model_t m;
        ref_t r;
        reduced_stat_t st;
        long double ref;
        model(&m, &r, pts[i].L, FX_INT(pts[i].N), pts[i].f);
        UT_CHECK(reduced_stationary(&m, fx_from_e9(pts[i].gamma_e9), &st) == 0);
        /* The reference with Gamma as fx rounds it. */
        ref = stationary_ref(&r, (long double)fx_from_e9(pts[i].gamma_e9) / Q32);
        UT_CHECK(fabsl(fx(st.n_bar) - ref) <= fx(st.err));
        UT_CHECK(fx(st.err) < 1e-6L);
        UT_CHECK(fabsl(fx(st.J) - r.v * (r.N - ref) / r.L2) < 1e-9L);
    }
}

static const ut_case_t cases[] = {
    UT_CASE(every_fixed_point_is_a_root_to_1e_9_with_the_stability_of_the_signs_around_it_and_none_is_missed),
    UT_CASE(a_sign_change_of_the_drift_across_the_jump_at_10_is_never_reported),
    UT_CASE(the_saddle_node_point_and_its_n_c_are_within_1e_6_relative_of_the_reference),
    UT_CASE(just_below_the_saddle_node_there_is_no_interior_pair_and_just_above_there_are_two),
    UT_CASE(the_map_started_near_a_stable_fixed_point_converges_to_it),
    UT_CASE(the_potential_is_within_2_to_the_minus_37_of_the_closed_form),
    UT_CASE(the_stationary_mean_is_within_its_stated_bound_of_a_fine_long_double_quadrature),
    UT_CASE(the_drift_is_within_its_stated_bound_of_the_exact_formula_over_all_n_and_parameters),
};
UT_SUITE(suite_reduced_host, "reduced_host", cases);
