/* steer.c - making one cell's update happen with the rejection-free engine
 * (see steer.h). */
#include "steer.h"

bool steer_same_lattice(const lattice_t *a, const lattice_t *b)
{
    int y, i;
    for (y = 0; y < 2; y++)
        for (i = 0; i < LATTICE_WORDS; i++) {
            lattice_word_t occ = a->w[LATTICE_OCC][y][i];
            if (occ != b->w[LATTICE_OCC][y][i] || a->w[LATTICE_PHE][y][i] != b->w[LATTICE_PHE][y][i] ||
                (a->w[LATTICE_DIR][y][i] & occ) != (b->w[LATTICE_DIR][y][i] & occ))
                return false;
        }
    return true;
}

#ifndef ANTJAM_NO_RFREE

void steer_rfree_load(rfree_t *rf, const lattice_t *from)
{
    rf->s.lat = *from;
    cluster_pbc_rescan(&rf->s.lat, &rf->s.pbc);
    rfree_rebuild(rf);
    sca_reset_counts(&rf->s);
}

/* Whether the change from `from` to rf's state is the update of (y, x): its
 * particle left (a move), or, on an empty cell, its pheromone went (no other
 * cell's update can empty an occupied cell or clear an empty cell's
 * pheromone). */
static bool changed_by(const rfree_t *rf, const lattice_t *from, int y, int x)
{
    const lattice_t *now = &rf->s.lat;
    if (lattice_get(from, LATTICE_OCC, y, x))
        return !lattice_get(now, LATTICE_OCC, y, x);
    return !lattice_get(now, LATTICE_OCC, y, x) && lattice_get(from, LATTICE_PHE, y, x) &&
           !lattice_get(now, LATTICE_PHE, y, x);
}

bool steer_rfree_update_of(rfree_t *rf, const lattice_t *from, int y, int x)
{
    unsigned t, k;
    for (t = 0; t < STEER_TRIES; t++) {
        steer_rfree_load(rf, from);
        for (k = 0; k < STEER_CAP; k++) {
            rfree_updates(rf, 1);
            if (!steer_same_lattice(&rf->s.lat, from))
                break;
        }
        if (k == STEER_CAP)
            return false; /* nothing changes */
        if (changed_by(rf, from, y, x))
            return true;
    }
    return false;
}

#endif
