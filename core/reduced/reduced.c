/* reduced.c - the reduced model: rates, drift, map, fixed points, saddle-node
 * point and stationary mean, all in fixed point. */
#include <stddef.h>
#include "reduced/reduced.h"
#include "base/aj_err.h"

#define TEN FX_INT(10)
#define POW_ALPHA FX_Q57(-37, 20) /* -1.85 */
#define POW_U FX_Q57(-17, 20)     /* -0.85, the power in the integral of alpha */
#define U_FRAC 40                 /* U(n) is kept in Q40 */

void reduced_params_default(reduced_params_t *p)
{
    p->L = 500;
    p->N = FX_INT(75);
    p->Q = 2040109466u; /* round(0.95 * 2^31), as parse_prob gives it */
    p->q = 536870912u;  /* 0.25 */
    p->f = 0;
}

/* c * 2^32 = 2q + (Q - q) a^3 / 2^92 with a = 2^31 - f (probabilities in
 * 2^-31 units), the correction term rounded once (half away from zero). */
static fx_t rate_c(prob_t Q, prob_t q, prob_t f)
{
    uint64_t a = RNG_PROB_ONE - f, d = Q >= q ? Q - q : q - Q;
    fx_u128_t x, y;
    fx_umul128(a, d, &x);       /* a |Q - q| < 2^62 */
    fx_umul128(a, a, &y);       /* a^2 <= 2^62 */
    fx_umul128(x.lo, y.lo, &x); /* |Q - q| a^3 < 2^124 */
    d = fx_u128_round_shr(&x, 92); /* the correction */
    return (fx_t)(2u * (uint64_t)q) + (Q >= q ? (fx_t)d : -(fx_t)d);
}

int reduced_init(reduced_model_t *m, const reduced_params_t *p)
{
    fx_t c, L2;
    if (p->L < 1u || p->L > REDUCED_L_MAX)
        return AJ_ERR_RED_L;
    L2 = FX_INT(2u * p->L);
    if (p->N < FX_ONE || p->N >= L2)
        return AJ_ERR_RED_N;
    if (p->Q > RNG_PROB_ONE || p->q > RNG_PROB_ONE || p->f > RNG_PROB_ONE)
        return AJ_ERR_PROB;
    m->L2 = L2;
    m->c = c = rate_c(p->Q, p->q, p->f); /* c >= 2 min(Q, q) >= 0 */
    m->N = p->N;
    m->L = p->L;
    m->v = 2 * (fx_t)(p->f == 0 ? p->Q : p->q);
    m->alpha_low = (fx_t)(((uint64_t)c + 1u) >> 1); /* (c + 1) / 2 */
    m->A = 20u * (uint64_t)c;
    return AJ_OK;
}

static fx_t clamp(fx_t n, fx_t lo, fx_t hi)
{
    return n < lo ? lo : n > hi ? hi : n;
}

static uint64_t mag(int64_t x)
{
    return x < 0 ? (uint64_t)0 - (uint64_t)x : (uint64_t)x;
}

/* 20 c n^-1.85, the power law, also at and below n = 10. */
static fx_t alpha_pow(const reduced_model_t *m, fx_t n)
{
    int e;
    uint64_t mm = fx_pow_m((uint64_t)n, POW_ALPHA, &e);
    return fx_mul_m(m->A, mm, e);
}

fx_t reduced_alpha(const reduced_model_t *m, fx_t n)
{
    return n > TEN ? alpha_pow(m, n) : m->alpha_low;
}

fx_t reduced_reach(const reduced_model_t *m, fx_t n)
{
    fx_u128_t num;
    n = clamp(n, 0, m->N);
    /* 2v (N - n) in Q64 over 2L - n in Q32; the quotient is below 2v. */
    fx_umul128(2u * (uint64_t)m->v, (uint64_t)(m->N - n), &num);
    return (fx_t)fx_udiv128_round(&num, (uint64_t)(m->L2 - n));
}

fx_t reduced_drift(const reduced_model_t *m, fx_t n)
{
    n = clamp(n, 0, m->N);
    return reduced_reach(m, n) - reduced_alpha(m, n);
}

fx_t reduced_map(const reduced_model_t *m, fx_t n)
{
    n = clamp(n, 0, m->N);
    return clamp(n + reduced_drift(m, n), 0, m->N);
}

fx_t reduced_flux(const reduced_model_t *m, fx_t n_bar)
{
    n_bar = clamp(n_bar, 0, m->N);
    return (fx_t)fx_muldiv((uint64_t)m->v, (uint64_t)(m->N - n_bar), (uint64_t)m->L2);
}

/* ---- fixed points ---------------------------------------------------------- */

/* D on each piece, extended to the piece's closed ends. */
static fx_t drift_low(const reduced_model_t *m, fx_t n)
{
    return reduced_reach(m, n) - m->alpha_low;
}

static fx_t drift_high(const reduced_model_t *m, fx_t n)
{
    return reduced_reach(m, n) - alpha_pow(m, n);
}

typedef fx_t (*drift_fn)(const reduced_model_t *m, fx_t n);

/* A root of d in [lo, hi], where d(lo) > 0 >= d(hi) (falling) or
 * d(lo) < 0 <= d(hi) (rising), by bisection down to adjacent values; of the
 * last two, the one with the smaller |d|. */
static fx_t bisect(const reduced_model_t *m, drift_fn d, fx_t lo, fx_t hi, bool falling)
{
    fx_t dlo = d(m, lo), dhi = d(m, hi);
    while (hi - lo > 1) {
        fx_t mid = lo + (hi - lo) / 2, dm = d(m, mid);
        if (falling ? dm > 0 : dm < 0) {
            lo = mid;
            dlo = dm;
        } else {
            hi = mid;
            dhi = dm;
        }
    }
    return mag(dlo) <= mag(dhi) ? lo : hi;
}

/* Whether D (above 10) rises at n: 1.85 alpha(n) / n > 2v (2L - N) / (2L - n)^2. */
static bool rising(const reduced_model_t *m, fx_t n)
{
    uint64_t lhs = fx_muldiv(37u * (uint64_t)alpha_pow(m, n), (uint64_t)FX_ONE, 20u * (uint64_t)n);
    uint64_t t = fx_muldiv(2u * (uint64_t)m->v, (uint64_t)(m->L2 - m->N), (uint64_t)(m->L2 - n));
    return lhs > fx_muldiv(t, (uint64_t)FX_ONE, (uint64_t)(m->L2 - n));
}

/* Where D peaks on [10, N]: D' falls through zero at most once there (1.85
 * alpha / n falls and 2v (2L - N) / (2L - n)^2 rises), so bisect its sign. */
static fx_t peak(const reduced_model_t *m)
{
    fx_t lo = TEN, hi = m->N;
    if (!rising(m, lo))
        return lo;
    if (rising(m, hi))
        return hi;
    while (hi - lo > 1) {
        fx_t mid = lo + (hi - lo) / 2;
        if (rising(m, mid))
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

static void put_fp(reduced_fp_t *out, unsigned *k, fx_t n, reduced_stab_t stab)
{
    out[*k].n = n;
    out[*k].stab = stab;
    (*k)++;
}

void reduced_fixed_points(const reduced_model_t *m, reduced_fp_t out[REDUCED_FP_MAX], unsigned *count)
{
    unsigned k = 0;
    fx_t b = m->N < TEN ? m->N : TEN;
    /* [0, min(10, N)]: alpha is constant, D decreasing. */
    if (drift_low(m, 0) <= 0)
        put_fp(out, &k, 0, REDUCED_FREE_FLOW);
    else if (drift_low(m, b) <= 0)
        put_fp(out, &k, bisect(m, drift_low, 0, b, true), REDUCED_STABLE);
    /* (10, N]: D rises to its peak, then falls to D(N) = -alpha(N) < 0. */
    if (m->N > TEN) {
        fx_t top = peak(m), dtop = drift_high(m, top);
        if (dtop > 0) {
            if (drift_high(m, TEN) < 0) {
                fx_t n = bisect(m, drift_high, TEN, top, false);
                put_fp(out, &k, n > TEN ? n : TEN + 1, REDUCED_UNSTABLE);
            }
            put_fp(out, &k, bisect(m, drift_high, top, m->N, true), REDUCED_STABLE);
        } else if (dtop == 0 && top > TEN) {
            put_fp(out, &k, top, REDUCED_UNSTABLE); /* the pair, just met */
        }
    }
    *count = k;
}

/* ---- the saddle-node point ---------------------------------------------------- */

/* 1 - g'(n) = alpha(n) (1 + 1.85 (2L - n) / n) / (2v)
 *           = A n^-1.85 (74 L - 17 n) / (40 v n). */
static uint64_t slope(const reduced_model_t *m, fx_t n)
{
    int e;
    uint64_t mm = fx_pow_m((uint64_t)n, POW_ALPHA, &e);
    uint64_t t = fx_muldiv(m->A, (uint64_t)(FX_INT(74u * m->L) - 17 * n), (uint64_t)n);
    t = fx_muldiv(t, (uint64_t)FX_ONE, 40u * (uint64_t)m->v);
    return (uint64_t)fx_mul_m(t, mm, e);
}

bool reduced_saddle_node(const reduced_model_t *m, fx_t *N_c, fx_t *n_c)
{
    fx_t lo = TEN, hi = m->L2;
    int e;
    uint64_t mm, t;
    if (m->v <= 0 || m->A == 0)
        return false;
    /* g' < 0 just above 10 and g' > 0 at 2L, or there is no interior minimum. */
    if (slope(m, lo) <= (uint64_t)FX_ONE || slope(m, hi) >= (uint64_t)FX_ONE)
        return false;
    while (hi - lo > 1) {
        fx_t mid = lo + (hi - lo) / 2;
        if (slope(m, mid) > (uint64_t)FX_ONE)
            lo = mid;
        else
            hi = mid;
    }
    /* N_c = g(n_c) = n_c + A n_c^-1.85 (2L - n_c) / (2v). */
    mm = fx_pow_m((uint64_t)lo, POW_ALPHA, &e);
    t = fx_muldiv(m->A, (uint64_t)(m->L2 - lo), 2u * (uint64_t)m->v);
    *n_c = lo;
    *N_c = lo + fx_mul_m(t, mm, e);
    return true;
}

/* ---- the stationary density ------------------------------------------------------- */

/* What U(n) needs that does not depend on n. */
typedef struct {
    const reduced_model_t *m;
    int64_t ln_2L;   /* ln(2L), Q57 */
    uint64_t p10;    /* 10^-0.85, Q64 */
    uint64_t k20;    /* 20 A: with /17 the coefficient 20 A / 17 = 400 c / 17 */
} upot_t;

static void upot_init(upot_t *u, const reduced_model_t *m)
{
    int e;
    uint64_t mm = fx_pow_m((uint64_t)TEN, POW_U, &e);
    u->m = m;
    u->ln_2L = fx_ln_q57((uint64_t)m->L2);
    u->p10 = fx_m_to_fixed(mm, e, 64);
    u->k20 = 20u * m->A;
}

/* U(n) in Q40; good to 2^-37 (see reduced_stationary). Its derivative is D with
 * this file's own constants (alpha_low, A), so the Langevin equation and this
 * density describe the same drift. */
static int64_t upot(const upot_t *u, fx_t n)
{
    const reduced_model_t *m = u->m;
    /* (2L - N) ln(1 - n / 2L), Q57 logarithms, product to Q40. */
    int64_t lr = fx_ln_q57((uint64_t)(m->L2 - n)) - u->ln_2L;
    int64_t base = n * ((int64_t)1 << (U_FRAC - 32)) + fx_smul(m->L2 - m->N, lr, 49, true);
    int64_t reach = fx_smul(2 * m->v, base, 32, true);
    int64_t a;
    if (n <= TEN) {
        a = fx_smul(m->alpha_low, n, 64 - U_FRAC, true);
    } else {
        /* 10 alpha_low + (20 A / 17)(10^-0.85 - n^-0.85): A in Q32 and the
         * difference in Q64 make Q96; shift to Q46, then divide by 17 * 2^6. */
        int e;
        uint64_t mm = fx_pow_m((uint64_t)n, POW_U, &e);
        uint64_t diff = u->p10 - fx_m_to_fixed(mm, e, 64);
        fx_u128_t x;
        fx_umul128(u->k20, diff, &x);
        fx_u128_shr(&x, &x, 50);
        a = 10 * m->alpha_low * ((int64_t)1 << (U_FRAC - 32)) +
            (int64_t)fx_udiv128_round(&x, 17u << 6);
    }
    return reach - a;
}

int64_t reduced_potential_q40(const reduced_model_t *m, fx_t n)
{
    upot_t u;
    upot_init(&u, m);
    return upot(&u, clamp(n, 0, m->N));
}

/* Sums of the two Simpson rules (step h, and 2h on the even points) for the
 * integrals of p and of n p, weights in units of 2^-32 / 6. */
typedef struct {
    fx_u128_t s0, s1, c0, c1;
    uint64_t wsum;       /* the fine rule's weights, summed */
    uint64_t points;
} quad_t;

typedef struct {
    const upot_t *u;
    fx_t gamma;
    int64_t umax; /* Q40; the largest U on the grid (pass 2) */
    bool max_pass;
    quad_t q;
} walk_t;

static void add_w(fx_u128_t *s, uint64_t w, uint64_t v)
{
    fx_u128_t t;
    fx_umul128(w, v, &t);
    fx_u128_add(s, s, &t);
}

/* One grid point x with fine weight wf and coarse weight wc. */
static void visit(walk_t *w, fx_t x, uint64_t wf, uint64_t wc)
{
    int64_t uu = upot(w->u, x);
    uint64_t phi, p, xp;
    fx_u128_t t;
    if (w->max_pass) {
        if (uu > w->umax)
            w->umax = uu;
        return;
    }
    w->q.points++;
    w->q.wsum += wf;
    /* p = exp(-(umax - U) / Gamma) in Q48; 0 below e^-44 (under 2^-63). */
    phi = (uint64_t)(w->umax - uu);
    if (phi / (uint64_t)w->gamma >= 44u << 8)
        return;
    t.hi = phi >> 15; /* phi * 2^49 / Gamma: Q40 over Q32 to Q57 */
    t.lo = phi << 49;
    {
        int e;
        uint64_t mm = fx_exp_m(-(int64_t)fx_udiv128(&t, (uint64_t)w->gamma, NULL), &e);
        p = fx_m_to_fixed(mm, e, 48);
    }
    fx_umul128((uint64_t)x, p, &t); /* Q80, below 2^96 */
    xp = (t.hi << 32) | (t.lo >> 32);
    add_w(&w->q.s0, wf, p);
    add_w(&w->q.s1, wf, xp);
    add_w(&w->q.c0, wc, p);
    add_w(&w->q.c1, wc, xp);
}

/* The grid of [a, b], a a multiple of h = 2^-k: Simpson on a + j h for
 * j = 0 .. M, M the largest multiple of 4 with a + M h <= b, then the short
 * panel [a + M h, b] (if any) with its own three points, in both rules. */
static void walk_piece(walk_t *w, fx_t a, fx_t b, unsigned k)
{
    const uint64_t unit = UINT64_C(1) << (32u - k); /* h / 6 in units of 2^-32 / 6 */
    const fx_t h = (fx_t)1 << (32u - k);
    uint64_t M = ((uint64_t)(b - a) >> (32u - k)) & ~(uint64_t)3, j;
    fx_t end = a + (fx_t)M * h, len = b - end;
    for (j = 0; j <= M && M; j++) {
        uint64_t wf = (j == 0 || j == M) ? 1u : (j & 1u) ? 4u : 2u;
        uint64_t wc = (j & 1u) ? 0u : (j == 0 || j == M) ? 1u : (j & 2u) ? 4u : 2u;
        visit(w, a + (fx_t)j * h, 2u * unit * wf, 4u * unit * wc);
    }
    if (len > 0) {
        visit(w, end, (uint64_t)len, (uint64_t)len);
        visit(w, end + len / 2, 4u * (uint64_t)len, 4u * (uint64_t)len);
        visit(w, b, (uint64_t)len, (uint64_t)len);
    }
}

static void walk(walk_t *w, const reduced_model_t *m, unsigned k)
{
    walk_piece(w, 0, m->N < TEN ? m->N : TEN, k);
    if (m->N > TEN)
        walk_piece(w, TEN, m->N, k);
}

/* round(num * 2^32 / den) of 128-bit sums, den > 0: both are first shifted
 * right until den fits in 64 bits (a relative change below 2^-62). */
static uint64_t ratio_q32(const fx_u128_t *num, const fx_u128_t *den)
{
    fx_u128_t n, d;
    unsigned s = den->hi ? 64u - fx_clz64(den->hi) : 0u;
    fx_u128_shr(&n, num, s);
    fx_u128_shr(&d, den, s);
    fx_u128_shl(&n, &n, 32);
    if (d.lo == 0 || n.hi >= d.lo)
        return UINT64_MAX;
    return fx_udiv128_round(&n, d.lo);
}

int reduced_stationary(const reduced_model_t *m, fx_t gamma, reduced_stat_t *out)
{
    upot_t u;
    walk_t w;
    unsigned k = 7;
    uint64_t nb, nc, dq, eps, rnd;
    fx_u128_t ws;
    if (gamma < fx_from_e9(1000000u) || gamma > FX_INT(1000))
        return AJ_ERR_GAMMA;
    /* h = 2^-k <= min(1/128, Gamma / 32), with at most 2^26 steps over N. */
    while (k < 24u && ((fx_t)1 << (32u - k)) > gamma / 32)
        k++;
    while (k > 7u && ((uint64_t)m->N >> (32u - k)) > (UINT64_C(1) << 26))
        k--;
    upot_init(&u, m);
    w.u = &u;
    w.gamma = gamma;
    w.umax = INT64_MIN;
    w.max_pass = true;
    walk(&w, m, k);
    w.max_pass = false;
    w.q.s0.hi = w.q.s0.lo = w.q.s1.hi = w.q.s1.lo = 0;
    w.q.c0.hi = w.q.c0.lo = w.q.c1.hi = w.q.c1.lo = 0;
    w.q.wsum = w.q.points = 0;
    walk(&w, m, k);

    nb = ratio_q32(&w.q.s1, &w.q.s0);
    nc = ratio_q32(&w.q.c1, &w.q.c0);
    /* (a) Richardson: the finer rule's error is about (S_h - S_2h) / 15. */
    dq = ((nb > nc ? nb - nc : nc - nb) + 14u) / 15u;
    /* (b) relative error 2^-36 / Gamma in every p: 2 N 2^-36 / Gamma. */
    eps = ((uint64_t)m->N + 8u * (uint64_t)gamma - 1u) / (8u * (uint64_t)gamma);
    /* (c) rounding of p and n p: (N + 1) (sum of weights) / S0, Q48 units. */
    ws.hi = 0;
    ws.lo = w.q.wsum;
    rnd = ratio_q32(&ws, &w.q.s0);
    rnd = fx_muldiv(rnd, (uint64_t)(m->N + FX_ONE), (uint64_t)FX_ONE) + 1u;
    out->n_bar = (fx_t)nb;
    out->J = reduced_flux(m, (fx_t)nb);
    out->err = (fx_t)(dq + eps + rnd + 1u);
    out->points = w.q.points;
    return AJ_OK;
}
