/* exact_chain.c - the one-update transition law of docs/model.md section 1,
 * built straight from the rules on lattices small enough to enumerate
 * (L = 2 .. 4), and the exact law of the state after k updates propagated
 * from a start (host only: doubles). test_exact_<engine>.c compare every
 * engine's runs with it; exact_chain.h says what each part gives. */
#include "exact_chain.h"
#include "plain_census.h"
#include "plain_moves.h"

/* The law being propagated, over the states reached so far: an open-address
 * hash table of state indices (key + 1; 0 marks a free slot), with each
 * state's chance now and after the update under way. */
uint32_t ch_slot_key[CAP], ch_used[CAP], ch_n_used;
double ch_slot_p[CAP], ch_slot_next[CAP];


/* A cell's value 0 .. 5: 3 * pheromone + (0 empty, 1 rightward, 2 leftward),
 * and the state's index: the cells' values as the digits of a base-6 number. */
uint32_t ch_index_of(const ch_state_t *t)
{
    uint32_t i = 0;
    int c;
    for (c = t->cells - 1; c >= 0; c--)
        i = i * 6u + 3u * t->phe[c] + (t->occ[c] ? (t->right[c] ? 1u : 2u) : 0u);
    return i;
}

void ch_from_index(ch_state_t *t, int L, uint32_t i)
{
    int c;
    t->L = L;
    t->cells = 2 * L;
    for (c = 0; c < t->cells; c++, i /= 6u) {
        unsigned v = i % 6u;
        t->phe[c] = v >= 3u;
        t->occ[c] = v % 3u != 0;
        t->right[c] = v % 3u == 1;
    }
}

/* A fixed state written lane 0 then lane 1, L characters each: '.' empty,
 * '*' empty with pheromone, 'r' / 'l' a rightward / leftward particle on a
 * bare cell, 'R' / 'L' the same on pheromone. */
void ch_from_text(ch_state_t *t, int L, const char *s)
{
    int c;
    t->L = L;
    t->cells = 2 * L;
    for (c = 0; c < t->cells; c++) {
        char ch = s[c];
        t->phe[c] = ch == '*' || ch == 'R' || ch == 'L';
        t->occ[c] = ch != '.' && ch != '*';
        t->right[c] = ch == 'r' || ch == 'R';
    }
}

int ch_particles_of(const ch_state_t *t)
{
    int c, n = 0;
    for (c = 0; c < t->cells; c++)
        n += t->occ[c];
    return n;
}

/* Column x's particles, both lanes, of a ch_state_t. */
static unsigned ch_column(const void *ctx, int x)
{
    const ch_state_t *t = (const ch_state_t *)ctx;
    return (unsigned)t->occ[x] + t->occ[t->L + x];
}

/* What a full scan of t's columns finds (tests/lib/plain_census.h). */
static void ch_scan(const ch_state_t *t, cluster_census_t *o)
{
    plain_census(ch_column, t, t->L, o);
}

static bool ch_in_span(const cluster_census_t *s, int x)
{
    return s->pbc.count > 0 && x >= s->pbc.start && x <= s->pbc.end;
}

/* n(t) and round(S(t) * 2^16), half up: what a snapshot adds to n_sum, s_sum. */
void ch_snapshot_of(const ch_state_t *t, double *n, double *s16)
{
    cluster_census_t sc;
    ch_scan(t, &sc);
    *n = sc.pbc.count;
    *s16 = sc.clusters ? (double)((((uint32_t)sc.size_sum << SCA_S_FRAC_BITS) +
                                   (uint32_t)sc.clusters / 2u) / (uint32_t)sc.clusters)
                       : 0.0;
}


static unsigned ch_add_outcome(ch_outcome_t *o, unsigned n, uint32_t to, double p, bool moved,
                            bool flux, bool leaving)
{
    if (p <= 0)
        return n;
    o[n].to = to;
    o[n].p = p;
    o[n].moved = moved;
    o[n].flux = flux;
    o[n].leaving = leaving;
    return n + 1;
}

/* The results of picking cell c in state `from`, with their chances given
 * the pick (they add up to 1). Steps 2-4 of docs/model.md section 1. */
unsigned ch_outcomes_of(const ch_model_t *m, uint32_t from, int c, ch_outcome_t *o)
{
    ch_state_t t;
    int L = m->L, y = c / L, x = c % L;
    unsigned n = 0;
    ch_from_index(&t, L, from);
    if (t.occ[c]) {
        int d = t.right[c] ? 1 : -1, ty = 0, tx = 0, tc;
        unsigned k;
        double p;
        ch_state_t moved;
        cluster_census_t before, after;
        bool flux = false;
        for (k = 0; k < PLAIN_CANDIDATES; k++) {
            plain_candidate(k, y, x, d, &ty, &tx);
            if (tx >= 0 && tx < L && !t.occ[ty * L + tx])
                break;
        }
        if (k == PLAIN_CANDIDATES)
            return ch_add_outcome(o, 0, from, 1.0, false, false, false);
        tc = ty * L + tx;
        p = t.phe[tc] ? m->Q : m->q;
        n = ch_add_outcome(o, 0, from, 1.0 - p, false, false, false);
        moved = t;
        moved.occ[c] = 0;
        moved.right[c] = 0;
        moved.occ[tc] = 1;
        moved.phe[tc] = 1;
        if (d == 1 && tx == L - 1) {
            d = -1;
        } else if (d == -1 && tx == 0) {
            d = 1;
            flux = true;
        }
        moved.right[tc] = d == 1;
        ch_scan(&t, &before);
        ch_scan(&moved, &after);
        {
            bool leaving = ch_in_span(&before, x) && !ch_in_span(&after, tx);
            /* Step 4: c is empty now. */
            if (moved.phe[c]) {
                n = ch_add_outcome(o, n, ch_index_of(&moved), p * (1.0 - m->f), true, flux, leaving);
                moved.phe[c] = 0;
                n = ch_add_outcome(o, n, ch_index_of(&moved), p * m->f, true, flux, leaving);
            } else {
                n = ch_add_outcome(o, n, ch_index_of(&moved), p, true, flux, leaving);
            }
        }
        return n;
    }
    if (!t.phe[c])
        return ch_add_outcome(o, 0, from, 1.0, false, false, false);
    n = ch_add_outcome(o, 0, from, 1.0 - m->f, false, false, false);
    t.phe[c] = 0;
    return ch_add_outcome(o, n, ch_index_of(&t), m->f, false, false, false);
}


void ch_law_clear(void)
{
    uint32_t i;
    for (i = 0; i < ch_n_used; i++)
        ch_slot_key[ch_used[i]] = 0;
    ch_n_used = 0;
}

/* The slot of a state, added with chance 0 if it is new. */
uint32_t ch_slot_of(uint32_t key)
{
    uint32_t h = (key * 2654435761u) >> 14;
    while (ch_slot_key[h] && ch_slot_key[h] != key + 1u)
        h = (h + 1u) & (CAP - 1u);
    if (!ch_slot_key[h]) {
        ch_slot_key[h] = key + 1u;
        ch_slot_p[h] = ch_slot_next[h] = 0;
        ch_used[ch_n_used++] = h;
    }
    return h;
}


double ch_prob(prob_t p)
{
    return (double)p / (double)RNG_PROB_ONE;
}

/* One update of the whole law; adds the chances of the counted events. */
void ch_propagate(const ch_model_t *m, ch_expect_t *e)
{
    uint32_t n = ch_n_used, i;
    int c, cells = 2 * m->L;
    for (i = 0; i < n; i++) {
        uint32_t h = ch_used[i];
        if (ch_slot_p[h] == 0)
            continue;
        for (c = 0; c < cells; c++) {
            ch_outcome_t o[CH_OUTCOMES_MAX];
            unsigned k, no = ch_outcomes_of(m, ch_slot_key[h] - 1u, c, o);
            for (k = 0; k < no; k++) {
                double w = ch_slot_p[h] * o[k].p / cells;
                ch_slot_next[ch_slot_of(o[k].to)] += w;
                e->moves += o[k].moved ? w : 0;
                e->flux += o[k].flux ? w : 0;
                e->leaving += o[k].leaving ? w : 0;
            }
        }
    }
    for (i = 0; i < ch_n_used; i++) {
        ch_slot_p[ch_used[i]] = ch_slot_next[ch_used[i]];
        ch_slot_next[ch_used[i]] = 0;
    }
}

/* The `random` initial condition's law: every set of N cells alike, every
 * direction 1/2, no pheromone. */
void ch_random_start_law(int L, int N)
{
    unsigned mask, cells = 2u * (unsigned)L, sets = 0;
    uint32_t i;
    ch_law_clear();
    for (mask = 0; mask < (1u << cells); mask++) {
        unsigned dirs, bits = 0, c;
        for (c = 0; c < cells; c++)
            bits += (mask >> c) & 1u;
        if (bits != (unsigned)N)
            continue;
        sets++;
        for (dirs = 0; dirs < (1u << N); dirs++) {
            ch_state_t t;
            unsigned j = 0;
            t.L = L;
            t.cells = (int)cells;
            for (c = 0; c < cells; c++) {
                t.phe[c] = 0;
                t.occ[c] = (mask >> c) & 1u;
                t.right[c] = t.occ[c] ? (dirs >> j++) & 1u : 0;
            }
            ch_slot_p[ch_slot_of(ch_index_of(&t))] = 1;
        }
    }
    for (i = 0; i < ch_n_used; i++)
        ch_slot_p[ch_used[i]] /= (double)sets * (double)(1u << N);
}
