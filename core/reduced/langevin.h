/* langevin.h - the Langevin equation of the PBC size n (docs/model.md section
 * 3), integrated by Euler-Maruyama in fixed point, with exact accumulators and
 * the stats lines and summary a board prints. Owns langevin_params_t, langevin_t and
 * langevin_report_t.
 *
 *   n <- n + D(n) dt + sqrt(2 Gamma dt) g,   g standard normal (normal.h),
 *   then reflected into [0, N] (n < 0 -> -n, n > N -> 2N - n, repeated),
 * starting from n uniform in [1, N]. n_bar is the mean of n after each step,
 * kept as an exact 128-bit sum of Q32 values; J_L = v (N - n_bar) / (2L).
 *
 * Accuracy of a step: D(n) is reduced_drift's, within 2.5e-10 of the exact
 * real-valued drift of the rounded parameters c, v, c / 2 over all of
 * [0, N] (reduced.h; tests/host/test_reduced_host.c checks it at 560
 * parameter points, and that the step's drift is reduced_drift's);
 * sqrt(2 Gamma dt) is correctly rounded, and D dt and sqrt(2 Gamma dt) g are
 * each rounded to the nearest 2^-32. On x86-64 (fx.h: FX_HAVE_DIVQ) the
 * step computes the same values with one divq for the reaching rate and
 * branch-free walls; every other target steps with reduced_drift.
 *
 * Usage, the same on the host and on a board (all state in the caller's
 * langevin_t, about 150 bytes; nothing allocated, nothing global):
 *
 *   langevin_params_t p;  langevin_t s;  langevin_report_t rep;
 *   langevin_params_default(&p);          // then set p.model.N, p.gamma, ...
 *   if (langevin_init(&s, &p) != AJ_OK) ...;
 *   langevin_report_start(&rep, &s);
 *   for (k = 0; k < lines; k++) {
 *       langevin_run(&s, every);           // `every` steps
 *       langevin_report_line(&rep, &s, &out);
 *   }
 *   langevin_report_summary(&s, &out);
 *
 * The text, byte for byte what `antjam langevin` prints:
 *   t=1000000 n=52.31 J=0.0217        (the steps since the previous line)
 *   end steps=10000000 n_bar=52.284631 J=0.021744
 * t: steps since the start; n: the mean of n over the line's steps (2
 * decimals); J: v (N - that mean) / (2L) (4 decimals). The summary covers
 * every step since langevin_init (6 decimals). Means are the exact sums divided
 * and rounded to the nearest 2^-32 first, then printed rounded half up
 * (fmt.h), so every target prints the same bytes.
 */
#ifndef LANGEVIN_H
#define LANGEVIN_H

#include <stdint.h>
#include "reduced/fx.h"
#include "text/fmt.h"
#include "reduced/reduced.h"
#include "base/rng.h"

typedef struct {
    /* The reduced model: L, N, Q, q, f. */
    reduced_params_t model;
    /* The noise strength Gamma, 0.001 .. 1000 (Q32.32; default 0.245). */
    fx_t gamma;
    /* The time step, above 0 and at most 100 (Q32.32; default 1). */
    fx_t dt;
    /* Seed of the random stream (default 1). */
    uint64_t seed;
    /* Test hook: with ou_k > 0 the drift is -ou_k (n - ou_m) instead of D(n),
     * an Ornstein-Uhlenbeck process (keep ou_m far from 0 and N so the walls
     * are never reached). 0 for the model. */
    fx_t ou_k, ou_m;
} langevin_params_t;

typedef struct {
    /* What each step reads first: within the 64-byte reach of AVR's
     * displacement loads. */
    fx_t n;            /* the current n, in [0, N] */
    fx_u128_t sum;     /* exact sum of n (Q32) after each of those steps */
    fx_t dt, sdev;     /* dt and sqrt(2 Gamma dt) */
    fx_t ou_k, ou_m;   /* the test hook (langevin_params_t) */
    uint64_t t;        /* steps done since langevin_init */
    rng_t rng;         /* the random stream */
    reduced_model_t m;     /* the model's constants */
} langevin_t;

/* The least Gamma, 0.001 as fx_from_e9 gives it (round(0.001 * 2^32)). */
#define LANGEVIN_GAMMA_MIN ((fx_t)4294967)

/* Gamma 0.245, dt 1, seed 1, the model of reduced_params_default, no hook. */
void langevin_params_default(langevin_params_t *p);

/* Validate (reduced_init's errors, AJ_ERR_GAMMA, AJ_ERR_DT), seed the stream and
 * draw the initial n uniformly in [1, N] (two outputs: a 64-bit uniform u,
 * n = 1 + (N - 1) u / 2^64, rounded down). On an error s is unchanged. */
int langevin_init(langevin_t *s, const langevin_params_t *p);

/* k steps. */
void langevin_run(langevin_t *s, uint64_t k);

/* Fold any real n into [0, N] by the reflections of the walls. */
fx_t langevin_reflect(fx_t n, fx_t N);

/* The mean of n over the steps done (sum / t rounded to the nearest 2^-32;
 * 0 before the first step), and its flux v (N - n_bar) / (2L). */
fx_t langevin_n_bar(const langevin_t *s);
fx_t langevin_J(const langevin_t *s);

/* The stats lines' memory: the sum and step count at the previous line. */
typedef struct {
    fx_u128_t sum;
    uint64_t t;
} langevin_report_t;

/* Start counting intervals from the state as it is now. */
void langevin_report_start(langevin_report_t *r, const langevin_t *s);

/* The mean of n since the previous line (or since langevin_report_start), as a
 * Q32 value, and then forget that interval; 0 for an empty interval. */
fx_t langevin_report_interval(langevin_report_t *r, const langevin_t *s);

/* Print one stats line "t=.. n=.. J=..\n" for the steps since the last one. */
void langevin_report_line(langevin_report_t *r, const langevin_t *s, const aj_out_t *o);

/* Print the summary "end steps=.. n_bar=.. J=..\n" of all steps. */
void langevin_report_summary(const langevin_t *s, const aj_out_t *o);

#endif
