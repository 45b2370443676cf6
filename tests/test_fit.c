/* test_fit.c - the power-law fit of antjam leaving (cli/fit.c). */
#include <math.h>
#include "../cli/fit.h"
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

static const ut_case_t cases[] = {
    UT_CASE(an_exact_power_law_gives_its_exponent_and_prefactor_with_zero_error),
    UT_CASE(known_noise_gives_the_least_squares_slope_and_its_textbook_standard_error),
    UT_CASE(points_with_zero_values_are_skipped_and_too_few_points_is_an_error),
};
UT_SUITE(suite_fit, "fit", cases);
