/* steer.c - making one cell's update happen with the rejection-free engine
 * (see steer.h). */
#include "steer.h"

bool steer_same_lattice(const lat_t *a, const lat_t *b)
{
    int y, i;
    for (y = 0; y < 2; y++)
        for (i = 0; i < LAT_WORDS; i++) {
            lat_word_t occ = a->w[LAT_OCC][y][i];
            if (occ != b->w[LAT_OCC][y][i] || a->w[LAT_PHE][y][i] != b->w[LAT_PHE][y][i] ||
                (a->w[LAT_DIR][y][i] & occ) != (b->w[LAT_DIR][y][i] & occ))
                return false;
        }
    return true;
}

#ifndef ANTJAM_NO_RFREE

void steer_rf_load(rf_t *rf, const lat_t *from)
{
    rf->s.lat = *from;
    clu_pbc_rescan(&rf->s.lat, &rf->s.pbc);
    rf_rebuild(rf);
    sca_reset_counts(&rf->s);
}

/* Whether the change from `from` to rf's state is the update of (y, x): its
 * particle left (a move), or, on an empty cell, its pheromone went (no other
 * cell's update can empty an occupied cell or clear an empty cell's
 * pheromone). */
static bool changed_by(const rf_t *rf, const lat_t *from, int y, int x)
{
    const lat_t *now = &rf->s.lat;
    if (lat_get(from, LAT_OCC, y, x))
        return !lat_get(now, LAT_OCC, y, x);
    return !lat_get(now, LAT_OCC, y, x) && lat_get(from, LAT_PHE, y, x) &&
           !lat_get(now, LAT_PHE, y, x);
}

bool steer_rf_update_of(rf_t *rf, const lat_t *from, int y, int x)
{
    unsigned t, k;
    for (t = 0; t < STEER_TRIES; t++) {
        steer_rf_load(rf, from);
        for (k = 0; k < STEER_CAP; k++) {
            rf_updates(rf, 1);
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
