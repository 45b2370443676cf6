/* chi2_tail.h - the upper tail of the chi-square law (tests/host/lib/chi2_tail.c;
 * host only, libm), for the exact-chain suites' p-values. */
#ifndef CHI2_TAIL_H
#define CHI2_TAIL_H

/* The upper tail of the chi-square law with df degrees of freedom at x: the
 * regularized incomplete gamma Q(df/2, x/2), by its power series below
 * a + 1 and its continued fraction (modified Lentz) above. */
double chi2_upper(double x, double df);

#endif
