/* reduced.h - the reduced model of the path-blocking cluster's size n
 * (docs/model.md section 3): the rates c(f), v(f), alpha(n), the drift D(n),
 * the deterministic map, its fixed points and saddle-node point, and the exact
 * stationary mean of the Langevin equation. Owns reduced_params_t, reduced_model_t,
 * reduced_fp_t and reduced_stat_t.
 *
 *   c = q + (Q - q)(1 - f)^3,  v = Q if f = 0 else q,
 *   alpha(n) = 20 c n^-1.85 (n > 10),  c / 2 (n <= 10),
 *   D(n) = 2 v (N - n) / (2L - n) - alpha(n),  0 <= n <= N.
 *
 * Everything is fixed point (fx.h), so every target gets the same bits.
 * Rounding, stated once: c is the exact value rounded to Q32; v is exact;
 * c / 2 is c rounded again; the reaching rate 2v(N - n)/(2L - n) and
 * 20c n^-1.85 are each one rounding of an exact product or quotient of those
 * (the power itself is good to 3e-17 relative), so D(n) is within 2.5e-10 of
 * the drift of the rounded parameters. N need not be whole.
 */
#ifndef REDUCED_H
#define REDUCED_H

#include <stdbool.h>
#include <stdint.h>
#include "reduced/fx.h"
#include "base/rng.h"

/* The largest L: n stays below 2L < 2^16, which the Q32 sums rely on. */
#define REDUCED_L_MAX 32767u
/* The most fixed points there can be: one in [0, 10], two above 10. */
#define REDUCED_FP_MAX 3

typedef struct {
    /* Lane length, 1 .. REDUCED_L_MAX. */
    uint32_t L;
    /* Number of particles, 1 <= N < 2L (Q32.32; need not be whole). */
    fx_t N;
    /* Move probabilities onto a cell with and without pheromone, and the
     * evaporation probability (rng.h's prob_t, 2^-31 units). */
    prob_t Q, q, f;
} reduced_params_t;

/* The model's constants, derived once by reduced_init. */
typedef struct {
    fx_t N, L2;         /* N and 2L */
    uint32_t L;         /* L */
    fx_t c, v;          /* c(f), v(f) */
    fx_t alpha_low;     /* c / 2, alpha(n) for n <= 10 */
    uint64_t A;         /* 20 c: alpha(n) = A n^-1.85 for n > 10 */
} reduced_model_t;

/* How a fixed point behaves. */
typedef enum {
    REDUCED_STABLE = 0,   /* D > 0 below it, D < 0 above */
    REDUCED_UNSTABLE = 1, /* D < 0 below it, D > 0 above (or touching zero) */
    REDUCED_FREE_FLOW = 2 /* n = 0 with D(0) <= 0: the map and the noise push to 0 */
} reduced_stab_t;

typedef struct {
    fx_t n;
    reduced_stab_t stab;
} reduced_fp_t;

/* The exact stationary answer of the Langevin equation. */
typedef struct {
    fx_t n_bar;   /* the mean of n under p(n) ~ exp(U(n) / Gamma) */
    fx_t J;       /* v (N - n_bar) / (2L) */
    fx_t err;     /* a bound on |n_bar - exact| (rounded up), see reduced_stationary */
    uint64_t points; /* quadrature points used */
} reduced_stat_t;

/* The paper's defaults for Q, q, f (0.95, 0.25, 0) with L = 500, N = 75. */
void reduced_params_default(reduced_params_t *p);

/* Validate (AJ_ERR_RED_L, AJ_ERR_RED_N, AJ_ERR_PROB) and derive the
 * constants. On an error *m is left unchanged. */
int reduced_init(reduced_model_t *m, const reduced_params_t *p);

/* alpha(n), the leaving rate. */
fx_t reduced_alpha(const reduced_model_t *m, fx_t n);

/* The reaching rate 2 v (N - n) / (2L - n). */
fx_t reduced_reach(const reduced_model_t *m, fx_t n);

/* D(n) = reach - alpha, for 0 <= n <= N (n is clamped into [0, N]). */
fx_t reduced_drift(const reduced_model_t *m, fx_t n);

/* One step of the map, n + D(n), clamped into [0, N]: the cluster cannot
 * hold fewer than 0 or more than N particles. */
fx_t reduced_map(const reduced_model_t *m, fx_t n);

/* All fixed points in [0, N], in increasing n, into out[0 .. *count - 1]:
 * the roots of D (to the nearest 2^-32: |D(n*)| is at most one step of D),
 * and n = 0 as REDUCED_FREE_FLOW when D(0) <= 0. The jump of alpha at n = 10 is
 * never a root: D is decreasing on [0, 10] and single-peaked on (10, N], so
 * each piece is searched on its own and a sign change across 10 is skipped. */
void reduced_fixed_points(const reduced_model_t *m, reduced_fp_t out[REDUCED_FP_MAX], unsigned *count);

/* The saddle-node point: the smallest N_c at which D has a pair of roots
 * above 10, and n_c where they meet. m's N is not used. With
 * g(n) = n + alpha(n) (2L - n) / (2v), D(n) = 0 exactly when N = g(n); g is
 * convex on (10, 2L), so N_c = min g = g(n_c) with g'(n_c) = 0, found by
 * bisection to one step of 2^-32. Returns false when g has no interior
 * minimum (g'(10+) >= 0, or the minimum is at n >= 2L): then there is no
 * saddle-node. */
bool reduced_saddle_node(const reduced_model_t *m, fx_t *N_c, fx_t *n_c);

/* The flux of the model for a mean cluster size n_bar: v (N - n_bar) / (2L),
 * rounded. */
fx_t reduced_flux(const reduced_model_t *m, fx_t n_bar);

/* The stationary mean of n under p(n) ~ exp(U(n) / Gamma) on [0, N],
 * U(n) = integral of D from 0 to n, in closed form:
 *   U(n) = 2v [n + (2L - N) ln(1 - n / 2L)] - A(n),
 *   A(n) = c n / 2 (n <= 10),  5c + (400c / 17)(10^-0.85 - n^-0.85) (n > 10).
 * Quadrature: composite Simpson on [0, 10] and [10, N] separately (p is smooth
 * on each, with a kink at 10), step h = 2^-k <= min(1/128, Gamma/32), and a
 * last short panel where N is off the grid. The bound in out->err adds
 * (a) the truncation estimate |S_h - S_2h| / 15 of the mean (Richardson;
 *     the error of Simpson's rule is O(h^4) on each smooth piece), and
 * (b) the arithmetic: U is good to 2^-38 absolute, so every p is good to
 *     2^-37 / Gamma relative, which moves the mean by at most N times twice
 *     that; p is rounded to 2^-48 and each n p to 2^-48, which adds
 *     N * (sum of weights) * 2^-47 / (sum of weights times p).
 * Gamma (Q32) must be in [0.001, 1000]; returns AJ_ERR_GAMMA otherwise. */
int reduced_stationary(const reduced_model_t *m, fx_t gamma, reduced_stat_t *out);

/* U(n) in Q40 (the potential, exposed for the tests). */
int64_t reduced_potential_q40(const reduced_model_t *m, fx_t n);

#endif
