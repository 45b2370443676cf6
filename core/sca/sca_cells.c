/* sca_cells.c - the host's byte per cell (sca_t's cell_byte): made from the
 * lattice's planes, and made anew when the planes changed behind it. The
 * updates that keep it as they go are in sca.c; sca_impl.h gives its bits. */
#include "sca/sca.h"
#include "sca/sca_impl.h"

#if LATTICE_WBITS == 64
static inline unsigned occ_at(const lattice_t *lat, unsigned y, unsigned x)
{
    return (unsigned)(lat->w[LATTICE_OCC][y][x / 64u] >> (x % 64u)) & 1u;
}

/* Cell (lane, x)'s byte from the planes. */
static inline uint8_t cell_byte_of(const lattice_t *lat, unsigned y, unsigned x, prob_t f)
{
    unsigned occ = occ_at(lat, y, x), L = lat->L, act;
    unsigned phe = (unsigned)(lat->w[LATTICE_PHE][y][x / 64u] >> (x % 64u)) & 1u;
    if (occ) {
        /* Step 2's candidates are the other five cells of columns x-1 .. x+1
         * (whatever the direction); one of them free inside the lattice. */
        unsigned full = occ_at(lat, 1u - y, x);
        if (x > 0)
            full &= occ_at(lat, y, x - 1u) & occ_at(lat, 1u - y, x - 1u);
        if (x + 1u < L)
            full &= occ_at(lat, y, x + 1u) & occ_at(lat, 1u - y, x + 1u);
        act = full ^ 1u;
    } else {
        act = phe & (unsigned)(f != 0);
    }
    return (uint8_t)(occ | (phe << 1) | (act << 2));
}

/* Note the words s->cell_byte now mirrors: the first nw of each lane. */
void sca_cells_seen(sca_t *s, unsigned nw)
{
    unsigned p, y, i;
    for (p = 0; p < 2; p++)
        for (y = 0; y < 2; y++)
            for (i = 0; i < nw; i++)
                s->seen[p][y][i] = s->lat.w[p ? LATTICE_PHE : LATTICE_OCC][y][i];
}

/* s->cell_byte made anew from the lattice. */
void sca_cells_make(sca_t *s)
{
    unsigned y, x;
    for (y = 0; y < 2; y++)
        for (x = 0; x < s->p.L; x++)
            s->cell_byte[y * s->p.L + x] = cell_byte_of(&s->lat, y, x, s->p.f);
    sca_cells_seen(s, LATTICE_WORDS);
    s->cell_act = true;
}

/* s->cell_byte made anew when the lattice's words are not the ones it was
 * made from (only the words holding columns 0 .. L-1 can differ). */
void sca_cells_check(sca_t *s)
{
    unsigned p, y, i, nw = ((unsigned)s->p.L + 63u) / 64u;
    bool same = true;
    for (p = 0; p < 2; p++)
        for (y = 0; y < 2; y++)
            for (i = 0; i < nw; i++)
                same &= s->seen[p][y][i] == s->lat.w[p ? LATTICE_PHE : LATTICE_OCC][y][i];
    if (!same)
        sca_cells_make(s);
}
#endif
