/* langevin.c - Euler-Maruyama for the PBC size, its sums and report lines. */
#include "reduced/langevin.h"
#include "text/observables.h"
#include "base/aj_err.h"
#include "reduced/normal.h"
#include "base/u64.h"

#ifdef ANTJAM_FX_SMALL
#define LANGEVIN_NEXT normal_u32 /* one copy of rng_next in the flash */
#else
#define LANGEVIN_NEXT rng_next
#endif

void langevin_params_default(langevin_params_t *p)
{
    reduced_params_default(&p->model);
    p->gamma = 1052266988; /* round(0.245 * 2^32) */
    p->dt = FX_ONE;
    p->seed = 1;
    p->ou_k = 0;
    p->ou_m = 0;
}

int langevin_init(langevin_t *s, const langevin_params_t *p)
{
    uint64_t u;
    fx_u128_t t;
    int err;
    if (p->gamma < LANGEVIN_GAMMA_MIN || p->gamma > FX_INT(1000))
        return AJ_ERR_GAMMA;
    if (p->dt <= 0 || p->dt > FX_INT(100))
        return AJ_ERR_DT;
    if ((err = reduced_init(&s->m, &p->model)))
        return err; /* reduced_init left s->m as it was */
    u64_copy(&s->dt, &p->dt);
    /* 2 Gamma dt <= 2e5 fits; its root is correctly rounded. */
    s->sdev = fx_sqrt(2 * fx_mul(p->gamma, p->dt));
    u64_copy(&s->ou_k, &p->ou_k);
    u64_copy(&s->ou_m, &p->ou_m);
    rng_seed(&s->rng, p->seed);
    u = (uint64_t)LANGEVIN_NEXT(&s->rng) << 32;
    u |= LANGEVIN_NEXT(&s->rng);
    fx_umul128((uint64_t)(s->m.N - FX_ONE), u, &t);
    s->n = FX_ONE + (fx_t)t.hi;
    s->t = 0;
    s->sum.hi = s->sum.lo = 0;
    return AJ_OK;
}

fx_t langevin_reflect(fx_t n, fx_t N)
{
    /* |n| mod 2N, then folded at N: 2N - m < m is m > N. */
    uint64_t m = n < 0 ? (uint64_t)0 - (uint64_t)n : (uint64_t)n, two_n = 2u * (uint64_t)N, r;
    if (m >= two_n)
        m %= two_n;
    r = two_n - m;
    return (fx_t)(r < m ? r : m);
}

#ifdef ANTJAM_FX_SMALL
/* For size: one step at a time on the state itself, the same arithmetic in
 * the same order as the loop below. */
static void step(langevin_t *s)
{
    fx_t d = s->ou_k ? -fx_mul(s->ou_k, s->n - s->ou_m) : reduced_drift(&s->m, s->n);
    if (s->dt != FX_ONE)
        d = fx_mul(d, s->dt);
    d += fx_mul(s->sdev, normal_draw(&s->rng));
    s->n = langevin_reflect(s->n + d, s->m.N);
    fx_u128_add64(&s->sum, (uint64_t)s->n);
}

void langevin_run(langevin_t *s, uint64_t k)
{
    s->t += k;
    for (; k; k--)
        step(s);
}
#else
#if FX_HAVE_DIVQ
/* D(n) for n in [0, N], the same value as reduced_drift's (reduced.c: the
 * reaching rate round(2v (N - n) / (2L - n)) of the exact 128-bit numerator
 * P, minus alpha), from one divq (fx_udiv128_fast), not a call. The
 * rounding goes in before the division, off the step's chain of latency:
 * with P = q d + r, floor((P + floor(d / 2)) / d) is q + 1 exactly when
 * r >= d - r, fx_udiv128_round's rule. The quotient is below 2v + 1, so it
 * fits. Elsewhere reduced_drift itself: the boards' 128/64 division is a
 * call either way, and inline it would only cost them flash and stack. */
AJ_HOT_INLINE fx_t drift(const reduced_model_t *m, fx_t n)
{
    fx_u128_t num;
    uint64_t d = (uint64_t)(m->L2 - n), h = d >> 1, r, q;
    fx_umul128(2u * (uint64_t)m->v, (uint64_t)(m->N - n), &num);
    num.lo += h;
    num.hi += num.lo < h;
    q = fx_udiv128_fast(num.hi, num.lo, d, &r);
    return (fx_t)q - (n > FX_INT(10) ? reduced_alpha(m, n) : m->alpha_low);
}

/* langevin_reflect without a branch for |n| < 2N: min(|n|, 2N - |n|), which
 * is n itself inside [0, N]. Near a wall (free flow lives by n = 0) a branch
 * on the side would be mispredicted often. */
AJ_HOT_INLINE fx_t fold(fx_t n, fx_t N)
{
    uint64_t two_n = 2u * (uint64_t)N, a = n < 0 ? (uint64_t)0 - (uint64_t)n : (uint64_t)n;
    uint64_t b = two_n - a;
    if (AJ_UNLIKELY(a >= two_n))
        return langevin_reflect(n, N);
    return (fx_t)(b < a ? b : a);
}
#else
/* The boards: as it was, which is the smallest code there. */
#define drift reduced_drift
AJ_HOT_INLINE fx_t fold(fx_t n, fx_t N)
{
    return n < 0 || n > N ? langevin_reflect(n, N) : n;
}
#endif

void langevin_run(langevin_t *s, uint64_t k)
{
    /* Locals, so the compiler keeps the state in registers (copied word by
     * word: a struct assignment may become a memcpy call on small cores). */
    rng_t g;
    fx_t n = s->n, N = s->m.N, dt = s->dt, sdev = s->sdev;
    const fx_t ou_k = s->ou_k, ou_m = s->ou_m;
    const bool unit_dt = dt == FX_ONE; /* fx_mul(d, 1) is d: skip the product */
    fx_u128_t sum;
    uint64_t i;
    g.s[0] = s->rng.s[0];
    g.s[1] = s->rng.s[1];
    g.s[2] = s->rng.s[2];
    g.s[3] = s->rng.s[3];
    sum.hi = s->sum.hi;
    sum.lo = s->sum.lo;
    for (i = 0; i < k; i++) {
        fx_t d = ou_k ? -fx_mul(ou_k, n - ou_m) : drift(&s->m, n);
        n = fold(n + ((unit_dt ? d : fx_mul(d, dt)) + fx_mul(sdev, normal_draw(&g))), N);
        fx_u128_add64(&sum, (uint64_t)n);
    }
    s->rng.s[0] = g.s[0];
    s->rng.s[1] = g.s[1];
    s->rng.s[2] = g.s[2];
    s->rng.s[3] = g.s[3];
    s->n = n;
    s->sum.hi = sum.hi;
    s->sum.lo = sum.lo;
    s->t += k;
}
#endif

/* round(sum / count) as Q32, 0 for no steps. */
static fx_t mean(const fx_u128_t *sum, uint64_t count)
{
    return count ? (fx_t)fx_udiv128_round(sum, count) : 0;
}

fx_t langevin_n_bar(const langevin_t *s)
{
    return mean(&s->sum, s->t);
}

fx_t langevin_J(const langevin_t *s)
{
    return reduced_flux(&s->m, langevin_n_bar(s));
}

void langevin_report_start(langevin_report_t *r, const langevin_t *s)
{
    u64_copy(&r->sum.hi, &s->sum.hi);
    u64_copy(&r->sum.lo, &s->sum.lo);
    u64_copy(&r->t, &s->t);
}

fx_t langevin_report_interval(langevin_report_t *r, const langevin_t *s)
{
    fx_u128_t d;
    fx_t n;
    fx_u128_sub(&d, &s->sum, &r->sum);
    n = mean(&d, s->t - r->t);
    langevin_report_start(r, s);
    return n;
}

/* " name=value" of the observable i, as a line or the summary names it. */
static void field(const aj_out_t *o, unsigned i, fx_t v, bool end)
{
    fmt_char(o, ' ');
    observables_name(o, &observables_langevin[i], end);
    fmt_char(o, '=');
    fx_fmt(o, v, observables_decimals(&observables_langevin[i], end));
}

/* " n=.. J=.." (a line) or " n_bar=.. J=.." (the summary) for mean n. */
static void fields(const aj_out_t *o, const langevin_t *s, fx_t n, bool end)
{
    field(o, OBSERVABLES_LANGEVIN_N, n, end);
    field(o, OBSERVABLES_LANGEVIN_J, reduced_flux(&s->m, n), end);
    fmt_char(o, '\n');
}

void langevin_report_line(langevin_report_t *r, const langevin_t *s, const aj_out_t *o)
{
    fx_t n = langevin_report_interval(r, s);
    static const char t_is[] ANTJAM_ROM = "t=";
    fmt_str_rom(o, t_is);
    fmt_u64(o, s->t);
    fields(o, s, n, false);
}

void langevin_report_summary(const langevin_t *s, const aj_out_t *o)
{
    static const char end_steps[] ANTJAM_ROM = "end steps=";
    fmt_str_rom(o, end_steps);
    fmt_u64(o, s->t);
    fields(o, s, langevin_n_bar(s), true);
}
