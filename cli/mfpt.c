/* mfpt.c - mean first-passage times by Runge-Kutta on J' = (1 - D J) / Gamma. */
#include <math.h>
#include <stdbool.h>
#include "mfpt.h"

/* The most steps over the range, and the largest step (mfpt.h). */
#define MFPT_STEPS_MAX 16777216.0
#define MFPT_H_MAX (1.0 / 128)
/* h max|D| / min Gamma at most this. */
#define MFPT_STIFF (1.0 / 16)

/* The integration runs in s, the distance from the wall behind the start:
 * s = n upward, s = N - n downward, where the drift's sign turns and the
 * sides of a jump swap. */
typedef struct {
    const mfpt_model_t *m;
    bool down;
} frame_t;

static void eval(const frame_t *f, double s, int side, double *d, double *g)
{
    const mfpt_model_t *m = f->m;
    if (f->down) {
        double n = m->N - s;
        *d = -m->drift(m->ctx, n, -side);
        *g = m->noise(m->ctx, n, -side);
    } else {
        *d = m->drift(m->ctx, s, side);
        *g = m->noise(m->ctx, s, side);
    }
}

/* Steps of a piece of length len at step h: even, at least 2. */
static double piece_steps(double len, double h)
{
    double n = ceil(len / h);
    if (fmod(n, 2.0) != 0)
        n += 1;
    return n < 2 ? 2 : n;
}

/* One pass over the pieces pts[0 .. np-1] (s from the wall to the target):
 * J from 0 at the wall, T the integral of J from s_a on. */
static double pass(const frame_t *f, const double *pts, unsigned np, double s_a, double h,
                   bool coarse, double *steps)
{
    double J = 0, T = 0;
    unsigned i;
    *steps = 0;
    for (i = 0; i + 1 < np; i++) {
        double s0 = pts[i], len = pts[i + 1] - s0, n = piece_steps(len, h), d0, g0, j;
        bool on = s0 >= s_a;
        if (coarse)
            n /= 2;
        *steps += n;
        eval(f, s0, 1, &d0, &g0);
        for (j = 0; j < n; j++) {
            double hp = len / n, xm = s0 + len * (j + 0.5) / n;
            double x1 = j + 1 == n ? pts[i + 1] : s0 + len * (j + 1) / n;
            double dm, gm, d1, g1, k1, k2, k3, k4, J2, J3, J4;
            eval(f, xm, 1, &dm, &gm);
            eval(f, x1, -1, &d1, &g1);
            k1 = (1 - d0 * J) / g0;
            J2 = J + hp / 2 * k1;
            k2 = (1 - dm * J2) / gm;
            J3 = J + hp / 2 * k2;
            k3 = (1 - dm * J3) / gm;
            J4 = J + hp * k3;
            k4 = (1 - d1 * J4) / g1;
            if (on)
                T += hp / 6 * (J + 2 * J2 + 2 * J3 + J4);
            J += hp / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
            d0 = d1;
            g0 = g1;
        }
    }
    return T;
}

/* The piece ends in s: the wall, the model's breaks before the target, the
 * start and the target, increasing, without repeats. */
static unsigned pieces(const frame_t *f, double s_a, double s_b, double *pts)
{
    const mfpt_model_t *m = f->m;
    unsigned np = 0, i, k;
    bool a_in = false;
    pts[np++] = 0;
    for (k = 0; k < m->nbreaks; k++) {
        double s = f->down ? m->N - m->breaks[m->nbreaks - 1u - k] : m->breaks[k];
        if (!a_in && s >= s_a) {
            if (s_a > pts[np - 1])
                pts[np++] = s_a;
            a_in = true;
        }
        if (s >= s_b)
            break;
        if (s > pts[np - 1])
            pts[np++] = s;
    }
    if (!a_in && s_a > pts[np - 1])
        pts[np++] = s_a;
    if (s_b > pts[np - 1])
        pts[np++] = s_b;
    for (i = 1; i < np && pts[i] > pts[i - 1]; i++)
        ;
    return i == np ? np : 0;
}

int mfpt_time(const mfpt_model_t *m, double from, double to, mfpt_t *out)
{
    static double pts[MFPT_BREAKS_MAX + 3u];
    frame_t f;
    double s_a, s_b, h = MFPT_H_MAX, fine, coarse, steps, steps2;
    unsigned np;
    if (!(from >= 0 && from <= m->N && to >= 0 && to <= m->N) || from == to ||
        m->nbreaks > MFPT_BREAKS_MAX)
        return MFPT_ERR_LEVEL;
    f.m = m;
    f.down = from > to;
    s_a = f.down ? m->N - from : from;
    s_b = f.down ? m->N - to : to;
    while (h * m->dmax / m->gmin > MFPT_STIFF && s_b / (h / 2) <= MFPT_STEPS_MAX)
        h /= 2;
    np = pieces(&f, s_a, s_b, pts);
    if (np < 2)
        return MFPT_ERR_LEVEL;
    fine = pass(&f, pts, np, s_a, h, false, &steps);
    coarse = pass(&f, pts, np, s_a, h, true, &steps2);
    if (!isfinite(fine) || !isfinite(coarse))
        return MFPT_ERR_OVERFLOW;
    out->T = fine;
    out->err = fabs(fine - coarse) / 15 + fine * steps * ldexp(1.0, -47) +
               fine * expm1(m->drift_err * s_b / m->gmin);
    out->steps = (uint64_t)steps;
    return 0;
}
