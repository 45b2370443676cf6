/* rfree.h - the rejection-free engine: the same Markov chain as sca_update,
 * in the same time unit (elementary updates, 2L per MCS), with no work spent
 * on updates that cannot change anything. Owns rfree_t.
 *
 * An update picks a cell c uniformly; it changes the state with probability
 * r(c): Q or q for a particle with a free target (by that target's
 * pheromone), f for an empty cell with pheromone, 0 otherwise. The cells
 * with r(c) > 0 are kept in three classes (RFREE_Q, RFREE_QB for "q, bare target",
 * RFREE_F), so the chance that an update is real is A / (2L), A = n_Q Q + n_q q
 * + n_F f in units of 2^-31. The engine draws the number of no-op updates
 * before the next real one from the geometric law of that chance, picks the
 * class by weight and the cell uniformly inside it, and applies it with
 * sca_move (a move is then certain; the mover's own cell evaporates with
 * probability f afterwards, as step 4 says). A skip that crosses the end of
 * an MCS leaves the state as it is there, so every MCS boundary it crosses
 * records that unchanged state (the snapshot of sca_mcs).
 *
 * Exactness: the skip is drawn by thinning. With W >= A from a short ladder
 * (W = m 2^e, 8 <= m <= 16), the updates up to the next candidate are
 * geometric with chance W / (2L 2^31), drawn by inversion from one 32-bit
 * uniform in fixed point; a candidate is real when a uniform u in [0, W) is
 * below A, and u then also names the class. Each update is therefore real
 * with chance exactly (W / 2L 2^31)(A / W) = A / (2L 2^31), as in the
 * sequential engine. The inversion's resolution is that of its 32-bit
 * uniform: each probability of the skip's law is within about 2^-31 of the
 * geometric law's (docs/model.md, section 4). Integer arithmetic only, so
 * every board prints the same bytes; the draw stream is the engine's own, not
 * the sequential engine's, so the two agree in distribution, not in bytes.
 *
 * When events are so frequent that keeping the classes costs more than the
 * no-op updates it saves (free flow at moderate density, on the host), the
 * engine sweeps instead: it runs sca_update's own updates, which need no
 * classes, and every RFREE_RECHECK_MCS MCS or more (doubling up to
 * RFREE_RECHECK_MAX while sweeping still pays) it rebuilds the classes and
 * decides again. The choice depends on the state alone (see rfree_pays in
 * rfree.c), so it is the same on every target; both ways are exact updates
 * of the chain, and switching at an MCS boundary changes no law.
 *
 * Memory: rfree_t is an sca_t plus three arrays of 2 ANTJAM_MAX_L uint16_t (the
 * members of the classes, and each cell's place there), one of uint8_t
 * (each cell's class) and three class bit
 * planes: about 14.75 ANTJAM_MAX_L + 160 bytes more than the sequential
 * engine (7.5 KB at ANTJAM_MAX_L = 500). ANTJAM_NO_RFREE leaves it out.
 */
#ifndef RFREE_H
#define RFREE_H

#include <stdbool.h>
#include <stdint.h>
#include "sca/sca.h"

/* The classes. */
enum { RFREE_Q = 0, RFREE_QB = 1, RFREE_F = 2, RFREE_CLASSES = 3, RFREE_NONE = 3 };

/* MCS of sweeping before the classes are rebuilt to decide again, and the
 * longest such wait. */
#define RFREE_RECHECK_MCS 64u
#define RFREE_RECHECK_MAX 1024u

/* How rfree_mcs chooses between events and sweeping. */
typedef enum {
    RFREE_AUTO = 0,        /* by the cost rule of rfree.c (the default) */
    RFREE_EVENTS_ONLY = 1, /* always events: the rejection-free path alone */
    RFREE_FLIP = 2         /* switch at every MCS boundary (tests of switching) */
} rfree_policy_t;

/* Ladder entries whose inverse log is kept (a small cache). */
#define RFREE_CACHE 8u

typedef struct {
    /* The state, random stream, PBC and counters, exactly as the sequential
     * engine keeps them: report.h, the CLI and the console read rf.s. */
    sca_t s;
    /* The members of each class, as cell indices (lane * L + x): RFREE_Q in
     * part[0 .. n[RFREE_Q]), RFREE_QB in part[2L - n[RFREE_QB] .. 2L) (the two
     * particle classes share one array from both ends), RFREE_F in
     * empty[0 .. n[RFREE_F]). pos[c] is cell c's index there. */
    uint16_t part[2 * ANTJAM_MAX_L];
    uint16_t empty[2 * ANTJAM_MAX_L];
    uint16_t pos[2 * ANTJAM_MAX_L];
    /* klass[c]: cell c's class, RFREE_Q .. RFREE_NONE. */
    uint8_t klass[2 * ANTJAM_MAX_L];
    /* cls[k][y]: bit x is set when cell (y, x) is in class k (a bit plane
     * laid out like the lattice's, so a window of it reads in one go). */
    lattice_word_t cls[RFREE_CLASSES][2][LATTICE_WORDS];
    /* Members of each class; the classes start at 0, n[0], n[0] + n[1]. */
    uint16_t n[RFREE_CLASSES];
    /* Sweeping (sca_update's updates; the classes are stale) or events. */
    bool sweeping;
    uint8_t policy;   /* rfree_policy_t */
    uint16_t recheck; /* MCS of sweeping left before the next decision */
    uint16_t wait;    /* the current wait between decisions */
    /* No-op updates left before the next candidate; valid when have_gap. */
    uint64_t gap;
    bool have_gap;
    /* The ladder value W = w_m 2^w_e the gap was drawn with (units of 2^-31). */
    uint32_t w_m;
    uint8_t w_e;
    /* A cache by W of 1 / -log2(1 - W / (2L 2^31)), as a 64-bit reciprocal
     * and its shift (rfree.c, recip). */
    uint64_t cache_w[RFREE_CACHE];
    uint64_t cache_inv[RFREE_CACHE][2];
} rfree_t;

/* sca_init, then the classes from the initial lattice, policy RFREE_AUTO. On
 * an error rf is untouched. */
int rfree_init(rfree_t *rf, const sca_params_t *p);

/* Rebuild the classes after the caller changed rf->s.lat (tests set exact
 * states this way) and go on by events; drops a pending skip, which the
 * memoryless law allows. */
void rfree_rebuild(rfree_t *rf);

/* Set the policy (rebuilding the classes if the engine was sweeping). */
void rfree_set_policy(rfree_t *rf, rfree_policy_t policy);

/* Exactly k elementary updates, with no snapshot (by events or by sweeping,
 * whichever the engine is doing; only rfree_mcs changes that). */
void rfree_updates(rfree_t *rf, uint64_t k);

/* One MCS: 2L elementary updates, then the snapshot sca_mcs takes. */
void rfree_mcs(rfree_t *rf);

/* rfree_mcs in its two halves: the 2L updates, then the snapshot and the
 * choice between events and sweeping (a test looks at the state between). */
void rfree_mcs_updates(rfree_t *rf);
void rfree_mcs_end(rfree_t *rf);

/* The class a cell is in now, RFREE_Q .. RFREE_F or RFREE_NONE (for tests; stale
 * while sweeping). */
int rfree_class_of(const rfree_t *rf, int y, int x);

#endif
