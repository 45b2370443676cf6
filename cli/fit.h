/* fit.h - a power law y = A x^b fitted by least squares in log-log (antjam
 * leaving, paper Fig. 6): unweighted, with the standard errors of b and A
 * from the residuals (fit_power, fit_t), or weighted by each point's standard error
 * of y, with the standard errors of b and A and the fit's chi-square
 * (fit_power_weighted, fitw_t). Owns fit_t and fitw_t.
 */
#ifndef FIT_H
#define FIT_H

typedef struct {
    unsigned n;  /* points used (x > 0 and y > 0) */
    double b;    /* the exponent: slope of ln y against ln x */
    double A;    /* the prefactor: exp of the intercept */
    double se_b; /* standard error of b (residual variance over n - 2); NaN for n = 2
                  * (the line passes through both points: no degree of freedom) */
    double se_A; /* standard error of A by the delta method, A * se(ln A), with
                  * var(ln A) = s^2 (1 / n + ubar^2 / Suu), s^2 the residual
                  * variance, ubar the mean of ln x, Suu the sum of (ln x - ubar)^2;
                  * NaN for n = 2 */
} fit_t;

/* Fit the points (x[i], y[i]), i < n, skipping any with x <= 0 or y <= 0.
 * Returns 0, or -1 when fewer than two points remain or all their x are equal. */
int fit_power(const double *x, const double *y, unsigned n, fit_t *out);

/* The weighted fit of ln y = ln A + b ln x.
 *
 * Each point i has a standard error sy[i] of y[i] (for antjam leaving: the
 * T_leaving_err of its row). To first order in sy/y (the delta method) the
 * standard error of ln y[i] is sigma_i = sy[i] / y[i], and the point's weight
 * is w_i = 1 / sigma_i^2 = (y[i] / sy[i])^2. The fit minimises
 *   chi2 = sum_i w_i (ln y[i] - ln A - b ln x[i])^2,
 * the textbook weighted least squares with known errors. With u = ln x,
 * W = sum w, ubar = sum w u / W and Suu = sum w (u - ubar)^2, the
 * covariance matrix of the estimates gives
 *   var(b) = 1 / Suu,   var(ln A) = 1 / W + ubar^2 / Suu.
 * These are the errors the sy imply, whatever the scatter of the points:
 * they are not scaled by chi2 / dof (the _scaled fields are).
 *
 * A point is used when x[i], y[i] and sy[i] are finite and > 0 and its
 * weight (y/sy)^2 is a finite double > 0; any other point is skipped (a
 * point without a leaving event, T 0; an error that is undefined, NaN, or 0,
 * as from a single replica or a run whose estimates all agree). Skipped
 * points count neither in n nor in the degrees of freedom. */
typedef struct {
    unsigned n;         /* points used */
    double b;           /* the exponent: the weighted slope of ln y against ln x */
    double A;           /* the prefactor: exp(ln A), ln A the weighted intercept */
    double se_b;        /* standard error of b, 1 / sqrt(Suu) */
    double se_lnA;      /* standard error of the intercept ln A */
    double se_A;        /* standard error of A by the delta method: A * se_lnA */
    double chi2;        /* the weighted sum of squared residuals at the minimum */
    double chi2_dof;    /* chi2 / (n - 2), about 1 when the sy are right and y
                         * follows the power law; NaN for n = 2 (no degree of
                         * freedom) */
    double se_b_scaled; /* se_b * sqrt(chi2_dof) when chi2_dof > 1, else se_b;
                         * NaN for n = 2 */
    double se_A_scaled; /* se_A scaled the same way */
} fitw_t;

/* The _scaled errors are for a chi2_dof well above 1: the points scatter
 * more than their sy say, because the sy are too small (batch means of
 * correlated batches, errbar.h) or because T_leaving is not exactly a power
 * law over the range fitted. Scaling by sqrt(chi2 / dof) then takes the size
 * of the errors from the scatter itself (as an unweighted fit does, while
 * keeping the relative weights). They are never scaled down: with a few
 * degrees of freedom a chi2_dof below 1 is mostly chance. With equal weights
 * and chi2_dof > 1, se_b_scaled and se_A_scaled are fit_power's se_b and se_A. With two points there
 * is no degree of freedom, nothing to judge the scatter by, and the scaled
 * errors are NaN, as fit_power's se_b is.
 *
 * The sy are taken as exact. Errors estimated from a few replicas or batches
 * are themselves noisy, and points whose sy came out small by chance get too
 * much weight; chi2_dof then runs above 1 even when the law holds.
 *
 * Fit the points (x[i], y[i]) with errors sy[i], i < n. Returns 0 with *out
 * filled, or -1 (*out untouched) when fewer than two points are used or all
 * their x are equal. */
int fit_power_weighted(const double *x, const double *y, const double *sy, unsigned n,
                       fitw_t *out);

#endif
