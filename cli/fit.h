/* fit.h - a power law y = A x^b fitted by least squares in log-log, with the
 * standard error of b (antjam leaving, paper Fig. 6). Owns fit_t.
 */
#ifndef FIT_H
#define FIT_H

typedef struct {
    unsigned n;  /* points used (x > 0 and y > 0) */
    double b;    /* the exponent: slope of ln y against ln x */
    double A;    /* the prefactor: exp of the intercept */
    double se_b; /* standard error of b (residual variance over n - 2); 0 for n = 2 */
} fit_t;

/* Fit the points (x[i], y[i]), i < n, skipping any with x <= 0 or y <= 0.
 * Returns 0, or -1 when fewer than two points remain or all their x are equal. */
int fit_power(const double *x, const double *y, unsigned n, fit_t *out);

#endif
