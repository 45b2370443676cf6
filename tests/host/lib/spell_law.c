/* spell_law.c - the spell counter's exact expectations over a window of the
 * SCA's Markov chain (spell_law.h). */
#include "spell_law.h"

/* Transitions to another state, over the states sl_space reaches. */
#define SL_EDGES_MAX 320000u

/* The parts of the joint law kept per lattice state: the mass of each
 * hysteresis state H (0 free, 1 jam) whose current spell began at the
 * initial state (uncounted) or at a change (counted), and the counted
 * spells' mass times their age in MCS. */
enum { M_FREE0, M_JAM0, M_FREE1, M_JAM1, A_FREE1, A_JAM1, SL_PARTS };

/* The space: state i has index sl_key[i] (ch_index_of), n(t) sl_n[i], the
 * `random` start's chance sl_p0[i], and in one update stays with chance
 * sl_stay[i] and goes to sl_to[j] with chance sl_p[j] for j in
 * sl_first[i] .. sl_first[i + 1). */
static uint32_t sl_states, sl_cells;
static uint32_t sl_key[SL_STATES_MAX], sl_first[SL_STATES_MAX + 1u];
static uint8_t sl_n[SL_STATES_MAX];
static double sl_p0[SL_STATES_MAX], sl_stay[SL_STATES_MAX];
static uint32_t sl_to[SL_EDGES_MAX];
static double sl_p[SL_EDGES_MAX];
/* The dense index of each slot of exact_chain's hash table. */
static uint32_t sl_dense[CAP];
/* The joint law now and after the update under way. */
static double sl_law[SL_STATES_MAX][SL_PARTS], sl_next[SL_STATES_MAX][SL_PARTS];

/* The dense index of state key, added if it is new; SL_STATES_MAX when the
 * space is full. */
static uint32_t sl_index(uint32_t key)
{
    uint32_t before = ch_n_used, h;
    if (ch_n_used >= SL_STATES_MAX)
        return SL_STATES_MAX;
    h = ch_slot_of(key);
    if (ch_n_used > before) {
        sl_dense[h] = before;
        sl_key[before] = key;
        sl_p0[before] = 0;
    }
    return sl_dense[h];
}

uint32_t sl_space(const ch_model_t *m, int N)
{
    uint32_t i, edges = 0;
    sl_cells = 2u * (uint32_t)m->L;
    ch_random_start_law(m->L, N);
    for (i = 0; i < ch_n_used; i++) {
        uint32_t h = ch_used[i];
        sl_dense[h] = i;
        sl_key[i] = ch_slot_key[h] - 1u;
        sl_p0[i] = ch_slot_p[h];
    }
    /* Breadth first: the states are numbered as they are found, so each
     * one's transitions follow the previous one's. */
    for (i = 0; i < ch_n_used; i++) {
        ch_state_t t;
        double n, s16;
        int c;
        sl_first[i] = edges;
        sl_stay[i] = 0;
        for (c = 0; c < (int)sl_cells; c++) {
            ch_outcome_t o[CH_OUTCOMES_MAX];
            unsigned k, no = ch_outcomes_of(m, sl_key[i], c, o);
            for (k = 0; k < no; k++) {
                double p = o[k].p / sl_cells;
                uint32_t to;
                if (o[k].to == sl_key[i]) {
                    sl_stay[i] += p;
                    continue;
                }
                to = sl_index(o[k].to);
                if (to == SL_STATES_MAX || edges == SL_EDGES_MAX)
                    return 0;
                sl_to[edges] = to;
                sl_p[edges++] = p;
            }
        }
        ch_from_index(&t, m->L, sl_key[i]);
        ch_snapshot_of(&t, &n, &s16);
        sl_n[i] = (uint8_t)n;
    }
    sl_first[ch_n_used] = edges;
    sl_states = ch_n_used;
    return sl_states;
}

/* One update of the whole joint law. */
static void sl_update(void)
{
    uint32_t i, j;
    unsigned k;
    for (i = 0; i < sl_states; i++)
        for (k = 0; k < SL_PARTS; k++)
            sl_next[i][k] = sl_stay[i] * sl_law[i][k];
    for (i = 0; i < sl_states; i++)
        for (j = sl_first[i]; j < sl_first[i + 1u]; j++) {
            double *to = sl_next[sl_to[j]], p = sl_p[j];
            for (k = 0; k < SL_PARTS; k++)
                to[k] += p * sl_law[i][k];
        }
    for (i = 0; i < sl_states; i++)
        for (k = 0; k < SL_PARTS; k++)
            sl_law[i][k] = sl_next[i][k];
}

/* The observation at an MCS boundary, as spell_feed makes it: every spell
 * ages one MCS, then where the rule changes the state, the spell ends
 * (counted if it began at a change) and a counted one begins, of age 0. */
static void sl_boundary(const spell_rule_t *r, int N, sl_expect_t *e)
{
    uint32_t i;
    unsigned h;
    for (i = 0; i < sl_states; i++) {
        double *x = sl_law[i];
        x[A_FREE1] += x[M_FREE1];
        x[A_JAM1] += x[M_JAM1];
        for (h = 0; h < 2u; h++) {
            bool to = spell_next(r, h != 0, sl_n[i], (uint64_t)N);
            if (to == (h != 0))
                continue;
            e->count[h] += x[M_FREE1 + h];
            e->sum[h] += x[A_FREE1 + h];
            x[M_FREE1 + !h] += x[M_FREE0 + h] + x[M_FREE1 + h];
            x[M_FREE0 + h] = x[M_FREE1 + h] = x[A_FREE1 + h] = 0;
        }
        e->jam_mcs += x[M_JAM0] + x[M_JAM1];
    }
}

void sl_window(const spell_rule_t *r, int N, unsigned W, bool first_counted, sl_expect_t *out)
{
    uint32_t i, u;
    unsigned k, t;
    out->count[0] = out->count[1] = out->sum[0] = out->sum[1] = 0;
    out->jam_mcs = out->mass = 0;
    /* The first observation sets the state, free flow unless n >= up N. */
    for (i = 0; i < sl_states; i++) {
        bool jam = spell_next(r, false, sl_n[i], (uint64_t)N);
        for (k = 0; k < SL_PARTS; k++)
            sl_law[i][k] = 0;
        sl_law[i][(first_counted ? M_FREE1 : M_FREE0) + jam] = sl_p0[i];
    }
    for (t = 1; t <= W; t++) {
        for (u = 0; u < sl_cells; u++)
            sl_update();
        sl_boundary(r, N, out);
    }
    for (i = 0; i < sl_states; i++)
        out->mass += sl_law[i][M_FREE0] + sl_law[i][M_JAM0] + sl_law[i][M_FREE1] +
                     sl_law[i][M_JAM1];
}
