/* mfpt.h - the mean first-passage times of a diffusion on [0, N] between two
 * levels, in doubles (host only): the exact answer that Langevin runs and the
 * SCA's spells are held against. Owns mfpt_model_t and mfpt_t.
 *
 * The process is dn = D(n) dt + sqrt(2 Gamma(n)) dW (Ito), so that for a
 * constant Gamma it is the paper's dn/dt = D(n) + xi(t) with
 * <xi(t) xi(s)> = 2 Gamma delta(t - s), whose stationary density is
 * exp(U(n) / Gamma); the walls at 0 and N reflect. The mean time T(x) to
 * reach b from x solves the backward equation Gamma T'' + D T' = -1 with
 * T(b) = 0 and T' = 0 at the wall behind x. With Phi(n) the integral of
 * D / Gamma from 0 (U / Gamma for a constant Gamma):
 *
 *   up, a < b (reflecting at 0):
 *     T(a -> b) = int_a^b dy e^-Phi(y) int_0^y dz e^Phi(z) / Gamma(z)
 *   down, a > b (reflecting at N):
 *     T(a -> b) = int_b^a dy e^-Phi(y) int_y^N dz e^Phi(z) / Gamma(z)
 *
 * The inner integral times e^-Phi(y) is J(y) = -T'(y), which solves
 * J' = (1 - D J) / Gamma from J = 0 at the wall (downward: the same with y
 * measured from N and D's sign turned), and T = int J: J stays of the size of
 * T over a length, where e^Phi alone overflows a double once U / Gamma passes
 * 709. Both are integrated by the classical fourth-order Runge-Kutta rule on
 * every piece between the walls, a, b and the model's breaks (where D or
 * Gamma jump or kink: each piece is smooth), with m steps of equal length
 * h_piece <= h per piece, h = 2^-k the largest with h max|D| / min Gamma <=
 * 1/16 and h <= 1/128 (at most 2^24 steps over the range), and again with
 * m / 2. The bound in err adds
 *   (a) the truncation estimate |T_h - T_2h| / 15 (Richardson: the rule's
 *       error is O(h^4) on each smooth piece);
 *   (b) the arithmetic: each step rounds J and T by at most 64 units of 2^-53
 *       relative, and an error made in J at y grows no faster than J does
 *       from there (J's equation is linear and its source 1 / Gamma positive),
 *       so steps * 2^-47 * T;
 *   (c) the model's own error: D off the exact drift by at most drift_err
 *       moves Phi(z) - Phi(y) by at most drift_err |z - y| / min Gamma, so
 *       T by at most T (exp(drift_err * length / min Gamma) - 1), length the
 *       span from the wall to b.
 */
#ifndef MFPT_H
#define MFPT_H

#include <stdint.h>

/* The most breaks a model may have. */
#define MFPT_BREAKS_MAX 4096u

/* D(n) or Gamma(n) at n in [0, N]; where it jumps, side < 0 asks for the
 * limit from below and side > 0 for the one from above. */
typedef double (*mfpt_fn)(void *ctx, double n, int side);

typedef struct {
    mfpt_fn drift, noise; /* D(n), and Gamma(n) > 0 */
    void *ctx;
    double N;             /* the walls: 0 and N > 0 */
    /* Where D or Gamma is not smooth, increasing, inside (0, N). */
    const double *breaks;
    unsigned nbreaks;     /* at most MFPT_BREAKS_MAX */
    double dmax, gmin;    /* |D| <= dmax and Gamma >= gmin > 0 on [0, N] */
    double drift_err;     /* |D - the exact drift| <= drift_err, (c) above */
} mfpt_model_t;

typedef struct {
    double T;        /* the mean first-passage time */
    double err;      /* the bound on |T - exact|, (a) + (b) + (c) */
    uint64_t steps;  /* Runge-Kutta steps of the finer pass */
} mfpt_t;

/* What mfpt_time refuses. */
#define MFPT_ERR_LEVEL (-1)    /* from == to, or a level outside [0, N] */
#define MFPT_ERR_OVERFLOW (-2) /* T is beyond a double (above about 1.8e308) */

/* The mean time from level `from` to level `to` (up when from < to, down
 * otherwise): 0, or an MFPT_ERR_ code with *out unchanged. */
int mfpt_time(const mfpt_model_t *m, double from, double to, mfpt_t *out);

#endif
