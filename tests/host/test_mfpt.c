/* test_mfpt.c - the mean first-passage times of cli/mfpt.c against answers
 * found another way. Host only (doubles, libm; about a second).
 *
 * (a) The paper's model: the double integral T = (1/Gamma) int dy int dz
 *     e^((U(z) - U(y)) / Gamma) by nested Gauss-Legendre quadrature (20
 *     points on panels of at most 1/2, split at n = 10), U from its closed
 *     form in doubles (reduced.h) with c and v of the parameters as they run.
 *     That quadrature is good to about 1e-12 relative; mfpt must be within
 *     its own stated bound of it, and the bound must be small.
 * (b) Closed forms, through tables (cli/mfpt_table.h): a flat potential,
 *     T = (b^2 - a^2) / (2 Gamma) upward from the wall at 0; a constant drift
 *     d, J(y) = (1 - e^(-d y / Gamma)) / d; and a linear drift k (m - n), the
 *     inner integral an error function, the outer by Gauss-Legendre.
 */
#include <math.h>
#include "mfpt.h"
#include "mfpt_reduced.h"
#include "mfpt_table.h"
#include "unit.h"

#define GL_POINTS 20
#define PANEL 0.5
#define PI 3.14159265358979323846

static double gl_x[GL_POINTS], gl_w[GL_POINTS];

/* Gauss-Legendre nodes and weights on [-1, 1], by Newton's method on P_n. */
static void gl_init(void)
{
    unsigned i, it, k;
    if (gl_w[0] > 0)
        return;
    for (i = 0; i < GL_POINTS; i++) {
        double x = cos(PI * (i + 0.75) / (GL_POINTS + 0.5)), dp = 1;
        for (it = 0; it < 100; it++) {
            double p0 = 1, p1 = x, dx;
            for (k = 2; k <= GL_POINTS; k++) {
                double p2 = ((2.0 * k - 1) * x * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = GL_POINTS * (x * p1 - p0) / (x * x - 1);
            dx = p1 / dp;
            x -= dx;
            if (fabs(dx) < 1e-16)
                break;
        }
        gl_x[i] = x;
        gl_w[i] = 2 / ((1 - x * x) * dp * dp);
    }
}

typedef double (*fn1)(const void *ctx, double x);

/* int_a^b f, in panels of at most PANEL, none across `cut` (a kink). */
static double gl(fn1 f, const void *ctx, double a, double b, double cut)
{
    double s = 0, lo = a;
    gl_init();
    while (lo < b) {
        double end = lo < cut && cut < b ? cut : b;
        unsigned np = (unsigned)ceil((end - lo) / PANEL), j, i;
        for (j = 0; j < np; j++) {
            double p0 = lo + (end - lo) * j / np, p1 = lo + (end - lo) * (j + 1) / np;
            for (i = 0; i < GL_POINTS; i++)
                s += gl_w[i] * (p1 - p0) / 2 * f(ctx, (p0 + p1) / 2 + (p1 - p0) / 2 * gl_x[i]);
        }
        lo = end;
    }
    return s;
}

/* ---- (a) the paper's model -------------------------------------------------- */

typedef struct {
    double L2, N, c, v, gamma;
    double y; /* the outer variable, for the inner integrand */
    bool down;
} paper_t;

/* U(n) = 2v [n + (2L - N) ln(1 - n / 2L)] - A(n), reduced.h's closed form. */
static double U(const paper_t *p, double n)
{
    double A = n <= 10 ? p->c * n / 2
                       : 5 * p->c + 400 * p->c / 17 * (pow(10, -0.85) - pow(n, -0.85));
    return 2 * p->v * (n + (p->L2 - p->N) * log1p(-n / p->L2)) - A;
}

static double inner_f(const void *ctx, double z)
{
    const paper_t *p = ctx;
    return exp((U(p, z) - U(p, p->y)) / p->gamma);
}

static double outer_f(const void *ctx, double y)
{
    paper_t p = *(const paper_t *)ctx;
    p.y = y;
    return (p.down ? gl(inner_f, &p, y, p.N, 10) : gl(inner_f, &p, 0, y, 10)) / p.gamma;
}

/* mfpt's T from `from` to `to` at (L, N, f, Gamma), against the quadrature. */
static bool paper_agrees(uint32_t L, unsigned N, prob_t f, double gamma, double from, double to)
{
    reduced_params_t rp;
    reduced_model_t m;
    mfpt_reduced_t r;
    mfpt_model_t d;
    mfpt_t t;
    paper_t p;
    double Q, q, T;
    reduced_params_default(&rp);
    rp.L = L;
    rp.N = FX_INT(N);
    rp.f = f;
    if (reduced_init(&m, &rp) != 0)
        return false;
    mfpt_reduced(&r, &m, gamma, &d);
    if (mfpt_time(&d, from, to, &t) != 0)
        return false;
    Q = rp.Q / 2147483648.0;
    q = rp.q / 2147483648.0;
    p.c = q + (Q - q) * pow(1 - f / 2147483648.0, 3);
    p.v = f == 0 ? Q : q;
    p.L2 = 2.0 * L;
    p.N = N;
    p.gamma = gamma;
    p.down = from > to;
    T = p.down ? gl(outer_f, &p, to, from, 10) : gl(outer_f, &p, from, to, 10);
    if (fabs(t.T - T) <= t.err + 1e-11 * T && t.err < 1e-6 * T)
        return true;
    fmt_str(ut_out(), "  mfpt and the quadrature differ beyond the bound\n");
    return false;
}

UT_TEST(at_l_500_f_0_n_75_both_times_match_a_nested_gauss_legendre_quadrature)
{
    /* the paper's scale: T_free about 1.9e7, T_jam about 2.5e5 */
    UT_CHECK(paper_agrees(500, 75, 0, 0.245, 25, 56.25));
    UT_CHECK(paper_agrees(500, 75, 0, 0.245, 56.25, 25));
}

UT_TEST(at_l_500_f_1_n_200_and_at_a_low_n_across_the_jump_at_10_the_times_match)
{
    UT_CHECK(paper_agrees(500, 200, RNG_PROB_ONE, 0.245, 200.0 / 3, 150));
    UT_CHECK(paper_agrees(500, 200, RNG_PROB_ONE, 0.245, 150, 200.0 / 3));
    /* both levels on either side of the jump of alpha */
    UT_CHECK(paper_agrees(100, 24, 0, 1, 8, 18));
    UT_CHECK(paper_agrees(100, 24, 0, 1, 18, 8));
}

/* ---- (b) closed forms through tables ----------------------------------------- */

static mfpt_table_t tab;

/* A table of D(n) = d0 + d1 n at n = 0, 1, ..., N, Gamma constant. */
static void linear_table(double N, double d0, double d1, double gamma, mfpt_model_t *m)
{
    unsigned i;
    tab.rows = (unsigned)N + 1u;
    tab.gamma = gamma;
    for (i = 0; i < tab.rows; i++) {
        tab.n[i] = i;
        tab.D[i] = d0 + d1 * i;
        tab.G[i] = gamma;
    }
    mfpt_table_model(&tab, N, m);
}

static bool close_to(const mfpt_model_t *m, double from, double to, double want, double tol)
{
    mfpt_t t;
    if (mfpt_time(m, from, to, &t) != 0)
        return false;
    if (fabs(t.T - want) <= t.err + tol * want && t.err < 1e-7 * want)
        return true;
    fmt_str(ut_out(), "  mfpt is off the closed form\n");
    return false;
}

UT_TEST(with_a_flat_potential_t_is_the_difference_of_squares_over_two_gamma)
{
    mfpt_model_t m;
    linear_table(30, 0, 0, 0.5, &m);
    UT_CHECK(close_to(&m, 10, 22.5, (22.5 * 22.5 - 10 * 10) / (2 * 0.5), 1e-13));
    UT_CHECK(close_to(&m, 22.5, 10, (20.0 * 20.0 - 7.5 * 7.5) / (2 * 0.5), 1e-13));
    UT_CHECK(close_to(&m, 0, 30, 30.0 * 30.0 / (2 * 0.5), 1e-13));
}

/* Upward T with a constant drift d from the wall at 0, and downward from N. */
static double const_up(double d, double g, double a, double b)
{
    return (b - a) / d + g / (d * d) * (exp(-d * b / g) - exp(-d * a / g));
}

static double const_down(double d, double g, double N, double a, double b)
{
    return g / (d * d) * (exp(d * (N - b) / g) - exp(d * (N - a) / g)) - (a - b) / d;
}

UT_TEST(with_a_constant_drift_the_times_are_the_closed_forms_with_exponentials)
{
    mfpt_model_t m;
    linear_table(40, -0.25, 0, 0.8, &m); /* against the climb: T grows like e^(d b / Gamma) */
    UT_CHECK(close_to(&m, 12, 30, const_up(-0.25, 0.8, 12, 30), 1e-12));
    UT_CHECK(close_to(&m, 30, 12, const_down(-0.25, 0.8, 40, 30, 12), 1e-12));
    linear_table(40, 0.3, 0, 1.5, &m);
    UT_CHECK(close_to(&m, 5, 33, const_up(0.3, 1.5, 5, 33), 1e-12));
    UT_CHECK(close_to(&m, 33, 5, const_down(0.3, 1.5, 40, 33, 5), 1e-12));
}

typedef struct {
    double k, mu, g, N;
    bool down;
} ou_t;

/* e^(-Phi(y)) int e^Phi / Gamma for D = k (mu - n): Phi = -(k / 2 Gamma)(n - mu)^2
 * up to a constant, so the inner integral is an error function. */
static double ou_J(const void *ctx, double y)
{
    const ou_t *o = ctx;
    double s = sqrt(2 * o->g / o->k), e = o->down ? erf((o->N - o->mu) / s) - erf((y - o->mu) / s)
                                                  : erf((y - o->mu) / s) - erf(-o->mu / s);
    return exp((y - o->mu) * (y - o->mu) / (s * s)) * sqrt(PI) * s / 2 * e / o->g;
}

UT_TEST(with_a_linear_drift_the_times_match_the_error_function_form)
{
    mfpt_model_t m;
    ou_t o = {0.1, 20, 1, 40, false};
    linear_table(40, 0.1 * 20, -0.1, 1, &m);
    UT_CHECK(close_to(&m, 20, 29, gl(ou_J, &o, 20, 29, -1), 1e-11));
    o.down = true;
    UT_CHECK(close_to(&m, 20, 11, gl(ou_J, &o, 11, 20, -1), 1e-11));
}

static const ut_case_t cases[] = {
    UT_CASE(at_l_500_f_0_n_75_both_times_match_a_nested_gauss_legendre_quadrature),
    UT_CASE(at_l_500_f_1_n_200_and_at_a_low_n_across_the_jump_at_10_the_times_match),
    UT_CASE(with_a_flat_potential_t_is_the_difference_of_squares_over_two_gamma),
    UT_CASE(with_a_constant_drift_the_times_are_the_closed_forms_with_exponentials),
    UT_CASE(with_a_linear_drift_the_times_match_the_error_function_form),
};
UT_SUITE(suite_mfpt, "mfpt", cases);
