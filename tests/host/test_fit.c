/* test_fit.c - the power-law fits of antjam leaving (cli/fit.c): the
 * unweighted one, and the weighted one against a hand-computed case, the
 * unweighted one at equal weights, and the spread of its estimates over many
 * synthetic data sets. Host only (doubles, libm). */
#include <math.h>
#include "fit.h"
#include "reduced/normal.h"
#include "unit.h"

UT_TEST(an_exact_power_law_gives_its_exponent_and_prefactor_with_zero_error)
{
    double x[6], y[6];
    fit_t ft;
    unsigned i;
    for (i = 0; i < 6; i++) {
        x[i] = 10.0 * pow(2.0, (double)i);
        y[i] = 0.05 * pow(x[i], 1.85);
    }
    UT_EQ_INT(fit_power(x, y, 6, &ft), 0);
    UT_EQ_INT(ft.n, 6);
    UT_CHECK(fabs(ft.b - 1.85) < 1e-12);
    UT_CHECK(fabs(ft.A / 0.05 - 1.0) < 1e-12);
    UT_CHECK(ft.se_b < 1e-12);
}

UT_TEST(known_noise_gives_the_least_squares_slope_and_its_textbook_standard_error)
{
    /* ln y = ln 2 + 1.5 ln x + e with e = +d, -d, +d, -d at ln x = 0, 1, 2, 3:
     * slope 1.5 + cov(ln x, e) / var(ln x); computed by hand below. */
    double lx[4] = {0, 1, 2, 3}, e[4] = {0.1, -0.1, 0.1, -0.1}, x[4], y[4];
    double mx = 1.5, sxx = 5.0, sxe = 0, b, rss = 0, me = 0;
    fit_t ft;
    unsigned i;
    for (i = 0; i < 4; i++) {
        x[i] = exp(lx[i]);
        y[i] = 2.0 * exp(1.5 * lx[i] + e[i]);
        sxe += (lx[i] - mx) * e[i];
    }
    b = 1.5 + sxe / sxx;
    for (i = 0; i < 4; i++) {
        double r = e[i] - me - (b - 1.5) * (lx[i] - mx);
        rss += r * r;
    }
    UT_EQ_INT(fit_power(x, y, 4, &ft), 0);
    UT_CHECK(fabs(ft.b - b) < 1e-12);
    UT_CHECK(fabs(ft.se_b - sqrt(rss / 2.0 / sxx)) < 1e-12);
    /* var(ln A) = s^2 (1/n + mean(ln x)^2 / Sxx), s^2 = rss / (n - 2). */
    UT_CHECK(fabs(ft.se_A / (ft.A * sqrt(rss / 2.0 * (0.25 + mx * mx / sxx))) - 1.0) < 1e-12);
}

UT_TEST(points_with_zero_values_are_skipped_and_too_few_points_is_an_error)
{
    double x[3] = {0.0, 4.0, 8.0}, y[3] = {5.0, 16.0, 64.0};
    fit_t ft;
    UT_EQ_INT(fit_power(x, y, 3, &ft), 0);
    UT_EQ_INT(ft.n, 2);
    UT_CHECK(fabs(ft.b - 2.0) < 1e-12);
    UT_EQ_INT(fit_power(x, y, 2, &ft), -1);
    x[2] = 4.0;
    UT_EQ_INT(fit_power(x, y, 3, &ft), -1);
}

/* Two points: the line through both, with no degree of freedom left to
 * judge an error by; the error is NaN, not 0 (nor, weighted, the sy's alone). */
UT_TEST(two_points_give_the_line_through_both_and_no_error)
{
    double x[2] = {20.0, 40.0}, y[2] = {12.0, 300.0}, sy[2] = {3.0, 40.0};
    fit_t ft;
    fitw_t fw;
    UT_EQ_INT(fit_power(x, y, 2, &ft), 0);
    UT_EQ_INT(ft.n, 2);
    UT_CHECK(fabs(ft.b - log(25.0) / log(2.0)) < 1e-12);
    UT_CHECK(isnan(ft.se_b) && isnan(ft.se_A));
    UT_EQ_INT(fit_power_weighted(x, y, sy, 2, &fw), 0);
    UT_EQ_INT(fw.n, 2);
    UT_CHECK(fabs(fw.b - log(25.0) / log(2.0)) < 1e-12);
    UT_CHECK(isnan(fw.chi2_dof));
    UT_CHECK(isnan(fw.se_b_scaled) && isnan(fw.se_A_scaled));
}

/* |got - want| <= tol * |want| (or tol when want is 0). */
static bool near(double got, double want, double tol)
{
    return fabs(got - want) <= tol * (want != 0 ? fabs(want) : 1.0);
}

UT_TEST(weighted_an_exact_power_law_gives_zero_chi2_and_its_exponent_and_prefactor)
{
    double x[6], y[6], sy[6];
    fitw_t ft;
    unsigned i;
    for (i = 0; i < 6; i++) {
        x[i] = 10.0 * pow(2.0, (double)i);
        y[i] = 0.05 * pow(x[i], 1.85);
        sy[i] = (0.01 + 0.02 * i) * y[i];
    }
    UT_EQ_INT(fit_power_weighted(x, y, sy, 6, &ft), 0);
    UT_EQ_INT(ft.n, 6);
    UT_CHECK(near(ft.b, 1.85, 1e-12));
    UT_CHECK(near(ft.A, 0.05, 1e-12));
    /* Residuals of rounding only (1e-15 in ln y), weights up to 1e4. */
    UT_CHECK(ft.chi2 >= 0 && ft.chi2 < 1e-20);
    UT_CHECK(ft.chi2_dof < 1e-20);
    UT_CHECK(ft.se_b > 0 && ft.se_A > 0);
}

/* Three points, ln x = u = 0, 1, 2 and ln y = v = 0, 1, 3, with sigma of
 * ln y 1, 1 and 1/sqrt(2), so weights w = 1, 1, 2 (sy = sigma y). By hand:
 *   W = 4, ubar = (0 + 1 + 4) / 4 = 5/4, vbar = (0 + 1 + 6) / 4 = 7/4,
 *   Suu = sum w u^2 - W ubar^2 = 9 - 25/4 = 11/4,
 *   Suv = sum w u v - W ubar vbar = 13 - 35/4 = 17/4,
 *   b = Suv / Suu = 17/11, ln A = vbar - b ubar = 7/4 - 85/44 = -2/11,
 *   residuals v - ln A - b u = 2/11, -4/11, 1/11 (sum w r = 0, sum w u r = 0),
 *   chi2 = 4/121 + 16/121 + 2/121 = 2/11, one degree of freedom,
 *   var(b) = 1 / Suu = 4/11, var(ln A) = 1/W + ubar^2 / Suu = 1/4 + 25/44 = 9/11.
 * The unweighted fit of the same points has b = 3/2: the weights matter. */
static void three_points(double x[3], double y[3], double sy[3], double shrink)
{
    static const double u[3] = {0, 1, 2}, v[3] = {0, 1, 3};
    double sigma[3] = {1, 1, 1 / sqrt(2.0)};
    unsigned i;
    for (i = 0; i < 3; i++) {
        x[i] = exp(u[i]);
        y[i] = exp(v[i]);
        sy[i] = sigma[i] * y[i] / shrink;
    }
}

UT_TEST(weighted_three_points_give_the_hand_computed_slope_intercept_errors_and_chi2)
{
    double x[3], y[3], sy[3];
    fitw_t ft;
    fit_t un;
    three_points(x, y, sy, 1.0);
    UT_EQ_INT(fit_power_weighted(x, y, sy, 3, &ft), 0);
    UT_EQ_INT(ft.n, 3);
    UT_CHECK(near(ft.b, 17.0 / 11.0, 1e-12));
    UT_CHECK(near(ft.A, exp(-2.0 / 11.0), 1e-12));
    UT_CHECK(near(ft.se_b, 2.0 / sqrt(11.0), 1e-12));
    UT_CHECK(near(ft.se_lnA, 3.0 / sqrt(11.0), 1e-12));
    UT_CHECK(near(ft.se_A, exp(-2.0 / 11.0) * 3.0 / sqrt(11.0), 1e-12));
    UT_CHECK(near(ft.chi2, 2.0 / 11.0, 1e-12));
    UT_CHECK(near(ft.chi2_dof, 2.0 / 11.0, 1e-12));
    /* chi2 / dof below 1: the scaled errors are the plain ones. */
    UT_CHECK(ft.se_b_scaled == ft.se_b && ft.se_A_scaled == ft.se_A);
    UT_EQ_INT(fit_power(x, y, 3, &un), 0);
    UT_CHECK(near(un.b, 1.5, 1e-12));
}

/* The same points with every sy divided by 4: weights 16 times as large, so
 * the same b and A, errors a quarter of the size, chi2 = 32/11 > 1; the
 * scaled errors grow by sqrt(32/11) to 2 / sqrt(11) sqrt(2/11), the same
 * whatever the overall size of the sy. */
UT_TEST(weighted_errors_are_scaled_by_the_root_of_chi2_per_dof_only_above_one)
{
    double x[3], y[3], sy[3];
    fitw_t ft;
    three_points(x, y, sy, 4.0);
    UT_EQ_INT(fit_power_weighted(x, y, sy, 3, &ft), 0);
    UT_CHECK(near(ft.b, 17.0 / 11.0, 1e-12));
    UT_CHECK(near(ft.A, exp(-2.0 / 11.0), 1e-12));
    UT_CHECK(near(ft.se_b, 0.5 / sqrt(11.0), 1e-12));
    UT_CHECK(near(ft.se_A, exp(-2.0 / 11.0) * 0.75 / sqrt(11.0), 1e-12));
    UT_CHECK(near(ft.chi2_dof, 32.0 / 11.0, 1e-12));
    UT_CHECK(near(ft.se_b_scaled, 2.0 / sqrt(11.0) * sqrt(2.0 / 11.0), 1e-12));
    UT_CHECK(near(ft.se_A_scaled, exp(-2.0 / 11.0) * 3.0 / sqrt(11.0) * sqrt(2.0 / 11.0), 1e-12));
}

/* Equal weights are equal relative errors sy / y (not equal sy). Then the
 * weighted fit is the unweighted one: the same b and A, and, with the sy
 * small enough that chi2 / dof > 1, the scaled se_b and se_A are fit_power's. */
UT_TEST(weighted_with_equal_weights_gives_the_unweighted_fit)
{
    static const double e[7] = {0.1, -0.05, 0.08, -0.12, 0.02, 0.07, -0.09};
    double x[7], y[7], sy[7];
    fitw_t ft;
    fit_t un;
    unsigned i;
    for (i = 0; i < 7; i++) {
        x[i] = 12.0 + 30.0 * i;
        y[i] = 0.06 * pow(x[i], 1.9) * exp(e[i]);
        sy[i] = 0.01 * y[i];
    }
    UT_EQ_INT(fit_power(x, y, 7, &un), 0);
    UT_EQ_INT(fit_power_weighted(x, y, sy, 7, &ft), 0);
    UT_EQ_INT(ft.n, 7);
    UT_CHECK(near(ft.b, un.b, 1e-12));
    UT_CHECK(near(ft.A, un.A, 1e-12));
    UT_CHECK(ft.chi2_dof > 1);
    UT_CHECK(near(ft.se_b_scaled, un.se_b, 1e-10));
    UT_CHECK(near(ft.se_A_scaled, un.se_A, 1e-10));
}

/* Points with sy <= 0, a NaN or infinite sy, or x or y <= 0 are left out:
 * the fit is that of the other points, to the last bit (the sums skip them). */
UT_TEST(weighted_skips_points_without_a_positive_finite_error_and_needs_two_points)
{
    double x[8] = {10, 20, 30, 40, 50, 60, 70, 80};
    double y[8] = {5, 19, 44, 75, 121, 170, 230, 310};
    double sy[8] = {0.5, 0.0, 4.0, -1.0, 10.0, NAN, 20.0, INFINITY};
    double xs[4] = {10, 30, 50, 70}, ys[4] = {5, 44, 121, 230}, sys[4] = {0.5, 4.0, 10.0, 20.0};
    fitw_t ft, want;
    UT_EQ_INT(fit_power_weighted(xs, ys, sys, 4, &want), 0);
    UT_EQ_INT(fit_power_weighted(x, y, sy, 8, &ft), 0);
    UT_EQ_INT(ft.n, 4);
    UT_CHECK(ft.b == want.b && ft.A == want.A && ft.se_b == want.se_b && ft.se_A == want.se_A);
    UT_CHECK(ft.chi2 == want.chi2 && ft.chi2_dof == want.chi2_dof);
    /* x or y not positive: skipped too. */
    x[2] = 0;
    y[4] = -121;
    UT_EQ_INT(fit_power_weighted(x, y, sy, 8, &ft), 0);
    UT_EQ_INT(ft.n, 2);
    UT_CHECK(isnan(ft.chi2_dof));
    UT_CHECK(isnan(ft.se_b_scaled) && isnan(ft.se_A_scaled));
    /* One point left, then two at the same x: no fit. */
    UT_EQ_INT(fit_power_weighted(x, y, sy, 6, &ft), -1);
    x[6] = 10;
    UT_EQ_INT(fit_power_weighted(x, y, sy, 8, &ft), -1);
}

/* The weighted fit against its own statistics. M data sets of NP points,
 * ln y_i = ln A + b ln x_i + sigma_i z_i with z_i standard normal (the
 * project's ziggurat, fixed seed) and sigma_i from 0.02 to 0.09, passed as
 * sy_i = sigma_i y_i: the noise is in ln y, so the fit's model holds exactly
 * and these hold exactly too (no delta-method approximation):
 * - chi2 of one fit is chi-square with k = NP - 2 degrees of freedom, so
 *   chi2 / k has mean 1 and variance 2 / k, and the mean over M fits has a
 *   standard error of sqrt(2 / (k M)) (0.0091 here; M k = 24000 is far into
 *   the central limit);
 * - b of one fit is normal with variance se_b^2 (the same in every fit: the
 *   weights do not depend on the noise), so the mean of b over M fits is
 *   within se_b / sqrt(M) of b, and (M - 1) s^2 / se_b^2 of the sample
 *   variance s^2 is chi-square with M - 1 degrees of freedom: ln(s^2 /
 *   se_b^2) is close to normal with variance 2 / (M - 1) (0.022^2 here);
 * - the same for ln A and se_lnA.
 * Each check allows Z = 4 standard errors (two-sided 6e-5; 5 checks: a
 * 3e-4 chance that a right fit fails at some seed). The checks tell weights
 * apart: at these sigma_i the unweighted slope's variance is 1.70 times the
 * weighted one's, and a fit weighted by 1 / sigma instead of 1 / sigma^2
 * fails the chi2 check. */
#define FM 4000u
#define FNP 8u
#define FZ 4.0
#define Q32 4294967296.0

UT_TEST(weighted_with_gaussian_noise_chi2_per_dof_averages_one_and_se_b_is_the_spread_of_b)
{
    static double bs[FM], las[FM];
    const double b0 = 1.85, la0 = log(0.0526);
    double x[FNP], y[FNP], sy[FNP], sigma[FNP];
    double c = 0, mb = 0, ml = 0, vb = 0, vl = 0, se_b = 0, se_la = 0;
    rng_t r;
    fitw_t ft;
    unsigned i, j;
    rng_seed(&r, 2027);
    for (i = 0; i < FNP; i++) {
        x[i] = 10.0 * pow(1.5, (double)i);
        sigma[i] = 0.02 + 0.01 * i;
    }
    for (j = 0; j < FM; j++) {
        for (i = 0; i < FNP; i++) {
            double z = (double)normal_draw(&r) / Q32;
            y[i] = exp(la0 + b0 * log(x[i]) + sigma[i] * z);
            sy[i] = sigma[i] * y[i];
        }
        UT_EQ_INT(fit_power_weighted(x, y, sy, FNP, &ft), 0);
        UT_EQ_INT(ft.n, FNP);
        if (j == 0) {
            se_b = ft.se_b;
            se_la = ft.se_lnA;
        }
        /* The weights are the same in every fit, and so are the errors. */
        UT_CHECK(near(ft.se_b, se_b, 1e-9) && near(ft.se_lnA, se_la, 1e-9));
        c += ft.chi2_dof;
        bs[j] = ft.b;
        las[j] = log(ft.A);
        mb += ft.b;
        ml += las[j];
    }
    c /= FM;
    mb /= FM;
    ml /= FM;
    for (j = 0; j < FM; j++) {
        vb += (bs[j] - mb) * (bs[j] - mb);
        vl += (las[j] - ml) * (las[j] - ml);
    }
    vb /= FM - 1;
    vl /= FM - 1;
    fmt_str(ut_out(), "  chi2/dof mean ");
    fmt_ratio_trim(ut_out(), (uint64_t)(c * 1e6 + 0.5), 1000000u, 6);
    fmt_str(ut_out(), ", var(b) / se_b^2 ");
    fmt_ratio_trim(ut_out(), (uint64_t)(vb / (se_b * se_b) * 1e6 + 0.5), 1000000u, 6);
    fmt_str(ut_out(), ", var(ln A) / se_lnA^2 ");
    fmt_ratio_trim(ut_out(), (uint64_t)(vl / (se_la * se_la) * 1e6 + 0.5), 1000000u, 6);
    fmt_char(ut_out(), '\n');
    UT_CHECK(fabs(c - 1.0) <= FZ * sqrt(2.0 / ((FNP - 2) * (double)FM)));
    UT_CHECK(fabs(mb - b0) <= FZ * se_b / sqrt((double)FM));
    UT_CHECK(fabs(ml - la0) <= FZ * se_la / sqrt((double)FM));
    UT_CHECK(fabs(log(vb / (se_b * se_b))) <= FZ * sqrt(2.0 / (FM - 1)));
    UT_CHECK(fabs(log(vl / (se_la * se_la))) <= FZ * sqrt(2.0 / (FM - 1)));
}

static const ut_case_t cases[] = {
    UT_CASE(an_exact_power_law_gives_its_exponent_and_prefactor_with_zero_error),
    UT_CASE(known_noise_gives_the_least_squares_slope_and_its_textbook_standard_error),
    UT_CASE(points_with_zero_values_are_skipped_and_too_few_points_is_an_error),
    UT_CASE(two_points_give_the_line_through_both_and_no_error),
    UT_CASE(weighted_an_exact_power_law_gives_zero_chi2_and_its_exponent_and_prefactor),
    UT_CASE(weighted_three_points_give_the_hand_computed_slope_intercept_errors_and_chi2),
    UT_CASE(weighted_errors_are_scaled_by_the_root_of_chi2_per_dof_only_above_one),
    UT_CASE(weighted_with_equal_weights_gives_the_unweighted_fit),
    UT_CASE(weighted_skips_points_without_a_positive_finite_error_and_needs_two_points),
    UT_CASE(weighted_with_gaussian_noise_chi2_per_dof_averages_one_and_se_b_is_the_spread_of_b),
};
UT_SUITE(suite_fit, "fit", cases);
