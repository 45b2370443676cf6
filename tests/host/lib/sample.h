/* sample.h - the mean of a sample of independent runs and its standard
 * error, for the host's statistical tests (doubles and libm), and the way
 * they print a value when they fail. */
#ifndef SAMPLE_H
#define SAMPLE_H

#include <stdbool.h>
#include "text/fmt.h"

/* *mean of x[0 .. n-1] and *se = sqrt(var / n) with the n - 1 variance;
 * n >= 2. */
void sample_mean_se(const double *x, unsigned n, double *mean, double *se);

/* Print lead, name, '=' and v to 6 decimals (|v| < 1.8e13) on o (a test's
 * ut_out()), with no newline. */
void sample_show(const aj_out_t *o, const char *lead, const char *name, double v);

/* |got - want| <= sigmas * se + slack: true; else false, with the line
 * "  what: got=.. want=.. se=..: more than sigmas=.. standard errors apart"
 * printed on o. */
bool sample_within(const aj_out_t *o, const char *what, double got, double want, double se,
                   double sigmas, double slack);

#endif
