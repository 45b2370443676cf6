/* baseline.c - the plain SCA (see baseline.h). */
#include "baseline.h"

static uint64_t next(base_t *b)
{
    uint64_t x = b->rng;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    b->rng = x;
    return x * 0x2545F4914F6CDD1Dull;
}

/* 0 .. n-1 by multiply-shift of the top 32 bits. */
static int below(base_t *b, int n)
{
    return (int)(((next(b) >> 32) * (uint64_t)n) >> 32);
}

/* Uniform in [0, 1) from the top 53 bits. */
static double uniform(base_t *b)
{
    return (double)(next(b) >> 11) * (1.0 / 9007199254740992.0);
}

void base_init(base_t *b, int L, int N, double Q, double q, double f, uint64_t seed)
{
    int y, x;
    b->L = L;
    b->N = N;
    b->Q = Q;
    b->q = q;
    b->f = f;
    b->rng = seed * 0x9E3779B97F4A7C15ull + 1;
    if (!b->rng)
        b->rng = 1;
    for (y = 0; y < 2; y++)
        for (x = 0; x < BASE_MAX_L; x++)
            b->cell[y][x] = 0;
    base_reset(b);
}

void base_place_random(base_t *b)
{
    int k;
    for (k = 0; k < b->N; k++) {
        int c, y, x;
        do {
            c = below(b, 2 * b->L);
            y = c < b->L ? 0 : 1;
            x = c - y * b->L;
        } while (b->cell[y][x] & BASE_ANT);
        b->cell[y][x] = (uint8_t)(BASE_ANT | (uniform(b) < 0.5 ? BASE_RIGHT : 0));
    }
}

void base_reset(base_t *b)
{
    b->mcs = b->flux = b->moves = 0;
    b->s_sum = b->n_sum = 0;
}

static void update(base_t *b)
{
    int L = b->L;
    int c = below(b, 2 * L);
    int y = c < L ? 0 : 1;
    int x = c - y * L;
    uint8_t *here = &b->cell[y][x];

    if (*here & BASE_ANT) {
        int d = (*here & BASE_RIGHT) ? 1 : -1;
        int ty[5], tx[5], k;
        ty[0] = y;     tx[0] = x + d; /* forward */
        ty[1] = 1 - y; tx[1] = x + d; /* diagonally forward */
        ty[2] = 1 - y; tx[2] = x;     /* side */
        ty[3] = 1 - y; tx[3] = x - d; /* diagonally backward */
        ty[4] = y;     tx[4] = x - d; /* backward */
        for (k = 0; k < 5; k++)
            if (tx[k] >= 0 && tx[k] < L && !(b->cell[ty[k]][tx[k]] & BASE_ANT))
                break;
        if (k < 5) {
            uint8_t *to = &b->cell[ty[k]][tx[k]];
            double p = (*to & BASE_PHE) ? b->Q : b->q;
            if (uniform(b) < p) {
                if (d == 1 && tx[k] == L - 1)
                    d = -1;
                else if (d == -1 && tx[k] == 0) {
                    d = 1;
                    b->flux++;
                }
                *to = (uint8_t)(BASE_ANT | BASE_PHE | (d == 1 ? BASE_RIGHT : 0));
                *here &= (uint8_t)~(BASE_ANT | BASE_RIGHT);
                b->moves++;
            }
        }
    }
    /* Step 4; with f = 0 there is nothing to draw. */
    if (!(*here & BASE_ANT) && (*here & BASE_PHE) && b->f > 0 && uniform(b) < b->f)
        *here &= (uint8_t)~BASE_PHE;
}

/* Clusters: runs of occupied columns split by two or more empty ones, holding
 * more than one particle. S(t) is their mean length, n(t) the most particles
 * in one (the leftmost wins a tie, which does not change n). */
static void measure(base_t *b)
{
    int x, start = -1, last = -1, count = 0, clusters = 0, sizes = 0, best = 0;
    for (x = 0; x <= b->L; x++) {
        int here = x < b->L ? (b->cell[0][x] & BASE_ANT) + (b->cell[1][x] & BASE_ANT) : 0;
        if (start >= 0 && (x == b->L || (here && x - last > 2))) {
            if (count > 1) {
                clusters++;
                sizes += last - start + 1;
                if (count > best)
                    best = count;
            }
            start = -1;
        }
        if (!here)
            continue;
        if (start < 0) {
            start = x;
            count = 0;
        }
        last = x;
        count += here;
    }
    b->s_sum += clusters ? (double)sizes / clusters : 0.0;
    b->n_sum += best;
}

void base_mcs(base_t *b)
{
    int k;
    for (k = 0; k < 2 * b->L; k++)
        update(b);
    measure(b);
    b->mcs++;
}
